#include "core/path/structured_search.hpp"

#include "core/math/polynomial.hpp"
#include "core/model/arm_reach.hpp"
#include "core/path/feasibility.hpp"
#include "core/path/gene_model.hpp"
#include "core/path/gene_scaling.hpp"
#include "core/path/linear_family.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace heptaplan {
namespace {

constexpr long kDefaultEvaluations = 300;  // the default budget, x kNoPathExtension while no path is found
constexpr long kNoPathExtension = 8;       // without a certified path the search may spend this many budgets
constexpr int kPatience = 3;               // certified starts in a row that improve nothing: converged
constexpr int kRefinements = 16;           // certify, add the witness, solve again: at most this often
constexpr int kRounds = 6;                 // phase 2's working-set rounds per refinement
constexpr int kSolveEvaluations = 400;     // objective calls per NLopt solve
// Phase 1 gives a start up once its worst deficit has not fallen by kStallGain in kStall
// evaluations: L-BFGS is then circling a local minimum of the penalty that a new start escapes
// sooner (docs/method.md, "When phase 1 gives a start up").
constexpr int kStall = 30;
constexpr double kStallGain = 0.01;
constexpr double kDelta = 1e-3;     // clearance kept above the margin at the samples, x the arm's reach
constexpr double kBand = 0.05;      // working-set band above the target, x the arm's reach
constexpr double kJointBand = 0.2;  // rad: joint bounds within this are in the working set
constexpr double kCapBand = 0.1;    // derivative caps within this share of them, likewise
// The share of a cap kept at the samples: a degree-7 piece's jerk peaks between them, near its
// ends by up to ~1% more (measured on random scenes' chains).
constexpr double kCapShare = 0.97;
// A polish (structured_polish) keeps this many times delta at the samples, and solves to a looser
// tolerance: a chain's pieces bend more between samples than one polynomial does, and with delta
// alone the certificate found contact between them after every solve (docs/method.md).
constexpr double kPolishDelta = 8.0;
constexpr double kPolishTolerance = 1e-6;
// Random starts draw genes from the coefficient range shrunk by these factors, in turn: most
// full-range genes leave the joint ranges (docs/method.md).
constexpr double kScales[] = {0.05, 0.1, 0.2, 0.4, 1.0};
constexpr int kCandidates = 20;  // random draws per start, the least penalty of which starts it

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Where a derivative of `path` exceeds its cap the most (beyond a relative 1e-9), by its exact
// extrema on every piece; none when every cap holds for all r.
std::optional<double> cap_witness(const JointPath& path, const DerivativeCaps& caps) {
  std::optional<double> witness;
  double worst = 1e-9;
  for (const PathPiece& piece : path.pieces) {
    const double length = piece.end - piece.begin;
    for (std::size_t k = 0; k < caps.size(); ++k) {
      std::vector<double> row(piece.joints[k].begin(), piece.joints[k].end());
      for (int d = 1; d <= 3; ++d) {
        row = polynomial::derivative(row);
        const double scale = std::pow(length, -d), cap = caps[k][static_cast<std::size_t>(d - 1)];
        std::vector<double> at = polynomial::real_roots(polynomial::derivative(row), 0.0, 1.0);
        at.push_back(0.0), at.push_back(1.0);
        for (double u : at) {
          const double excess = std::abs(polynomial::evaluate(row, u)) * scale / cap - 1.0;
          if (excess > worst) worst = excess, witness = piece.begin + u * length;
        }
      }
    }
  }
  return witness;
}

// The paper's chromosome has the same two shapes on every joint of every problem (s6 and s7 of
// linear_family.hpp), so their scaling is worked out once per process (7% of a plan in free
// space, 257 evaluations of the shapes and a Cholesky factorisation).
GeneScaling chromosome_scaling(const LinearFamily& family) {
  static const GeneScaling once(family);
  return once.with_dof(family.dof());
}

// An NLopt problem, destroyed with its scope.
class Solver {
 public:
  Solver(nlopt_algorithm algorithm, unsigned n) : opt_(nlopt_create(algorithm, n)) {}
  ~Solver() { nlopt_destroy(opt_); }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  nlopt_opt get() const { return opt_; }

