// The boundary between the core and heptaplan_pagmo, the module that runs pagmo2's optimizers.
//
// libpagmo's static initialisers cost ~9 ms of CPU and ~16 MB of touched pages in every process
// that links it (docs/benchmarks.md, "Process start"), so the core does not link it: the
// pagmo-using code (pagmo_lane.cpp) is a separately built shared module that the core loads
// with dlopen the first time a pagmo optimizer is selected (pagmo_module.cpp).
//
// The module runs one restart chain ("lane") of evolutionary_search.cpp and knows the problem
// only through LaneHost, which the core implements: the module links neither the core nor TBB,
// so it holds no second copy of the core's code or state, and the lanes' parallelism and
// their order stay in the core. Both sides are built from this header by the same build: the
// loader takes a module whose entry has the core's build id (a random one per build tree),
// interface version and layout only.
#pragma once

#include "core/deadline.hpp"
#include "heptaplan/options.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace heptaplan::pagmo_lane {

// splitmix64's finaliser: well-spread seeds from small inputs (the lanes' seeds, and a lane's
// seeds of its populations and algorithms).
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct Incumbent {
  std::vector<double> genes;
  double distance = 0.0;
  int generation = 0;
};

struct LaneResult {
  std::optional<Incumbent> best, first;
  std::vector<double> history;  // the lane's best certified fitness after each generation
  long evaluations = 0, rejected = 0;
  int restarts = 0, samples_added = 0;
  // The best-ranked champion's objective, and its violation (for a lane without a path).
  double least_objective = std::numeric_limits<double>::infinity(), violation = 0.0;
  std::vector<double> least_genes;  // that champion's genes
};

// Proof-only certification of a champion: on failure, `witness` is an r where it fails.
struct Check {
  bool certified = false;
  double witness = 0.0;
};

// What a lane asks of the core: feasibility.hpp's ranking and the continuous certificate.
// One host per lane; objective() is called from pagmo's evaluations, the rest between them.
class LaneHost {
 public:
  virtual double objective(std::span<const double> genes) const = 0;  // PathEvaluator::objective
  virtual double infeasible_offset() const = 0;
  virtual double coarse_offset() const = 0;
  virtual double out_of_range_offset() const = 0;
  virtual Check certify(std::span<const double> genes) const = 0;
  virtual bool add_sample(double r) = 0;  // false when r is checked already

 protected:
  ~LaneHost() = default;
};

struct LaneSpec {
  Optimizer kind = Optimizer::sade;
  int population = 0;         // individuals
  long budget = 0;            // evaluations, once a certified path is known
  std::uint64_t seed = 0;     // the lane's own
  std::size_t dimension = 1;  // 2N coefficients
  double lo = 0.0, hi = 1.0;  // options.path.coefficients
  const Deadline* deadline = nullptr;
};

using RunLane = LaneResult (*)(const LaneSpec&, LaneHost&);

// Bumped whenever anything in this header changes meaning.
inline constexpr int kVersion = 2;

// The layout both sides must agree on: the sizes of the types that cross.
using Layout = std::array<std::size_t, 5>;
inline constexpr Layout layout() {
  return {sizeof(LaneSpec), sizeof(LaneResult), sizeof(Incumbent), sizeof(Deadline), sizeof(Check)};
}

struct Entry {
  int version;        // kVersion
  const char* build;  // HEPTAPLAN_BUILD_ID of the module's build
  Layout layout;
  RunLane run_lane;
};

}  // namespace heptaplan::pagmo_lane

// The module's one exported symbol.
extern "C" const heptaplan::pagmo_lane::Entry* heptaplan_pagmo_entry();
