// Finding and loading one of heptaplan's optional modules (heptaplan_pagmo, heptaplan_ompl): a
// shared object the core opens with dlopen on first use, so that a process that never uses it
// never maps its libraries nor runs their static initialisers.
#pragma once

#include <functional>
#include <mutex>
#include <string>

namespace heptaplan::module_loader {

// What a module is called and how its entry is taken.
struct Module {
  const char* file;      // e.g. heptaplan_pagmo.so
  const char* variable;  // the environment variable that names it, e.g. HEPTAPLAN_PAGMO_MODULE
  const char* symbol;    // its one exported C function, returning a pointer to its entry
  // Why the entry (never null) is not of this build; empty when it is.
  std::function<std::string(const void* entry)> mismatch;
};

struct Loaded {
  const void* entry = nullptr;  // null when none loaded
  std::string report;           // when null: "\n  <file> (<how>): <why>" per place looked in
};

// The entry of the first file that loads and that `module.mismatch` accepts, looking
//   1. at $<variable> when it is set, and nowhere else;
//   2. by name in each folder the dynamic loader searches for the file that holds the core: the
//      run path an installed heptaplan::core gives its users (so that a relocated install finds
//      its own module), LD_LIBRARY_PATH;
//   3. in <libdir>/heptaplan/ of the folder of the file that holds the core (the executable, or
//      the shared object the static core is linked into) and of each of its ancestors: the
//      build tree, and an installed tree wherever it was moved;
//   4. in <libdir>/heptaplan/ of the prefix this build was configured to install into.
// A module found is kept loaded for the life of the process.
Loaded load(const Module& module);

// For Module::mismatch: why an entry of interface `version` from build `build`, whose types have
// the core's layout or not, is not this build's module of interface `expected` (empty when it is).
std::string other_build(int version, const char* build, bool same_layout, int expected);

// The entry of the module in `file`, exported as `symbol`, of interface `version` and `layout`
// (its boundary header's Entry: version, build and layout first), looked for as load() does.
// Once found it is kept for the process; a failure is not kept, the next call looks again.
// Null when none loads, with the places looked in (Loaded::report) in `report`.
template <class Entry>
const Entry* load_entry(const char* file, const char* variable, const char* symbol, int version,
                        const decltype(Entry::layout)& layout, std::string& report) {
  static std::mutex mutex;
  static const Entry* loaded = nullptr;
  const std::lock_guard lock(mutex);
  if (loaded) return loaded;
  auto mismatch = [&](const void* found) {
    const auto* entry = static_cast<const Entry*>(found);
    return other_build(entry->version, entry->build, entry->layout == layout, version);
  };
  const Loaded found = load({file, variable, symbol, mismatch});
  loaded = static_cast<const Entry*>(found.entry);
  if (!loaded) report = found.report;
  return loaded;
}

}  // namespace heptaplan::module_loader