 private:
  nlopt_opt opt_;
};

struct Candidate {
  std::vector<double> genes;
  double distance = 0.0;
  int start = 0;
};

class Search {
 public:
  // Over the paper's chromosome from every start, or over `family` from its genes zero only.
  Search(const Problem& problem, const WorldIndex& world, const Options& options, const Deadline& deadline,
         std::shared_ptr<const LinearFamily> family = nullptr, DerivativeCaps caps = {})
      : caps_(std::move(caps)),
        problem_(problem),
        options_(options),
        deadline_(deadline),
        reach_(arm_reach(problem.robot)),
        polish_(family != nullptr),
        model_(problem, options, options.path.min_clearance + kBand * reach_ + 2 * kDelta * reach_,
               polish_ ? std::move(family) : chromosome_family(problem, options), caps_.empty() ? 0 : 3),
        scaling_(polish_ ? GeneScaling(model_.family()) : chromosome_scaling(model_.family())),
        index_(world),
        n_(model_.genes()),
        budget_(options.path.evaluations > 0 ? options.path.evaluations : kDefaultEvaluations),
        margin_(options.path.min_clearance) {}

  PathSearchResult run() {
    PathSearchResult out;
    out.optimizer = Optimizer::structured;
    int fruitless = 0;
    for (int start = 1; !deadline_.expired() && !settled() && evaluations_ < limit() && fruitless < kPatience &&
                        (!polish_ || start == 1);
         ++start) {
      std::vector<double> x = start_genes(start);
      const std::optional<Candidate> found = descend(x, start);
      if (found && (!best_ || found->distance < best_->distance * (1 - 1e-9))) {
        best_ = found;
        fruitless = 0;
      } else if (found) {
        ++fruitless;
      }
      if (best_ && !first_) first_ = best_, escape_evaluations_ = evaluations_;
      history_.push_back(best_ ? 1.0 / best_->distance : 0.0);
    }
    out.ga.evaluations = evaluations_;
    out.ga.rejected = rejected_;
    out.ga.history = history_;
    out.restarts = std::max(0, static_cast<int>(history_.size()) - 1);
    out.samples_added = samples_added_;
    if (first_) out.ga.escape = Individual{first_->genes, 1.0 / first_->distance, first_->start};
    out.escape_evaluations = escape_evaluations_;
    if (!best_) {
      out.violation = least_violation();
      if (!least_genes_.empty()) out.closest = least_genes_;
      return out;
    }
    out.found = true;
    out.ga.best = Individual{best_->genes, 1.0 / best_->distance, best_->start};
    out.path = model_.decode(best_->genes);
    out.fitness = out.ga.best.fitness;
    return out;
  }

 private:
  long limit() const { return best_ || polish_ ? budget_ : kNoPathExtension * budget_; }
  // With the default budget the first certified path ends the search: phase 2 has taken it to
  // a local optimum already, and on 300 (scene, seed) pairs the further starts shortened Eq. 9
  // by 0.007% on average (0.14% at most) for 3.5x the evaluations (docs/method.md). An explicit
  // planner.evaluations buys those restarts.
  bool settled() const { return best_ && options_.path.evaluations == 0; }
  double delta() const { return delta_scale_ * kDelta * reach_; }
  double target() const { return margin_ + delta(); }
  bool out_of_time() const { return deadline_.expired() || evaluations_ >= limit() + kSolveEvaluations; }

  // The straight quintic first; after it, the least penalty of kCandidates seeded random draws
  // at the scales of kScales in turn (a cheap global layer: local descent from a bad start ends
  // in one of the penalty's local minima).
  std::vector<double> start_genes(int start) {
    std::vector<double> x(n_, 0.0);
    if (start == 1) return x;  // the straight quintic
    std::mt19937_64 rng(mix(options_.seed ^ mix(static_cast<std::uint64_t>(start))));
    const double lo = options_.path.coefficients.min, hi = options_.path.coefficients.max;
    const double mid = 0.5 * (lo + hi);
    std::vector<double> best = x, y(n_);
    double least = std::numeric_limits<double>::infinity();
    for (int c = 0; c < kCandidates; ++c) {
      const double half = 0.5 * (hi - lo) * kScales[static_cast<std::size_t>(c) % std::size(kScales)];
      for (double& g : y) {
        const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), the same on every library
        g = std::clamp(mid + half * (2 * u - 1), lo, hi);
      }
      double worst = 0.0;
      ++evaluations_;
      const double p = model_.penalty(y, margin_ + 2 * delta(), target(), worst, {}, least);
      if (p < least) least = p, best = y;
    }
    return best;
  }

