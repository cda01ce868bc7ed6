// heptaplan_pagmo, the module (pagmo_lane.hpp): one restart chain of the path search by
// pagmo2's optimizers on the feasibility rules. pagmo's headers stay in this file: they are
// heavy to compile, and libpagmo is linked by this module only.
//
// A lane has its own seeds (LaneSpec::seed) and its own adaptive samples (through its host), so
// nothing it computes depends on another lane or on the thread count.
#include "core/path/pagmo_lane.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

namespace heptaplan::pagmo_lane {
namespace {

constexpr int kStallGenerations = 15;  // generations without a better champion before a restart
constexpr double kCollapsed = 1e-9;    // population spread (unit box) that also means a stall
constexpr int kCertifyEvery = 10;      // generations between certifications of a pending champion
constexpr int kFruitlessRestarts = 3;  // restarts in a row that improve on no incumbent: converged
constexpr long kNoPathExtension = 8;   // a lane without a certified path may spend this many budgets

// One generation per evolve() call, so that the caller decides after each one whether to go on.
pagmo::algorithm make_algorithm(Optimizer kind, unsigned seed) {
  switch (kind) {
    case Optimizer::cmaes:  // step size 0.3 of the unit box; kept inside the box
      return pagmo::algorithm(pagmo::cmaes(1, -1, -1, -1, -1, 0.3, 1e-12, 1e-12, true, true, seed));
    case Optimizer::sade: return pagmo::algorithm(pagmo::sade(1, 2, 1, 1e-12, 1e-12, true, seed));
    case Optimizer::de: return pagmo::algorithm(pagmo::de(1, 0.8, 0.9, 2, 1e-12, 1e-12, seed));
    case Optimizer::pso: return pagmo::algorithm(pagmo::pso(1, 0.7298, 2.05, 2.05, 0.5, 5, 2, 4, true, seed));
    case Optimizer::paper_ga:
    case Optimizer::structured: break;
  }
  throw std::invalid_argument("evolutionary_search: not a pagmo optimizer");
}

// The chromosome as a point of the unit box, so that step sizes are relative to the range.
double gene(double x, double lo, double hi) { return lo + (hi - lo) * x; }

// pagmo's user-defined problem: the ranking as one objective over the unit box.
struct PagmoProblem {
  const LaneHost* host = nullptr;
  double lo = 0.0, hi = 1.0;
  std::size_t dim = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    thread_local std::vector<double> genes;
    genes.resize(dim);
    for (std::size_t i = 0; i < dim; ++i) genes[i] = gene(x[i], lo, hi);
    return {host->objective(genes)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, 0.0), pagmo::vector_double(dim, 1.0)};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

class Lane {
 public:
  Lane(const LaneSpec& spec, LaneHost& host)
      : host_(host),
        deadline_(*spec.deadline),
        budget_(spec.budget),
        seed_(spec.seed),
        kind_(spec.kind),
        size_(spec.population),
        udp_{&host, spec.lo, spec.hi, spec.dimension} {}

  LaneResult run() {
    restart(std::nullopt);
    for (int generation = 1; spent() < limit() && fruitless_ < kFruitlessRestarts; ++generation) {
      if (deadline_.expired()) break;  // the single place where the deadline stops the search
      population_ = algorithm_.evolve(population_);
      const double f = population_.champion_f()[0];
      if (f < last_champion_ * (1 - 1e-12))
        last_champion_ = f, stalled_ = 0;
      else
        ++stalled_;
      if (f < out_.least_objective) {
        out_.least_objective = f;
        out_.least_genes = genes(population_.champion_x());
        out_.violation = 0.0;  // the offsets ascend: the last one below f is its tier's
        for (double offset : {host_.infeasible_offset(), host_.coarse_offset(), host_.out_of_range_offset()})
          if (f >= offset) out_.violation = f - offset;
      }
      if (f < host_.infeasible_offset() && (!out_.best || f < out_.best->distance))
        pending_ = Incumbent{genes(population_.champion_x()), f, generation};
      const bool stall = stalled_ >= kStallGenerations || spread() < kCollapsed;
      // Certifying costs about ten evaluations: the champion waits until the lane stalls,
      // ends or has run kCertifyEvery generations, and only the latest is checked.
      if (pending_ && (stall || spent() >= budget_ || generation % kCertifyEvery == 0)) consider();
      out_.history.push_back(out_.best ? 1.0 / out_.best->distance : 0.0);
      if (stall) {
        ++out_.restarts;
        fruitless_ = out_.best && out_.best->distance == distance_at_restart_ ? fruitless_ + 1 : 0;
        distance_at_restart_ = out_.best ? out_.best->distance : 0.0;
        restart(std::nullopt);
      }
    }
    out_.evaluations = spent();
    return std::move(out_);
  }

