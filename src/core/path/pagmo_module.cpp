// The loader of heptaplan_pagmo (pagmo_module.hpp). dlopen, so that a process that never selects
// a pagmo optimizer never maps libpagmo nor runs its static initialisers.
#include "core/path/pagmo_module.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace heptaplan {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFile = HEPTAPLAN_PAGMO_FILE;                 // heptaplan_pagmo.so
constexpr const char* kLibDir = HEPTAPLAN_LIBDIR;                   // lib, relative to a prefix
constexpr const char* kInstalledDir = HEPTAPLAN_PAGMO_INSTALL_DIR;  // the configured prefix's
constexpr int kAncestors = 5;  // prefix/lib/python3.X/dist-packages/heptaplan/_heptaplan.so is 4 deep

const char anchor = 0;  // an address inside the file that holds the core

// The folder of the executable or shared object this code is linked into, if it can be told.
std::optional<fs::path> own_folder() {
  Dl_info info;
  link_map* map = nullptr;
  if (dladdr1(&anchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 || map == nullptr)
    return std::nullopt;
  std::error_code ec;
  // The main program's link map has no name: ask the kernel.
  const fs::path file = map->l_name[0] != '\0' ? fs::path(map->l_name) : fs::read_symlink("/proc/self/exe", ec);
  if (ec || file.empty()) return std::nullopt;
  const fs::path folder = fs::weakly_canonical(fs::absolute(file, ec), ec).parent_path();
  if (ec) return std::nullopt;
  return folder;
}

// The folders the dynamic loader searches for the libraries of the file that holds the core
// (LD_LIBRARY_PATH, its run path, the system's), asked of the loader and tried one by one: a
// dlopen of a bare name would search its caller's run path, and under AddressSanitizer the
// caller is the sanitizer's dlopen interceptor in libasan, not this file.
std::vector<fs::path> loader_folders() {
  Dl_info info;
  link_map* map = nullptr;  // glibc's handle of a loaded object is its link map
  if (dladdr1(&anchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 || map == nullptr) return {};
  Dl_serinfo size;
  if (dlinfo(map, RTLD_DI_SERINFOSIZE, &size) != 0) return {};
  const std::unique_ptr<Dl_serinfo, decltype(&std::free)> paths(static_cast<Dl_serinfo*>(std::malloc(size.dls_size)),
                                                                &std::free);
  if (!paths) return {};
  *paths = size;  // RTLD_DI_SERINFO fills a buffer set up by RTLD_DI_SERINFOSIZE
  if (dlinfo(map, RTLD_DI_SERINFOSIZE, paths.get()) != 0 || dlinfo(map, RTLD_DI_SERINFO, paths.get()) != 0) return {};
  std::vector<fs::path> out;
  for (unsigned i = 0; i < paths->dls_cnt; ++i) out.emplace_back(paths->dls_serpath[i].dls_name);
  return out;
}

// A place to look, and how it is named in the message.
struct Candidate {
  std::string file;
  const char* how = "";
};

std::vector<Candidate> candidates() {
  if (const char* chosen = std::getenv("HEPTAPLAN_PAGMO_MODULE"); chosen && *chosen)
    return {{chosen, " ($HEPTAPLAN_PAGMO_MODULE)"}};
  std::vector<Candidate> out;
  for (const fs::path& folder : loader_folders())
    out.push_back({(folder / kFile).string(), " (the loader's search path)"});
  if (const auto folder = own_folder()) {
    fs::path dir = *folder;
    for (int up = 0; up <= kAncestors && !dir.empty(); ++up, dir = dir.parent_path()) {
      out.push_back({(dir / kLibDir / "heptaplan" / kFile).string()});
      if (dir == dir.root_path()) break;
    }
  }
  out.push_back({(fs::path(kInstalledDir) / kFile).string(), " (the configured install)"});
  return out;
}

// The entry of the module at `where`, or null with the reason in `why`.
const pagmo_lane::Entry* try_load(const std::string& where, std::string& why) {
  if (where.find('/') != std::string::npos && !fs::exists(where)) {
    why = "no such file";
    return nullptr;
  }
  void* handle = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    why = error ? error : "dlopen failed";
    return nullptr;
  }
  using EntryFunction = const pagmo_lane::Entry* (*)();
  const auto entry_function = reinterpret_cast<EntryFunction>(dlsym(handle, "heptaplan_pagmo_entry"));
  const pagmo_lane::Entry* entry = entry_function ? entry_function() : nullptr;
  if (!entry) {
    why = "no heptaplan_pagmo_entry in it";
  } else if (entry->version != pagmo_lane::kVersion || std::strcmp(entry->build, HEPTAPLAN_BUILD_ID) != 0 ||
             !(entry->layout == pagmo_lane::layout())) {
    why = std::string("from another build of heptaplan (build ") + entry->build + ", interface " +
          std::to_string(entry->version) + "; this one: build " + HEPTAPLAN_BUILD_ID + ", interface " +
          std::to_string(pagmo_lane::kVersion) + ")";
  } else {
    return entry;  // kept loaded: its code runs until the process ends
  }
  dlclose(handle);
  return nullptr;
}

}  // namespace

bool runs_in_pagmo_module(Optimizer optimizer) {
  switch (optimizer) {  // no default: a new optimizer must say where it runs
    case Optimizer::cmaes:
    case Optimizer::sade:
    case Optimizer::de:
    case Optimizer::pso: return true;
    case Optimizer::paper_ga:
    case Optimizer::structured: return false;
  }
  return false;
}

const pagmo_lane::Entry& pagmo_module(Optimizer optimizer) {
  static std::mutex mutex;
  static const pagmo_lane::Entry* loaded = nullptr;  // a failure is not kept: the next call looks again
  const std::lock_guard lock(mutex);
  if (loaded) return *loaded;
  std::string report;
  for (const Candidate& where : candidates()) {
    std::string why;
    if ((loaded = try_load(where.file, why))) return *loaded;
    report.append("\n  ").append(where.file).append(where.how).append(": ").append(why);
  }
  throw std::runtime_error(std::string("planner.optimizer ") + to_string(optimizer) +
                           " runs in heptaplan's pagmo module, which could not be loaded; looked for:" + report +
                           "\nInstall " + kFile +
                           " in one of these places, set HEPTAPLAN_PAGMO_MODULE to its path, "
                           "or choose planner.optimizer paper-ga, which needs no module");
}

}  // namespace heptaplan
