// to_png (figure.hpp): loads heptaplan_png, the module that draws through cairo
// (png_boundary.hpp), on the first PNG, so that a process that draws none never maps cairo.
#include "core/modules/module_loader.hpp"
#include "report/png_boundary.hpp"

#include <mutex>
#include <stdexcept>

namespace heptaplan {
namespace {

constexpr const char* kFile = HEPTAPLAN_PNG_FILE;  // heptaplan_png.so

std::string mismatch(const void* found) {
  const auto* entry = static_cast<const png_boundary::Entry*>(found);
  return module_loader::other_build(entry->version, entry->build, entry->layout == png_boundary::layout(),
                                    png_boundary::kVersion);
}

// The module's entry; throws, saying where it was looked for, when none loads. A failure is
// not kept.
const png_boundary::Entry& png_module() {
  static std::mutex mutex;
  static const png_boundary::Entry* loaded = nullptr;
  const std::lock_guard lock(mutex);
  if (loaded) return *loaded;
  const module_loader::Loaded found =
      module_loader::load({kFile, "HEPTAPLAN_PNG_MODULE", "heptaplan_png_entry", &mismatch});
  loaded = static_cast<const png_boundary::Entry*>(found.entry);
  if (!loaded)
    throw std::runtime_error(std::string("PNG figures are drawn by heptaplan's PNG module, which could not be "
                                         "loaded; looked for:") +
                             found.report + "\nInstall " + kFile +
                             " in one of these places or set HEPTAPLAN_PNG_MODULE to its path");
  return *loaded;
}

}  // namespace

std::string to_png(const Figure& figure, double scale) {
  std::string png, error;
  if (!png_module().draw(figure, scale, png, error)) throw std::runtime_error("cannot draw the PNG: " + error);
  return png;
}

}  // namespace heptaplan