  // Phases 1 and 2 and certification from x, refined where the certificate finds contact.
  std::optional<Candidate> descend(std::vector<double>& x, int start) {
    delta_scale_ = polish_ ? kPolishDelta : 1.0;
    for (int refinement = 0; refinement < kRefinements && !out_of_time(); ++refinement) {
      if (!reach_feasibility(x)) return std::nullopt;
      optimise(x);
      const JointPath path = model_.decode(x);
      const CandidateCheck check = certify_candidate(problem_, index_, options_, path, deadline_);
      // The caps hold at the samples; where one does not between them, that r is checked too.
      const std::optional<double> over = check.certified && !caps_.empty() ? cap_witness(path, caps_) : std::nullopt;
      if (check.certified && !over) return Candidate{x, model_.distance(x, {}), start};
      ++rejected_;
      if (model_.add_sample(over ? *over : check.witness))
        ++samples_added_;
      else if (over)
        return std::nullopt;  // a sample keeps kCapShare of its cap: only rounding exceeds it there
      else
        delta_scale_ *= 2;
    }
    return std::nullopt;
  }

  // Phase 1. True when x keeps the target at every checked sample (x is then that point).
  bool reach_feasibility(std::vector<double>& x) {
    struct Data {
      Search* self;
      nlopt_opt opt;
      std::optional<std::vector<double>> feasible;
      double least = std::numeric_limits<double>::infinity();
      long calls = 0, improved = 0;  // evaluations so far, and at the last kStallGain gain
    };
    Solver solver(NLOPT_LD_LBFGS, static_cast<unsigned>(n_));
    Data data{this, solver.get(), std::nullopt};
    auto f = [](unsigned n, const double* x, double* grad, void* p) {
      auto& d = *static_cast<Data*>(p);
      Search& s = *d.self;
      ++s.evaluations_;
      double worst = 0.0;
      const double value =
          s.model_.penalty({x, n}, s.margin_ + 2 * s.delta(), s.target(), worst, {grad, grad ? n : 0u});
      ++d.calls;
      if (worst < d.least * (1 - kStallGain)) d.improved = d.calls;
      if (worst < d.least) {
        d.least = worst;
        if (worst < s.least_worst_) s.least_worst_ = worst, s.least_genes_.assign(x, x + n);
      }
      if (worst == 0.0) {
        d.feasible.emplace(x, x + n);
        nlopt_force_stop(d.opt);
      } else if (s.out_of_time() || d.calls - d.improved > kStall) {
        nlopt_force_stop(d.opt);
      }
      return value;
    };
    configure(solver.get());
    nlopt_set_min_objective(solver.get(), f, &data);
    std::vector<double> y = x;
    double value = 0.0;
    nlopt_optimize(solver.get(), y.data(), &value);
    if (!data.feasible) return false;
    x = *data.feasible;
    return true;
  }

  // The budget and tolerances of one NLopt solve, and the gene range as bounds unless the solve
  // is over scaled genes (which take it as constraints).
  void configure(nlopt_opt opt, bool bounded = true) const {
    if (bounded) {
      nlopt_set_lower_bounds1(opt, model_.family().gene_min());
      nlopt_set_upper_bounds1(opt, model_.family().gene_max());
    }
    nlopt_set_maxeval(opt, kSolveEvaluations);
    nlopt_set_xtol_rel(opt, polish_ ? kPolishTolerance : 1e-10);
    nlopt_set_ftol_rel(opt, polish_ ? kPolishTolerance : 1e-12);
  }

  // A joint bound in the working set: theta_k(r_i) <= max (upper) or >= min; or with d > 0 the
  // cap on |d-th derivative| there.
  struct JointBound {
    std::size_t sample = 0, joint = 0;
    bool upper = true;
    int derivative = 0;
    bool operator==(const JointBound&) const = default;
  };
  double limit(const JointBound& b) const {
    if (b.derivative == 0)
      return b.upper ? problem_.robot.links[b.joint].joint_max : problem_.robot.links[b.joint].joint_min;
    const double cap = kCapShare * caps_[b.joint][static_cast<std::size_t>(b.derivative - 1)];
    return b.upper ? cap : -cap;
  }

  // Phase 2 from a point x that keeps the target at every sample: the shortest path that does,
  // as far as SLSQP gets; x is left unchanged when the solve ends anywhere else.
  void optimise(std::vector<double>& x) {
    std::vector<GeneModel::Triple> triples;
    std::vector<JointBound> bounds;
    grow(x, target() + kBand * reach_, kJointBand, triples, bounds);
    for (int round = 0; round < kRounds && !out_of_time(); ++round) {
      std::vector<double> y = solve(x, triples, bounds);
      if (y.empty()) return;
      const std::size_t before = triples.size() + bounds.size();
      grow(y, target(), 0.0, triples, bounds);
      if (triples.size() + bounds.size() == before) {
        double worst = 0.0;
        model_.penalty(y, target(), margin_ + 0.5 * delta(), worst, {});
        if (worst == 0.0) x = std::move(y);
        return;
      }
    }
  }

