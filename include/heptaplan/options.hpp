// How to plan. Every default of the paper's settings is the paper's value; the rest are
// heptaplan's own. `optimizer = paper_ga` with `duration.search = ga` is the paper's method.
#pragma once

#include <cstdint>

namespace heptaplan {

// The path search: the paper's death-penalty GA, a pagmo2 optimizer ranking candidates by
// feasibility rules, or the structured search (gradient-based local solves from a few starts).
enum class Optimizer { paper_ga, cmaes, sade, de, pso, structured };
// The duration search: the paper's GA over T, or the exact optimum over the feasible set of T.
enum class DurationSearch { ga, exact };

// What a plan minimises: the paper's joint travelling distance (Eq. 9) and then Eq. 11, or the
// duration T itself (the least T at which every limit holds).
enum class Objective { length, time };

// The path's family: one 7th-degree polynomial per joint (the paper's), a C3 chain of them
// through via points (pieces), or the one and, where it fails or via points are given, the chain.
enum class PathFamily { single, pieces, automatic };

const char* to_string(Optimizer optimizer);             // "paper-ga", "cmaes", ...
const char* to_string(PathFamily family);               // "single", "pieces", "auto"
const char* to_string(DurationSearch duration_search);  // "ga", "exact"
const char* to_string(Objective objective);             // "length", "time"

struct Range {
  double min = 0.0, max = 0.0;
};

// The paper's real-coded GA, shared by both steps of its method.
struct GeneticOptions {
  int population = 20;
  double mutation_rate = 0.3;
  double selection_rate = 0.5;  // fraction of the population kept each generation
};

// Step 1: the joint path.
struct PathOptions {
  // automatic: pieces when one polynomial finds no path (or the problem has via points); the
  // paper's GA (paper_ga) always plans the single polynomial, as the paper does.
  PathFamily family = PathFamily::automatic;
  Optimizer optimizer = Optimizer::structured;
  int generations = 100;              // of the paper's GA
  Range coefficients{-100.0, 100.0};  // range of a6 and a7 of every joint
  long evaluations = 0;               // path evaluations; 0 = the default (structured: until its first certified path)
  int population = 0;                 // of a pagmo optimizer; 0 = its default
  int lanes = 1;                      // independent restart chains sharing the evaluations
  double min_clearance = 0.0;         // m: the certified clearance a success must keep
};

// Step 2: the total time T.
struct DurationOptions {
  DurationSearch search = DurationSearch::exact;
  int generations = 1000;      // of the paper's GA
  Range range{0.0, 100.0};     // s, searched for T (T itself must be > 0)
  double torque_weight = 0.9;  // the weighting factor a of Eq. 11
};

struct Options {
  std::uint64_t seed = 1;
  Objective objective = Objective::length;
  int samples = 101;         // points of r checked along the path while searching (and Eq. 11's)
  double time_limit = 10.0;  // s of wall time per plan
  GeneticOptions ga;
  PathOptions path;
  DurationOptions duration;
};

}  // namespace heptaplan
