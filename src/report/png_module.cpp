// to_png (figure.hpp): loads heptaplan_png, the module that draws through cairo
// (png_boundary.hpp), on the first PNG, so that a process that draws none never maps cairo.
#include "core/modules/module_loader.hpp"
#include "report/png_boundary.hpp"

#include <stdexcept>

namespace heptaplan {
namespace {

constexpr const char* kFile = HEPTAPLAN_PNG_FILE;  // heptaplan_png.so

// The module's entry; throws, saying where it was looked for, when none loads. A failure is
// not kept.
const png_boundary::Entry& png_module() {
  std::string report;
  if (const auto* entry = module_loader::load_entry<png_boundary::Entry>(
          kFile, "HEPTAPLAN_PNG_MODULE", "heptaplan_png_entry", png_boundary::kVersion, png_boundary::layout(), report))
    return *entry;
  throw std::runtime_error(std::string("PNG figures are drawn by heptaplan's PNG module, which could not be loaded; "
                                       "looked for:") +
                           report + "\nInstall " + kFile +
                           " in one of these places or set HEPTAPLAN_PNG_MODULE to its path");
}

}  // namespace

std::string to_png(const Figure& figure, double scale) {
  std::string png, error;
  if (!png_module().draw(figure, scale, png, error)) throw std::runtime_error("cannot draw the PNG: " + error);
  return png;
}

}  // namespace heptaplan
