#include "core/path/duration_polish.hpp"

#include "core/model/arm_reach.hpp"
#include "core/path/chromosome.hpp"
#include "core/path/gene_model.hpp"
#include "core/path/limit_constraints.hpp"
#include "core/timing/time_scaling.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <tuple>

namespace heptaplan {
namespace {

constexpr int kMaxSolverEvaluations = 400;  // per round
constexpr double kRestartSlack = 0.01;      // a round starts this much above the last one's T
constexpr int kRounds = 4;                  // solves, each with the constraints near binding at its start
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kRefinements = 16;          // certify, add the witness, solve again: at most this often
constexpr double kLimitBand = 0.3;        // limits at more than 70% of theirs go to the solver
constexpr double kJointBand = 0.3;        // rad: joint bounds within this go to the solver
constexpr double kClearanceDelta = 1e-3;  // clearance kept above the margin at the points, x the arm's reach
constexpr double kClearanceBand = 0.05;   // triples within this above the target go to the solver, x reach

// Constraints on the genes alone at the checked points (the clearance), each value <= 0 where
// it holds, with the gradient row-major [c * genes.size() + v].
struct GeneConstraints {
  std::size_t size = 0;
  std::function<void(std::span<const double> genes, std::span<double> values, std::span<double> gradient)> evaluate;
};

// The solver's view: x = (genes / scale, T); every constraint <= 0.
struct Model {
  const Problem& problem;
  const LimitConstraints& limits;
  const GeneConstraints& clearance;
  std::vector<chromosome::Basis> basis;  // at the checked points
  double scale;                          // genes = scale * x
  const Deadline& deadline;
  nlopt_opt solver = nullptr;
  long evaluations = 0;
  std::vector<std::size_t> active;           // the constraints the solver sees, into the full set
  std::vector<double> values{}, gradient{};  // the full set's, at the solver's last point

  std::size_t genes() const { return 2 * static_cast<std::size_t>(problem.robot.dof()); }
  std::size_t joint_constraints() const { return genes() * basis.size(); }  // two per joint and point
  std::size_t size() const { return limits.size() + joint_constraints() + clearance.size; }

  std::vector<double> genes_of(const double* x) const {
    std::vector<double> g(x, x + genes());
    for (double& v : g) v *= scale;
    return g;
  }

  // The active constraints for the solver: out[active.size()], their gradient or null.
  void active_constraints(const double* x, double* out, double* out_gradient) {
    ++evaluations;
    if (deadline.expired()) nlopt_force_stop(solver);
    const std::size_t vars = genes() + 1;
    values.resize(size());
    gradient.resize(out_gradient ? size() * vars : 0);
    constraints(x, values.data(), out_gradient ? gradient.data() : nullptr);
    for (std::size_t i = 0; i < active.size(); ++i) {
      out[i] = values[active[i]];
      if (out_gradient) std::copy_n(gradient.data() + active[i] * vars, vars, out_gradient + i * vars);
    }
  }

