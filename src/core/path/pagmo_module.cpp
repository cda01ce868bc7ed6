// The loader of heptaplan_pagmo (pagmo_module.hpp). dlopen, so that a process that never selects
// a pagmo optimizer never maps libpagmo nor runs its static initialisers.
#include "core/path/pagmo_module.hpp"

#include "core/modules/module_loader.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

namespace heptaplan {
namespace {

constexpr const char* kFile = HEPTAPLAN_PAGMO_FILE;  // heptaplan_pagmo.so

// Why the module's entry is not of this build (empty when it is).
std::string mismatch(const void* found) {
  const auto* entry = static_cast<const pagmo_lane::Entry*>(found);
  return module_loader::other_build(entry->version, entry->build, entry->layout == pagmo_lane::layout(),
                                    pagmo_lane::kVersion);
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
  const module_loader::Loaded found =
      module_loader::load({kFile, "HEPTAPLAN_PAGMO_MODULE", "heptaplan_pagmo_entry", &mismatch});
  if ((loaded = static_cast<const pagmo_lane::Entry*>(found.entry))) return *loaded;
  const std::string& report = found.report;
  throw std::runtime_error(std::string("planner.optimizer ") + to_string(optimizer) +
                           " runs in heptaplan's pagmo module, which could not be loaded; looked for:" + report +
                           "\nInstall " + kFile +
                           " in one of these places, set HEPTAPLAN_PAGMO_MODULE to its path, "
                           "or choose planner.optimizer paper-ga, which needs no module");
}

}  // namespace heptaplan
