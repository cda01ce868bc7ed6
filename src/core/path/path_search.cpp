#include "core/path/path_search.hpp"
#include "core/model/inflated.hpp"
#include "core/path/structured_search.hpp"

#include "core/math/polynomial.hpp"
#include "heptaplan/world.hpp"

#include <cmath>
#include <limits>

namespace heptaplan {

int simpson_intervals(int samples) {
  const int n = std::max(2, samples - 1);
  return n + n % 2;
}

namespace {

// Simpson's rule with m (even) sub-intervals of u in [0, 1] for the arc length over r of a row
// in u = (r - begin) / length: dtheta/dr = (dtheta/du) / length and dr = length du. With
// length 1 (u = r) every operation is the paper's, to the bit.
double simpson_arc(const Coefficients& c, int m, double length) {
  const double h = 1.0 / m;
  auto integrand = [&](double u) {
    double d = 0.0;  // dtheta/du by Horner
    for (int i = 7; i >= 1; --i) d = d * u + i * c[static_cast<std::size_t>(i)];
    d = d / length;
    return std::sqrt(1.0 + d * d);
  };
  double sum = integrand(0.0) + integrand(1.0);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(i * h);
  return sum * h * length / 3.0;
}

}  // namespace

double travel_distance(const Coefficients& c, int intervals) { return simpson_arc(c, intervals + intervals % 2, 1.0); }

double travel_distance(const JointPath& path, int joint, int intervals) {
  const auto k = static_cast<std::size_t>(joint);
  if (!path.piecewise()) return travel_distance(path.pieces.front().joints[k], intervals);
  double total = 0.0;
  for (const PathPiece& p : path.pieces) {
    const double length = p.end - p.begin;
    const int m = std::max(2, static_cast<int>(std::lround(intervals * length)));
    total += simpson_arc(p.joints[k], m + m % 2, length);
  }
  return total;
}

PathFitness::PathFitness(const Problem& problem, const Options& options) : problem_(problem), index_(problem.world) {
  const int n = std::max(2, options.samples);
  for (int i = 0; i < n; ++i) basis_.push_back(chromosome::basis_at(static_cast<double>(i) / (n - 1)));
}

double PathFitness::operator()(std::span<const double> genes) const {
  const Robot& robot = problem_.robot;
  const auto n = static_cast<std::size_t>(robot.dof());
  // Angles at every sample, row by row; kept for the collision pass.
  thread_local std::vector<double> theta;
  theta.resize(basis_.size() * n);
  // Joint ranges first: they are cheap and reject most random chromosomes.
  for (std::size_t i = 0; i < basis_.size(); ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      const double q = chromosome::angle(basis_[i], problem_, genes, k);
      if (q < robot.links[k].joint_min || q > robot.links[k].joint_max) return 0.0;
      theta[i * n + k] = q;
    }
  }
  if (!problem_.world.empty())
    for (std::size_t i = 0; i < basis_.size(); ++i)
      if (arm_collides(robot, index_, std::span<const double>(theta.data() + i * n, n))) return 0.0;
  const int intervals = simpson_intervals(static_cast<int>(basis_.size()));
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) total += travel_distance(chromosome::row(problem_, genes, k), intervals);
  return 1.0 / total;
}

namespace {

// The returned path's clearance is certified to within 1e-4 m or this share of it, whichever is
// looser: on vertical_plane (clearance 0.25 m) 1e-4 m alone took 4x the intervals, a third of
// the plan.
constexpr double kClearanceShare = 0.005;

// Inside the search a proof of positive clearance is enough; the tight clearance is computed
// once, for the path returned.
CertificateOptions proof_only(const Deadline& deadline) {
  CertificateOptions o;
  o.tolerance = std::numeric_limits<double>::infinity();
  o.deadline = &deadline;
  return o;
}

}  // namespace

namespace {

// The worst excess of joint k over its range, and where (`at`): it sits at an end or at a real
// root of the joint's velocity, in each piece (an end of a piece being a knot or an end).
double range_excess(const Link& link, const JointPath& path, int k, double& at) {
  const auto i = static_cast<std::size_t>(k);
  double worst = 0.0;
  auto consider = [&](double q, double r) {
    const double excess = std::max(link.joint_min - q, q - link.joint_max);
    if (excess > worst) worst = excess, at = r;
  };
  if (!path.piecewise()) {  // the paper's path: its ends are the start and goal, checked already
    const Coefficients& c = path.joints()[i];
    for (double r : polynomial::real_roots(polynomial::derivative(c), 0.0, 1.0)) consider(path.value(k, r), r);
    return worst;
  }
  for (const PathPiece& p : path.pieces) {
    std::vector<double> us = polynomial::real_roots(polynomial::derivative(p.joints[i]), 0.0, 1.0);
    us.insert(us.end(), {0.0, 1.0});
    for (double u : us) consider(polynomial::evaluate(p.joints[i], u), p.begin + (p.end - p.begin) * u);
  }
  return worst;
}

}  // namespace

bool within_joint_limits(const Robot& robot, const JointPath& path) {
  for (int k = 0; k < path.dof(); ++k) {
    const auto [lo, hi] = path.range(k);
    const Link& link = robot.links[static_cast<std::size_t>(k)];
    if (lo < link.joint_min || hi > link.joint_max) return false;
  }
  return true;
}

