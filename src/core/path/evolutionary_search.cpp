// The path search by pagmo2's optimizers on the feasibility rules (feasibility.hpp). pagmo's
// headers stay in this file: they are heavy to compile.
//
// The evaluation budget is shared by options.path.lanes independent restart chains, each with its
// own seeds (from options.seed and the lane's index) and its own adaptive samples, run in
// parallel by TBB. Nothing a lane computes depends on another lane or on the thread count, so
// the result is the same on any number of threads.
#include "core/path/feasibility.hpp"
#include "core/path/path_search.hpp"

#include <tbb/parallel_for.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <optional>
#include <utility>

namespace heptaplan {
namespace {

constexpr long kDefaultEvaluations = 2500;  // the budget docs/method.md chose by measurement
constexpr int kStallGenerations = 15;       // generations without a better champion before a restart
constexpr double kCollapsed = 1e-9;         // population spread (unit box) that also means a stall
constexpr int kCertifyEvery = 10;           // generations between certifications of a pending champion
constexpr int kFruitlessRestarts = 3;       // restarts in a row that improve on no incumbent: converged
constexpr long kNoPathExtension = 8;        // a lane without a certified path may spend this many budgets

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser: well-spread seeds from small inputs
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

int default_population(Optimizer kind) { return kind == Optimizer::cmaes ? 10 : 20; }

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
  const PathEvaluator* evaluator = nullptr;
  double lo = 0.0, hi = 1.0;
  std::size_t dim = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    thread_local std::vector<double> genes;
    genes.resize(dim);
    for (std::size_t i = 0; i < dim; ++i) genes[i] = gene(x[i], lo, hi);
    return {evaluator->objective((*evaluator)(genes))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, 0.0), pagmo::vector_double(dim, 1.0)};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
};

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
};

class Lane {
 public:
  Lane(const Problem& problem, const Options& options, int index, long budget, const Deadline& deadline)
      : problem_(problem),
        options_(options),
        deadline_(deadline),
        evaluator_(problem, options),
        budget_(budget),
        seed_(mix(options.seed ^ mix(static_cast<std::uint64_t>(index) + 1))),
        kind_(options.path.optimizer),
        size_(options.path.population > 0 ? options.path.population : default_population(kind_)),
        udp_{&evaluator_, options.path.coefficients.min, options.path.coefficients.max, 2 * problem.start.size()} {}
  Lane(const Lane&) = delete;  // udp_ points at evaluator_
  Lane& operator=(const Lane&) = delete;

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
        out_.violation = 0.0;  // the offsets ascend: the last one below f is its tier's
        for (double offset :
             {evaluator_.infeasible_offset(), evaluator_.coarse_offset(), evaluator_.out_of_range_offset()})
          if (f >= offset) out_.violation = f - offset;
      }
      if (f < evaluator_.infeasible_offset() && (!out_.best || f < out_.best->distance))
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
    const CandidateCheck check = certify_candidate(problem_, evaluator_.world_index(), options_,
                                                   chromosome::decode(problem_, candidate.genes), deadline_);
    if (check.certified) {
      out_.best = candidate;
      if (!out_.first) out_.first = out_.best;
      return;
    }
    ++out_.rejected;
    if (evaluator_.add_sample(check.witness)) {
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

  const Problem& problem_;
  const Options& options_;
  const Deadline& deadline_;
  PathEvaluator evaluator_;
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

}  // namespace

PathSearchResult evolutionary_search(const Problem& problem, const Options& options, const Deadline& deadline) {
  const int lanes = std::max(1, options.path.lanes);
  const long total = options.path.evaluations > 0 ? options.path.evaluations : kDefaultEvaluations;
  const long budget = (total + lanes - 1) / lanes;
  std::vector<LaneResult> results(static_cast<std::size_t>(lanes));
  tbb::parallel_for(0, lanes, [&](int i) {
    results[static_cast<std::size_t>(i)] = Lane(problem, options, i, budget, deadline).run();
  });

  // Lanes in index order, so ties go to the lower index whatever finished first.
  PathSearchResult out;
  out.optimizer = options.path.optimizer;
  const LaneResult* winner = nullptr;
  double least = std::numeric_limits<double>::infinity();
  std::size_t generations = 0;
  for (const LaneResult& r : results) {
    out.ga.evaluations += r.evaluations;
    out.ga.rejected += r.rejected;
    out.restarts += r.restarts;
    out.samples_added += r.samples_added;
    if (r.least_objective < least) least = r.least_objective, out.violation = r.violation;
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
  if (!winner) return out;

  out.found = true;
  out.violation = 0.0;
  out.ga.best = Individual{winner->best->genes, 1.0 / winner->best->distance, winner->best->generation};
  out.path = chromosome::decode(problem, winner->best->genes);
  out.fitness = out.ga.best.fitness;
  return out;
}

}  // namespace heptaplan