 private:
  std::vector<double> genes(const pagmo::vector_double& x) const {
    std::vector<double> g(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) g[i] = gene(x[i], udp_.lo, udp_.hi);
    return g;
  }

  // The budget once a certified path is known; until then the lane goes on a while longer.
  long limit() const { return out_.best ? budget_ : kNoPathExtension * budget_; }

  long spent() const { return used_ + static_cast<long>(population_.get_problem().get_fevals()); }

  unsigned next_seed() { return static_cast<unsigned>(mix(seed_ + ++draws_)); }

  // A fresh algorithm (its adapted state forgotten) on a fresh random population, or on the
  // same individuals re-evaluated when the checked points have changed.
  void restart(const std::optional<std::vector<pagmo::vector_double>>& keep) {
    used_ = spent();
    pagmo::population fresh(pagmo::problem(udp_), keep ? 0u : static_cast<pagmo::population::size_type>(size_),
                            next_seed());
    if (keep)
      for (const auto& x : *keep) fresh.push_back(x);
    population_ = std::move(fresh);
    algorithm_ = make_algorithm(kind_, next_seed());
    last_champion_ = population_.champion_f()[0];
    stalled_ = 0;
  }

  // A champion feasible at the checked points and shorter than the incumbent: certified, it
  // becomes the incumbent; else the r where it fails is checked from now on.
  void consider() {
    const Incumbent candidate = *std::exchange(pending_, std::nullopt);
    const Check check = host_.certify(candidate.genes);
    if (check.certified) {
      out_.best = candidate;
      if (!out_.first) out_.first = out_.best;
      return;
    }
    ++out_.rejected;
    if (host_.add_sample(check.witness)) {
      ++out_.samples_added;
      restart(population_.get_x());
    } else {  // nothing new to check: leave this basin
      ++out_.restarts;
      restart(std::nullopt);
    }
  }

  double spread() const {
    const auto& x = population_.get_x();
    double widest = 0.0;
    for (const auto& xi : x)
      for (std::size_t d = 0; d < xi.size(); ++d) widest = std::max(widest, std::abs(xi[d] - x[0][d]));
    return widest;
  }

  LaneHost& host_;
  const Deadline& deadline_;
  long budget_;
  std::uint64_t seed_, draws_ = 0;
  Optimizer kind_;
  int size_;
  PagmoProblem udp_;
  pagmo::population population_;
  pagmo::algorithm algorithm_;
  long used_ = 0;
  double last_champion_ = 0.0;
  int stalled_ = 0;
  int fruitless_ = 0;  // restarts in a row after which the incumbent stayed the same
  double distance_at_restart_ = 0.0;
  std::optional<Incumbent> pending_;  // the shortest feasible at the checked points, not yet certified
  LaneResult out_;
};

LaneResult run_lane(const LaneSpec& spec, LaneHost& host) { return Lane(spec, host).run(); }

}  // namespace
}  // namespace heptaplan::pagmo_lane

extern "C" __attribute__((visibility("default"))) const heptaplan::pagmo_lane::Entry* heptaplan_pagmo_entry() {
  static constexpr heptaplan::pagmo_lane::Entry entry{heptaplan::pagmo_lane::kVersion, HEPTAPLAN_BUILD_ID,
                                                      heptaplan::pagmo_lane::layout(),
                                                      &heptaplan::pagmo_lane::run_lane};
  return &entry;
}