  // Every constraint: values[size()], gradient[size() * (genes() + 1)] or null.
  void constraints(const double* x, double* values, double* gradient) const {
    const std::size_t n = genes(), vars = n + 1, dof = n / 2;
    const std::vector<double> g = genes_of(x);
    const double T = x[n];
    std::vector<double> lg;
    if (gradient) lg.resize(limits.size() * vars);
    limits.evaluate(g, T, std::span<double>(values, limits.size()), lg);
    std::size_t row = limits.size();
    if (gradient) {
      std::fill(gradient, gradient + size() * vars, 0.0);
      for (std::size_t c = 0; c < limits.size(); ++c) {
        for (std::size_t v = 0; v < n; ++v) gradient[c * vars + v] = lg[c * vars + v] * scale;
        gradient[c * vars + n] = lg[c * vars + n];
      }
    }
    // Joint ranges at the checked points: linear in the genes.
    for (const chromosome::Basis& b : basis)
      for (std::size_t k = 0; k < dof; ++k) {
        const Link& link = problem.robot.links[k];
        const double q = chromosome::angle(b, problem, g, k);
        for (double sign : {1.0, -1.0}) {
          values[row] = sign > 0 ? q - link.joint_max : link.joint_min - q;
          if (gradient) {
            gradient[row * vars + 2 * k] = sign * b.shape6 * scale;
            gradient[row * vars + 2 * k + 1] = sign * b.shape7 * scale;
          }
          ++row;
        }
      }
    if (clearance.size == 0) return;
    std::vector<double> cg;
    if (gradient) cg.resize(clearance.size * n);
    clearance.evaluate(g, std::span<double>(values + row, clearance.size), cg);
    if (gradient)
      for (std::size_t c = 0; c < clearance.size; ++c)
        for (std::size_t v = 0; v < n; ++v) gradient[(row + c) * vars + v] = cg[c * n + v] * scale;
  }
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  auto& model = *static_cast<Model*>(data);
  ++model.evaluations;
  if (model.deadline.expired()) nlopt_force_stop(model.solver);
  if (gradient) std::fill(gradient, gradient + n, 0.0), gradient[n - 1] = 1.0;
  return x[n - 1];  // T
}

void constraints(unsigned, double* values, unsigned, const double* x, double* gradient, void* data) {
  static_cast<Model*>(data)->active_constraints(x, values, gradient);
}

// The constraints near binding at x, or broken there: the others cannot bind within a step,
// and leaving them out keeps the solver's subproblems small.
std::vector<std::size_t> near_binding(const Model& model, const std::vector<double>& x,
                                      const std::vector<std::size_t>& before) {
  std::vector<double> values(model.size());
  model.constraints(x.data(), values.data(), nullptr);
  const std::size_t limits = model.limits.size();
  std::vector<std::size_t> out = before;
  for (std::size_t c = 0; c < values.size(); ++c) {
    // Limits are relative (-1 = idle); joint ranges in rad; clearance in m.
    // Clearance triples were chosen near binding already (ClearanceBlock).
    const double band = c < limits ? kLimitBand : c < limits + model.joint_constraints() ? kJointBand : kInfinity;
    if (values[c] > -band) out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// One polish on the given checked points: the genes SLSQP ends at (not yet checked exactly).
std::vector<double> solve(const Problem& problem, const Options& options, const LimitConstraints& limits,
                          const GeneConstraints& clearance, std::span<const double> points,
                          std::span<const double> genes, double start_duration, const Deadline& deadline,
                          long& evaluations) {
  const double scale =
      std::max({1.0, std::abs(options.path.coefficients.min), std::abs(options.path.coefficients.max)});
  Model model{problem, limits, clearance, {}, scale, deadline, nullptr, 0, {}, {}, {}};
  for (double r : points) model.basis.push_back(chromosome::basis_at(r));

  const std::size_t n = genes.size(), vars = n + 1;
  std::vector<double> lower(vars, options.path.coefficients.min / scale),
      upper(vars, options.path.coefficients.max / scale);
  lower[n] = std::max(options.duration.range.min, 1e-6 * start_duration);
  upper[n] = std::min(options.duration.range.max, start_duration);
  std::vector<double> x(vars);
  for (std::size_t v = 0; v < n; ++v) x[v] = std::clamp(genes[v] / scale, lower[v], upper[v]);
  x[n] = upper[n];
  model.active = near_binding(model, x, {});
  for (int round = 0; round < kRounds && !deadline.expired(); ++round) {
    const std::vector<std::size_t>& active = model.active;
    std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> solver(
        nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(vars)), nlopt_destroy);
    model.solver = solver.get();
    nlopt_set_lower_bounds(solver.get(), lower.data());
    nlopt_set_upper_bounds(solver.get(), upper.data());
    nlopt_set_min_objective(solver.get(), objective, &model);
    const std::vector<double> tolerance(active.size(), 0.0);
    nlopt_add_inequality_mconstraint(solver.get(), static_cast<unsigned>(active.size()), constraints, &model,
                                     tolerance.data());
    nlopt_set_xtol_rel(solver.get(), 1e-8);
    nlopt_set_maxeval(solver.get(), kMaxSolverEvaluations);
    double least = 0.0;
    nlopt_optimize(solver.get(), x.data(), &least);  // any stop: the exact checks decide
    // Constraints the solver did not see may bind at its answer: then solve again with them.
    const std::size_t seen = active.size();
    model.active = near_binding(model, x, model.active);
    // The solver's T may break a limit at the checked points by its tolerance: the next round
    // starts a little above it, and only the genes are kept in the end.
    x[n] = std::min(upper[n], x[n] * (1 + kRestartSlack));
    if (model.active.size() == seen) break;
  }
  evaluations += model.evaluations;
  return model.genes_of(x.data());
}

// The clearance of every (point, link, obstacle) triple within the band at `genes` or at
// `also`, kept >= target: value target - clearance, gradient its negative.
struct ClearanceBlock {
  const GeneModel& model;
  double target;
  std::vector<GeneModel::Triple> triples;

  ClearanceBlock(const GeneModel& m, double target_, double band, std::span<const std::vector<double>> at)
      : model(m), target(target_) {
    std::vector<GeneModel::Contact> near;
    for (const std::vector<double>& genes : at) {
      model.contacts(genes, target + band, near);
      for (const GeneModel::Contact& c : near) triples.push_back(c.triple);
    }
    std::sort(triples.begin(), triples.end(), [](const GeneModel::Triple& a, const GeneModel::Triple& b) {
      return std::tie(a.sample, a.link, a.obstacle) < std::tie(b.sample, b.link, b.obstacle);
    });
    triples.erase(std::unique(triples.begin(), triples.end()), triples.end());
  }

  GeneConstraints constraints() const {
    return {triples.size(),
            [this](std::span<const double> genes, std::span<double> values, std::span<double> gradient) {
              model.clearances(genes, triples, values, gradient);
              for (double& v : values) v = target - v;
              for (double& g : gradient) g = -g;
            }};
  }
};

}  // namespace

DurationPolish polish_duration(const Problem& problem, const Options& options, std::span<const double> genes,
                               const Deadline& deadline) {
  DurationPolish out;
  out.start_duration = least_duration(problem.robot, chromosome::decode(problem, genes), options, deadline);
  out.duration = out.start_duration;
  if (!std::isfinite(out.start_duration)) return out;

  // The clearance is kept a little above the margin at the checked points, so that the path
  // between them has room; a point where the certificate still finds contact is checked too.
  const double reach = arm_reach(problem.robot);
  const double target = options.path.min_clearance + kClearanceDelta * reach, band = kClearanceBand * reach;
  GeneModel model(problem, options, target + band);
  std::vector<double> points;
  for (int i = 0; i < options.samples; ++i) points.push_back(static_cast<double>(i) / (options.samples - 1));
  std::vector<std::vector<double>> near = {std::vector<double>(genes.begin(), genes.end())};
  for (int refinement = 0; refinement < kRefinements && !deadline.expired(); ++refinement) {
    const LimitConstraints limits(problem, points);
    const ClearanceBlock clearance(model, target, band, near);
    const std::vector<double> polished = solve(problem, options, limits, clearance.constraints(), points, genes,
                                               out.start_duration, deadline, out.evaluations);
    if (deadline.expired()) return out;
    const JointPath path = chromosome::decode(problem, polished);
    const CandidateCheck check = certify_candidate(problem, options, path, deadline);
    if (!check.certified) {
      if (!model.add_sample(check.witness)) return out;  // nothing new to check: give up
      points.push_back(check.witness);
      near.push_back(polished);  // the contacts of the failed answer join the constraints
      continue;
    }
    const double duration = least_duration(problem.robot, path, options, deadline);
    if (duration < out.start_duration) out.improved = true, out.genes = polished, out.duration = duration;
    return out;
  }
  return out;
}

}  // namespace heptaplan
