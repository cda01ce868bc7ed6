// The path search by pagmo2's optimizers on the feasibility rules (feasibility.hpp), the core's
// half: the lanes, their hosts and the merge. The pagmo half, one lane, is the module
// heptaplan_pagmo (pagmo_lane.hpp), loaded the first time this search runs.
//
// The evaluation budget is shared by options.path.lanes independent restart chains, each with its
// own seeds (from options.seed and the lane's index) and its own adaptive samples, run in
// parallel by TBB. Nothing a lane computes depends on another lane or on the thread count, so
// the result is the same on any number of threads.
#include "core/path/feasibility.hpp"
#include "core/path/pagmo_lane.hpp"
#include "core/path/pagmo_module.hpp"
#include "core/path/path_search.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace heptaplan {
namespace {

using pagmo_lane::LaneResult;

constexpr long kDefaultEvaluations = 2500;  // the budget docs/method.md chose by measurement

int default_population(Optimizer kind) { return kind == Optimizer::cmaes ? 10 : 20; }

// A lane's view of the problem: its own evaluator (its adaptive samples are its own).
class Host final : public pagmo_lane::LaneHost {
 public:
  Host(const Problem& problem, const Options& options, const Deadline& deadline)
      : problem_(problem), options_(options), deadline_(deadline), evaluator_(problem, options) {}

  double objective(std::span<const double> genes) const override { return evaluator_.objective(evaluator_(genes)); }
  double infeasible_offset() const override { return evaluator_.infeasible_offset(); }
  double coarse_offset() const override { return evaluator_.coarse_offset(); }
  double out_of_range_offset() const override { return evaluator_.out_of_range_offset(); }
  pagmo_lane::Check certify(std::span<const double> genes) const override {
    const CandidateCheck check =
        certify_candidate(problem_, evaluator_.world_index(), options_, chromosome::decode(problem_, genes), deadline_);
    return {check.certified, check.witness};
  }
  bool add_sample(double r) override { return evaluator_.add_sample(r); }

 private:
  const Problem& problem_;
  const Options& options_;
  const Deadline& deadline_;
  PathEvaluator evaluator_;
};

pagmo_lane::LaneSpec lane_spec(const Problem& problem, const Options& options, int index, long budget,
                               const Deadline& deadline) {
  pagmo_lane::LaneSpec spec;
  spec.kind = options.path.optimizer;
  spec.population = options.path.population > 0 ? options.path.population : default_population(spec.kind);
  spec.budget = budget;
  spec.seed = pagmo_lane::mix(options.seed ^ pagmo_lane::mix(static_cast<std::uint64_t>(index) + 1));
  spec.dimension = 2 * problem.start.size();
  spec.lo = options.path.coefficients.min;
  spec.hi = options.path.coefficients.max;
  spec.deadline = &deadline;
  return spec;
}

}  // namespace

PathSearchResult evolutionary_search(const Problem& problem, const Options& options, const Deadline& deadline) {
  const pagmo_lane::RunLane run_lane = pagmo_module(options.path.optimizer).run_lane;
  const int lanes = std::max(1, options.path.lanes);
  const long total = options.path.evaluations > 0 ? options.path.evaluations : kDefaultEvaluations;
  const long budget = (total + lanes - 1) / lanes;
  std::vector<LaneResult> results(static_cast<std::size_t>(lanes));
  tbb::parallel_for(0, lanes, [&](int i) {
    Host host(problem, options, deadline);
    results[static_cast<std::size_t>(i)] = run_lane(lane_spec(problem, options, i, budget, deadline), host);
  });

  // Lanes in index order, so ties go to the lower index whatever finished first.
  PathSearchResult out;
  out.optimizer = options.path.optimizer;
  const LaneResult* winner = nullptr;
  double least = std::numeric_limits<double>::infinity();
  const std::vector<double>* closest = nullptr;
  std::size_t generations = 0;
  for (const LaneResult& r : results) {
    out.ga.evaluations += r.evaluations;
    out.ga.rejected += r.rejected;
    out.restarts += r.restarts;
    out.samples_added += r.samples_added;
    if (r.least_objective < least) least = r.least_objective, out.violation = r.violation, closest = &r.least_genes;
    generations = std::max(generations, r.history.size());
    if (r.best && (!winner || r.best->distance < winner->best->distance)) winner = &r;
  }
  // history[g]: the best over lanes after generation g + 1 (a lane that ended keeps its last).
  out.ga.history.assign(generations, 0.0);
  for (const LaneResult& r : results)
    for (std::size_t g = 0; g < generations; ++g)
      if (!r.history.empty())
        out.ga.history[g] = std::max(out.ga.history[g], r.history[std::min(g, r.history.size() - 1)]);
  for (const LaneResult& r : results)
    if (r.first && (!out.ga.escape || r.first->generation < out.ga.escape->generation))
      out.ga.escape = Individual{r.first->genes, 1.0 / r.first->distance, r.first->generation};
  if (!winner) {
    if (closest && !closest->empty()) out.closest = *closest;
    return out;
  }

  out.found = true;
  out.violation = 0.0;
  out.ga.best = Individual{winner->best->genes, 1.0 / winner->best->distance, winner->best->generation};
  out.path = chromosome::decode(problem, winner->best->genes);
  out.fitness = out.ga.best.fitness;
  return out;
}

}  // namespace heptaplan
