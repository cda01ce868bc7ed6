// The lookup of module_loader.hpp, shared by heptaplan_pagmo's and heptaplan_ompl's loaders.
#include "core/modules/module_loader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

namespace heptaplan::module_loader {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLibDir = HEPTAPLAN_LIBDIR;                    // lib, relative to a prefix
constexpr const char* kInstalledDir = HEPTAPLAN_MODULE_INSTALL_DIR;  // the configured prefix's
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

// A place to look, and how it is named in the report.
struct Candidate {
  std::string file;
  std::string how;
};

std::vector<Candidate> candidates(const Module& module) {
  if (const char* chosen = std::getenv(module.variable); chosen && *chosen)
    return {{chosen, std::string(" ($") + module.variable + ")"}};
  std::vector<Candidate> out;
  for (const fs::path& folder : loader_folders())
    out.push_back({(folder / module.file).string(), " (the loader's search path)"});
  if (const auto folder = own_folder()) {
    fs::path dir = *folder;
    for (int up = 0; up <= kAncestors && !dir.empty(); ++up, dir = dir.parent_path()) {
      out.push_back({(dir / kLibDir / "heptaplan" / module.file).string(), ""});
      if (dir == dir.root_path()) break;
    }
  }
  out.push_back({(fs::path(kInstalledDir) / module.file).string(), " (the configured install)"});
  return out;
}

// The entry of the module at `where`, or null with the reason in `why`.
const void* try_load(const Module& module, const std::string& where, std::string& why) {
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
  using EntryFunction = const void* (*)();
  const auto entry_function = reinterpret_cast<EntryFunction>(dlsym(handle, module.symbol));
  const void* entry = entry_function ? entry_function() : nullptr;
  if (!entry) {
    why = std::string("no ") + module.symbol + " in it";
  } else if (why = module.mismatch(entry); why.empty()) {
    return entry;  // kept loaded: its code runs until the process ends
  }
  dlclose(handle);
  return nullptr;
}

}  // namespace

Loaded load(const Module& module) {
  Loaded out;
  for (const Candidate& where : candidates(module)) {
    std::string why;
    if ((out.entry = try_load(module, where.file, why))) return out;
    out.report.append("\n  ").append(where.file).append(where.how).append(": ").append(why);
  }
  return out;
}

std::string other_build(int version, const char* build, bool same_layout, int expected) {
  if (version == expected && std::strcmp(build, HEPTAPLAN_BUILD_ID) == 0 && same_layout) return {};
  return std::string("from another build of heptaplan (build ") + build + ", interface " + std::to_string(version) +
         "; this one: build " + HEPTAPLAN_BUILD_ID + ", interface " + std::to_string(expected) + ")";
}

}  // namespace heptaplan::module_loader
