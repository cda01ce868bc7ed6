// The loader of heptaplan_pagmo (pagmo_module.hpp). dlopen, so that a process that never selects
// a pagmo optimizer never maps libpagmo nor runs its static initialisers.
#include "core/path/pagmo_module.hpp"

#include "core/modules/module_loader.hpp"

#include <stdexcept>
#include <string>

namespace heptaplan {
namespace {

constexpr const char* kFile = HEPTAPLAN_PAGMO_FILE;  // heptaplan_pagmo.so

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
  std::string report;
  if (const auto* entry = module_loader::load_entry<pagmo_lane::Entry>(
          kFile, "HEPTAPLAN_PAGMO_MODULE", "heptaplan_pagmo_entry", pagmo_lane::kVersion, pagmo_lane::layout(), report))
    return *entry;
  throw std::runtime_error(std::string("planner.optimizer ") + to_string(optimizer) +
                           " runs in heptaplan's pagmo module, which could not be loaded; looked for:" + report +
                           "\nInstall " + kFile +
                           " in one of these places, set HEPTAPLAN_PAGMO_MODULE to its path, "
                           "or choose planner.optimizer paper-ga, which needs no module");
}

}  // namespace heptaplan