CandidateCheck certify_candidate(const Problem& problem, const Options& options, const JointPath& path,
                                 const Deadline& deadline) {
  return certify_candidate(problem, WorldIndex(problem.world), options, path, deadline);
}

namespace {

CandidateCheck check_candidate(const Problem& problem, const WorldIndex& world, const Options& options,
                               const JointPath& path, const CertificateOptions& certificate) {
  CandidateCheck out;
  double worst = 0.0;
  for (int k = 0; k < path.dof(); ++k) {
    const Link& link = problem.robot.links[static_cast<std::size_t>(k)];
    double at = 0.0;
    const double excess = range_excess(link, path, k, at);
    if (excess > worst) worst = excess, out.witness = at;
  }
  if (worst > 0) return out;
  const Certificate cert = certify_path(inflated(problem.robot, options.path.min_clearance), world, path, certificate);
  out.certified = cert.verdict == Verdict::proven;
  out.witness = cert.witness;
  return out;
}

}  // namespace

CandidateCheck certify_candidate(const Problem& problem, const WorldIndex& world, const Options& options,
                                 const JointPath& path, const Deadline& deadline) {
  return check_candidate(problem, world, options, path, proof_only(deadline));
}

bool candidate_certified(const Problem& problem, const WorldIndex& world, const Options& options, const JointPath& path,
                         const Deadline& deadline) {
  return check_candidate(problem, world, options, path, verdict_check(deadline)).certified;
}

namespace {

PathSearchResult paper_ga(const Problem& problem, const WorldIndex& world, const Options& o, const Deadline& deadline) {
  const PathFitness fitness(problem, o);
  const GaOptions ga{.genetic = o.ga,
                     .generations = o.path.generations,
                     .genes = o.path.coefficients,
                     .seed = o.seed,
                     .deadline = &deadline};
  const Fitness evaluate = [&](std::span<const double> genes) { return fitness(genes); };
  const Robot robot = inflated(problem.robot, o.path.min_clearance);
  const CertificateOptions certify_options = proof_only(deadline);
  std::optional<std::vector<double>> refused;  // the last candidate the certificate refused
  const Certify certify = [&](std::span<const double> genes) {
    const JointPath p = chromosome::decode(problem, genes);
    const bool ok = within_joint_limits(problem.robot, p) &&
                    certify_path(robot, world, p, certify_options).verdict == Verdict::proven;
    if (!ok) refused.emplace(genes.begin(), genes.end());
    return ok;
  };

  PathSearchResult out;
  out.optimizer = Optimizer::paper_ga;
  out.ga = run_genetic_algorithm(2 * problem.robot.dof(), ga, evaluate, certify);
  out.path = chromosome::decode(problem, out.ga.best.genes);
  out.found = out.ga.best.fitness > 0.0;
  if (out.found) out.fitness = out.ga.best.fitness;
  // The death penalty ranks no failure above another: a refused candidate passed the samples.
  if (!out.found) out.closest = refused ? *refused : out.ga.best.genes;
  return out;
}

}  // namespace

PathSearchResult search_path(const Problem& problem, const Options& options, const Deadline& deadline) {
  const WorldIndex world(problem.world, problem.robot);  // built once: the search and the final certificate share it
  PathSearchResult out = options.path.optimizer == Optimizer::paper_ga ? paper_ga(problem, world, options, deadline)
                         : options.path.optimizer == Optimizer::structured
                             ? structured_search(problem, world, options, deadline)
                             : evolutionary_search(problem, options, deadline);
  if (out.found) {
    finish_path(problem, world, options, out, deadline);
    if (!out.found) out.closest = out.ga.best.genes;  // found, but the tight certificate could not prove it
  }
  return out;
}

void finish_path(const Problem& problem, const Options& options, PathSearchResult& out, const Deadline& deadline) {
  finish_path(problem, WorldIndex(problem.world), options, out, deadline);
}

void finish_path(const Problem& problem, const WorldIndex& world, const Options& options, PathSearchResult& out,
                 const Deadline& deadline) {
  const int intervals = simpson_intervals(options.samples);
  out.joint_distance.clear();
  for (int k = 0; k < out.path.dof(); ++k) out.joint_distance.push_back(travel_distance(out.path, k, intervals));
  CertificateOptions tight;
  tight.deadline = &deadline;
  // Not in the paper's mode, whose bits stay fixed (docs/method.md, "The continuous collision
  // certificate").
  const bool paper = options.path.optimizer == Optimizer::paper_ga;
  tight.tolerance = paper ? 1e-6 : 1e-4;
  tight.relative_tolerance = paper ? 0.0 : kClearanceShare;
  out.certificate = certify_path(inflated(problem.robot, options.path.min_clearance), world, out.path, tight);
  // The tight certificate can run out of intervals (a clearance that stays at its minimum over
  // a stretch of r, e.g. an obstacle nearest to the base) or of time; verify() could not
  // confirm the path then.
  if (out.certificate.verdict != Verdict::proven) out.found = false;
}

}  // namespace heptaplan
