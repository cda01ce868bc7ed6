// The planner keys, once: the scene file's `planner:` section and result.json's "settings"
// both go through this list, so a key's name, its place in Options and the values it takes
// are written down in one place.
#pragma once

#include "heptaplan/options.hpp"

#include <array>
#include <cstddef>
#include <limits>

namespace heptaplan::option_keys {

// Caps that keep a hostile scene from exhausting memory or time before the deadline applies
// (the Python bindings hold objects built in code to the same).
inline constexpr std::size_t kMaxLinks = 100;        // step 2's torque profile costs O(links^2) a point
inline constexpr std::size_t kMaxVertices = 10'000;  // the simplicity check is quadratic in them
inline constexpr int kMaxPopulation = 100'000;
inline constexpr int kMaxSamples = 1'000'001;
inline constexpr int kMaxLanes = 1024;  // parallel restart chains, each with its own population

// What values a key takes (the field's type says how it is written).
struct Seed {};  // any unsigned 64-bit integer
struct Whole {   // an integer in [min, max]
  int min = 0, max = std::numeric_limits<int>::max();
};
struct Fraction {};       // in [0, 1]
struct SelectionRate {};  // in [0, 1], and keeps 1 .. population - 1 individuals
struct Positive {};
struct NonNegative {};
struct AnyRange {};       // [lo, hi], lo < hi
struct RangeFromZero {};  // [lo, hi], 0 <= lo < hi
struct Choice {};         // one of an enum's names (names_of)

// An enum's values in the order its names are listed in messages.
inline constexpr std::array kOptimizers = {Optimizer::structured, Optimizer::cmaes, Optimizer::sade,
                                           Optimizer::de,         Optimizer::pso,   Optimizer::paper_ga};
inline constexpr std::array kDurationSearches = {DurationSearch::ga, DurationSearch::exact};
inline constexpr std::array kObjectives = {Objective::length, Objective::time};
inline constexpr std::array kPathFamilies = {PathFamily::automatic, PathFamily::single, PathFamily::pieces};
inline constexpr const auto& values_of(PathFamily) { return kPathFamilies; }
inline constexpr const auto& values_of(Optimizer) { return kOptimizers; }
inline constexpr const auto& values_of(Objective) { return kObjectives; }
inline constexpr const auto& values_of(DurationSearch) { return kDurationSearches; }

// Calls visit(name, field, rule) for every key, in the order the scene reader checks them.
// `O` is Options or const Options.
template <class O, class Visit>
void for_each(O& o, Visit&& visit) {
  visit("seed", o.seed, Seed{});
  visit("population", o.ga.population, Whole{2, kMaxPopulation});
  visit("path_generations", o.path.generations, Whole{1});
  visit("trajectory_generations", o.duration.generations, Whole{1});
  visit("mutation_rate", o.ga.mutation_rate, Fraction{});
  visit("selection_rate", o.ga.selection_rate, SelectionRate{});
  visit("coefficient_range", o.path.coefficients, AnyRange{});
  visit("duration_range", o.duration.range, RangeFromZero{});
  visit("torque_weight", o.duration.torque_weight, Fraction{});
  visit("samples", o.samples, Whole{3, kMaxSamples});
  visit("duration_search", o.duration.search, Choice{});
  visit("optimizer", o.path.optimizer, Choice{});
  visit("evaluations", o.path.evaluations, Whole{1});
  visit("optimizer_population", o.path.population, Whole{7, kMaxPopulation});  // 7: the fewest pagmo's sade accepts
  visit("lanes", o.path.lanes, Whole{1, kMaxLanes});
  visit("min_clearance", o.path.min_clearance, NonNegative{});
  visit("time_limit", o.time_limit, Positive{});
  visit("objective", o.objective, Choice{});  // after duration_search: `time` needs the exact one
  visit("path", o.path.family, Choice{});
}

}  // namespace heptaplan::option_keys
