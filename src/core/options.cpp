#include "heptaplan/options.hpp"

namespace heptaplan {

const char* to_string(Optimizer optimizer) {
  switch (optimizer) {
    case Optimizer::paper_ga: return "paper-ga";
    case Optimizer::cmaes: return "cmaes";
    case Optimizer::sade: return "sade";
    case Optimizer::de: return "de";
    case Optimizer::pso: return "pso";
    case Optimizer::structured: return "structured";
  }
  return "unknown";
}

const char* to_string(DurationSearch duration_search) {
  return duration_search == DurationSearch::exact ? "exact" : "ga";
}

const char* to_string(PathFamily family) {
  switch (family) {
    case PathFamily::single: return "single";
    case PathFamily::pieces: return "pieces";
    case PathFamily::automatic: return "auto";
  }
  return "unknown";
}

const char* to_string(Objective objective) { return objective == Objective::time ? "time" : "length"; }

}  // namespace heptaplan