  // Adds to the working set the triples below `cutoff` and the joint bounds within `band` at y.
  void grow(const std::vector<double>& y, double cutoff, double band, std::vector<GeneModel::Triple>& triples,
            std::vector<JointBound>& bounds) const {
    thread_local std::vector<GeneModel::Contact> near;
    model_.contacts(y, cutoff, near);
    for (const auto& c : near)
      if (std::find(triples.begin(), triples.end(), c.triple) == triples.end()) triples.push_back(c.triple);
    const int derivatives = caps_.empty() ? 1 : 4;
    for (std::size_t i = 0; i < model_.samples(); ++i)
      for (std::size_t k = 0; k < model_.dof(); ++k)
        for (int d = 0; d < derivatives; ++d) {
          const double q = model_.derivative(y, i, k, d);
          // A cap's band in proportion to it.
          const double within = d == 0 ? band : band > 0 ? kCapBand * limit({i, k, true, d}) : 0.0;
          for (const bool upper : {false, true}) {
            const JointBound b{i, k, upper, d};
            const double gap = upper ? limit(b) - q : q - limit(b);
            if (gap < within && std::find(bounds.begin(), bounds.end(), b) == bounds.end()) bounds.push_back(b);
          }
        }
  }

  // One solve of phase 2 over the working set; empty when it ends in error. SLSQP steps in the
  // scaled genes u (gene_scaling.hpp), with the gene range as 2n linear constraints on them.
  std::vector<double> solve(const std::vector<double>& x, const std::vector<GeneModel::Triple>& triples,
                            const std::vector<JointBound>& bounds) {
    const auto m = static_cast<unsigned>(triples.size() + bounds.size());
    // Without constraints in the working set the bounded problem needs no SLSQP (whose dense
    // quadratic subproblems dominate the time at 100 links): L-BFGS, in the genes.
    if (m == 0) return descend_distance(x);
    struct Data {
      Search* self;
      nlopt_opt opt;
      const std::vector<GeneModel::Triple>* triples;
      const std::vector<JointBound>* bounds;
      std::vector<double> genes, row, jacobian;  // g = M u, and a gradient and m rows over g
    };
    Solver solver(NLOPT_LD_SLSQP, static_cast<unsigned>(n_));
    Data data{this,
              solver.get(),
              &triples,
              &bounds,
              std::vector<double>(n_),
              std::vector<double>(n_),
              std::vector<double>(std::size_t{m} * n_)};
    auto objective = [](unsigned n, const double* u, double* grad, void* p) {
      auto& d = *static_cast<Data*>(p);
      Search& s = *d.self;
      ++s.evaluations_;
      if (s.out_of_time()) nlopt_force_stop(d.opt);
      s.scaling_.to_genes({u, n}, d.genes);
      const double value = s.model_.distance(d.genes, grad ? std::span<double>(d.row) : std::span<double>());
      if (grad) s.scaling_.row_to_scaled(d.row, {grad, n});
      return value;
    };
    // c <= 0: target - clearance for the triples, theta - max or min - theta for the bounds, then
    // g_j - gene_max and gene_min - g_j.
    auto constraints = [](unsigned m, double* result, unsigned n, const double* u, double* grad, void* p) {
      auto& d = *static_cast<Data*>(p);
      const Search& s = *d.self;
      s.scaling_.to_genes({u, n}, d.genes);
      const std::size_t rows = d.triples->size() + d.bounds->size();
      s.working_set_constraints(d.genes, *d.triples, *d.bounds, result, grad ? d.jacobian.data() : nullptr);
      if (grad)
        for (std::size_t row = 0; row < rows; ++row)
          s.scaling_.row_to_scaled({d.jacobian.data() + row * n, n}, {grad + row * n, n});
      const double lo = s.model_.family().gene_min(), hi = s.model_.family().gene_max();
      for (std::size_t j = 0; j < n; ++j) {
        result[rows + 2 * j] = d.genes[j] - hi;
        result[rows + 2 * j + 1] = lo - d.genes[j];
        if (!grad) continue;
        double* up = grad + (rows + 2 * j) * n;
        double* down = up + n;
        s.scaling_.gene_row(j, {up, n});
        for (std::size_t c = 0; c < n; ++c) down[c] = -up[c];
      }
      (void)m;
    };
    configure(solver.get(), false);
    nlopt_set_min_objective(solver.get(), objective, &data);
    const unsigned total = m + 2 * static_cast<unsigned>(n_);
    const std::vector<double> tolerance(total, 1e-10);
    nlopt_add_inequality_mconstraint(solver.get(), total, constraints, &data, tolerance.data());
    std::vector<double> u(n_), y(n_);
    scaling_.to_scaled(x, u);
    double value = 0.0;
    const nlopt_result r = nlopt_optimize(solver.get(), u.data(), &value);
    if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED) return {};
    scaling_.to_genes(u, y);
    // Within the constraints' tolerance of the range is not in it.
    for (double& g : y) g = std::clamp(g, model_.family().gene_min(), model_.family().gene_max());
    return y;
  }

  // Phase 2 with nothing in the working set: the shortest path in the gene range.
  std::vector<double> descend_distance(const std::vector<double>& x) {
    struct Data {
      Search* self;
      nlopt_opt opt;
    };
    Solver solver(NLOPT_LD_LBFGS, static_cast<unsigned>(n_));
    Data data{this, solver.get()};
    auto objective = [](unsigned n, const double* x, double* grad, void* p) {
      auto& d = *static_cast<Data*>(p);
      ++d.self->evaluations_;
      if (d.self->out_of_time()) nlopt_force_stop(d.opt);
      return d.self->model_.distance({x, n}, {grad, grad ? n : 0u});
    };
    configure(solver.get());
    nlopt_set_min_objective(solver.get(), objective, &data);
    std::vector<double> y = x;
    double value = 0.0;
    const nlopt_result r = nlopt_optimize(solver.get(), y.data(), &value);
    if (r < 0 && r != NLOPT_FORCED_STOP && r != NLOPT_ROUNDOFF_LIMITED) return {};
    return y;
  }

  // The working set's constraints at the genes, c <= 0 (see solve), and their rows over the
  // genes into jacobian when not null.
  void working_set_constraints(std::span<const double> genes, const std::vector<GeneModel::Triple>& triples,
                               const std::vector<JointBound>& bounds, double* result, double* jacobian) const {
    const std::size_t n = n_, count = triples.size();
    model_.clearances(genes, triples, {result, count}, {jacobian, jacobian ? count * n : 0u});
    for (std::size_t row = 0; row < count; ++row) {
      result[row] = target() - result[row];
      if (jacobian)
        for (std::size_t j = 0; j < n; ++j) jacobian[row * n + j] = -jacobian[row * n + j];
    }
    std::size_t row = count;
    for (const JointBound& b : bounds) {
      const double q = model_.derivative(genes, b.sample, b.joint, b.derivative);
      result[row] = b.upper ? q - limit(b) : limit(b) - q;
      if (jacobian) {
        std::fill(jacobian + row * n, jacobian + (row + 1) * n, 0.0);
        const ShapeRow& shapes = model_.shapes(b.sample, b.derivative);
        const double sign = b.upper ? 1.0 : -1.0;
        double* g = jacobian + row * n + b.joint * model_.family().genes_per_joint() + shapes.first;
        for (std::size_t j = 0; j < shapes.count; ++j) g[j] = sign * shapes.value[j];
      }
      ++row;
    }
  }

  // feasibility.hpp's measure of the candidate with the least deficit seen, for a search
  // without a path.
  double least_violation() const {
    if (least_genes_.empty() || polish_) return 0.0;
    return PathEvaluator(problem_, options_)(least_genes_).violation;
  }

  DerivativeCaps caps_;  // empty: none
  const Problem& problem_;
  const Options& options_;
  const Deadline& deadline_;
  double reach_;
  bool polish_;
  GeneModel model_;
  GeneScaling scaling_;
  WorldIndex index_;
  std::size_t n_;
  long budget_;
  double margin_;
  double delta_scale_ = 1.0;
  long evaluations_ = 0, rejected_ = 0;
  int samples_added_ = 0;
  std::optional<Candidate> best_, first_;
  std::optional<long> escape_evaluations_;  // spent when first_ was found
  std::vector<double> history_;
  double least_worst_ = std::numeric_limits<double>::infinity();
  std::vector<double> least_genes_;
};

}  // namespace

PathSearchResult structured_search(const Problem& problem, const Options& options, const Deadline& deadline) {
  return structured_search(problem, WorldIndex(problem.world), options, deadline);
}

PathSearchResult structured_search(const Problem& problem, const WorldIndex& world, const Options& options,
                                   const Deadline& deadline) {
  return Search(problem, world, options, deadline).run();
}

PathSearchResult structured_polish(const Problem& problem, const WorldIndex& world, const Options& options,
                                   std::shared_ptr<const LinearFamily> family, DerivativeCaps caps,
                                   const Deadline& deadline) {
  return Search(problem, world, options, deadline, std::move(family), std::move(caps)).run();
}

}  // namespace heptaplan
