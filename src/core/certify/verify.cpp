#include "heptaplan/verify.hpp"

#include "core/certify/certificate.hpp"
#include "core/certify/torque_certificate.hpp"
#include "core/model/inflated.hpp"
#include "core/path/path_search.hpp"
#include "core/timing/time_scaling.hpp"
#include "heptaplan/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace heptaplan {
namespace {

constexpr int kDenseSamples = 10001;
constexpr double kBoundaryTolerance = 1e-9;  // rad, rad per unit r, ...
constexpr double kLimitTolerance = 1e-9;     // relative excess over a limit that still passes
constexpr double kClaimTolerance = 1e-6;     // relative disagreement between a claim and a measurement

class Checks {
 public:
  void at_most(std::string name, double measured, double limit, std::string detail = {}) {
    add(std::move(name), measured, limit, "<=", measured <= limit, std::move(detail));
  }
  void at_least(std::string name, double measured, double limit, std::string detail = {}) {
    add(std::move(name), measured, limit, ">=", measured >= limit, std::move(detail));
  }
  void above(std::string name, double measured, double limit, std::string detail = {}) {
    add(std::move(name), measured, limit, ">", measured > limit, std::move(detail));
  }
  // A number the result claims must agree with what was measured.
  void agrees(std::string name, double claimed, double measured) {
    const double error = std::abs(claimed - measured) / std::max(1.0, std::abs(measured));
    add(std::move(name), error, kClaimTolerance, "<=", error <= kClaimTolerance,
        "claimed " + std::to_string(claimed) + ", measured " + std::to_string(measured));
  }
  Verification take() { return std::move(v_); }

 private:
  void add(std::string name, double measured, double limit, const char* relation, bool passed, std::string detail) {
    v_.checks.push_back(
        {std::move(name), measured, limit, relation, passed && std::isfinite(measured), std::move(detail)});
  }
  Verification v_;
};

std::string joint(const char* what, int k) { return std::string(what) + " joint " + std::to_string(k + 1); }

void check_boundaries(Checks& c, const Problem& s, const JointPath& p) {
  double worst = 0.0;
  for (int k = 0; k < p.dof(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    worst = std::max({worst, std::abs(p.value(k, 0.0) - s.start[i]), std::abs(p.value(k, 1.0) - s.goal[i])});
    for (int d = 1; d <= 2; ++d) worst = std::max({worst, std::abs(p.value(k, 0.0, d)), std::abs(p.value(k, 1.0, d))});
  }
  c.at_most("start, goal, rest at both ends", worst, kBoundaryTolerance,
            "largest deviation of angle, velocity or acceleration at r = 0 and r = 1");
}

void check_joint_ranges(Checks& c, const Robot& robot, const JointPath& p) {
  for (int k = 0; k < p.dof(); ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    const auto [lo, hi] = p.range(k);
    c.at_least(joint("lowest angle", k), lo, l.joint_min, "exact minimum over the motion");
    c.at_most(joint("highest angle", k), hi, l.joint_max, "exact maximum over the motion");
  }
}

double dense_clearance(const Problem& s, const JointPath& p) {
  std::vector<double> q(static_cast<std::size_t>(p.dof()));
  const WorldIndex world(s.world);
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kDenseSamples; ++i) {
    p.evaluate(static_cast<double>(i) / (kDenseSamples - 1), 0, q);
    lowest = std::min(lowest, arm_clearance(s.robot, world, q));
  }
  return lowest;
}

void check_collisions(Checks& c, const Problem& s, const JointPath& p, const Result& r) {
  const Options& o = r.options;
  if (s.world.empty()) return;
  const double sampled = dense_clearance(s, p);
  c.above("clearance at " + std::to_string(kDenseSamples) + " samples", sampled, 0.0,
          "smallest distance from the arm to an obstacle");
  // A proof of positive clearance settles the collision check; tightening the bound to 1e-6 m
  // (up to a million intervals when the clearance stays at its minimum over a stretch of r)
  // is needed only to check a claimed clearance.
  CertificateOptions options;
  if (!r.certificates.clearance) options.tolerance = std::numeric_limits<double>::infinity();
  const Certificate cert = certify_path(s.robot, s.world, p, options);
  c.at_least("continuous collision certificate", cert.verdict == Verdict::proven ? 1.0 : 0.0, 1.0,
             "certified lower bound " + std::to_string(cert.clearance_lower) + " m over " +
                 std::to_string(cert.intervals) + " intervals");
  const double margin = o.path.min_clearance;
  if (margin > 0) {
    // The links grown by the margin must be collision-free: a proof that the clearance exceeds it.
    const Certificate grown = certify_path(inflated(s.robot, margin), s.world, p);
    c.at_least("continuous certificate with links grown by min_clearance", grown.verdict == Verdict::proven ? 1.0 : 0.0,
               1.0,
               "certified clearance above " + std::to_string(margin) + " m: lower bound " +
                   std::to_string(grown.clearance_lower + margin) + " m");
    if (r.certificates.clearance)
      c.at_least("claimed clearance is at least min_clearance", *r.certificates.clearance, margin);
  }
  if (const auto& claimed = r.certificates.clearance) {
    // The claim must be a lower bound of the true minimum, and within the result's tolerance of it.
    const double tolerance = r.certificates.tolerance;
    c.at_most("claimed clearance is not above the measured", *claimed, sampled + kClaimTolerance);
    // This certificate is within 1e-6 m of the true minimum, so a true lower bound passes.
    c.at_most("claimed clearance is not above the certified", *claimed, cert.clearance_lower + kClaimTolerance);
    c.at_least("claimed clearance is within certificate.tolerance of the certified", *claimed,
               cert.clearance_lower - tolerance - kClaimTolerance);
  }
}

// Calls f(tau) with the joint torques at `points` evenly spaced values of r of the path timed to t.
template <class F>
void for_each_torque(const Robot& robot, const JointPath& p, double t, int points, F&& f) {
  const Trajectory trajectory(robot, p, t);
  State state;
  for (int i = 0; i < points; ++i) {
    trajectory.dynamics_at(static_cast<double>(i) / (points - 1), state);
    f(std::as_const(state.torque));
  }
}

// Largest |torque| per joint on the dense grid, refined to the local maximum around the
// largest grid point: a sharp peak can rise above its grid points by more than the claim
// tolerance (found by the property tests).
std::vector<double> torque_peaks(const Robot& robot, const JointPath& p, double t) {
  const auto n = static_cast<std::size_t>(p.dof());
  std::vector<double> peak(n, 0.0);
  std::vector<int> at(n, 0);
  int i = 0;
  for_each_torque(robot, p, t, kTorqueGrid, [&](const std::vector<double>& tau) {
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(tau[k]) > peak[k]) peak[k] = std::abs(tau[k]), at[k] = i;
    ++i;
  });
  const double spacing = 1.0 / (kTorqueGrid - 1);
  for (std::size_t k = 0; k < n; ++k)
    peak[k] = std::max(peak[k], local_torque_peak(robot, p, t, static_cast<int>(k), at[k] * spacing, spacing));
  return peak;
}

// Eq. 11's denominator a T + (1 - a) S, S the mean torque-vector norm over the samples.
double trajectory_cost(const Robot& robot, const Options& o, const JointPath& p, double t) {
  const int points = std::max(2, o.samples);
  double sum = 0.0;
  for_each_torque(robot, p, t, points, [&](const std::vector<double>& tau) {
    double squares = 0.0;
    for (double x : tau) squares += x * x;
    sum += std::sqrt(squares);
  });
  const double a = o.duration.torque_weight;
  return a * t + (1.0 - a) * sum / points;
}

void check_limits(Checks& c, const Robot& robot, const JointPath& p, double t, const std::optional<Peaks>& claim) {
  const std::vector<double> torque = torque_peaks(robot, p, t);
  for (int k = 0; k < p.dof(); ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(k);
    const double measured[4] = {p.peak(k, 1) / t, p.peak(k, 2) / (t * t), p.peak(k, 3) / (t * t * t), torque[i]};
    const double limit[4] = {l.max_velocity, l.max_acceleration, l.max_jerk, l.max_torque};
    const char* name[4] = {"velocity", "acceleration", "jerk", "torque"};
    for (int q = 0; q < 4; ++q) {
      c.at_most(joint(name[q], k), measured[q], limit[q] * (1.0 + kLimitTolerance),
                q < 3 ? "exact peak over the motion"
                      : "peak over " + std::to_string(kTorqueGrid) + " points, refined to the local maximum");
      if (claim) {
        const std::vector<double>* claimed[4] = {&claim->velocity, &claim->acceleration, &claim->jerk, &claim->torque};
        if (claimed[q]->size() == static_cast<std::size_t>(p.dof()))
          c.agrees("claimed peak " + joint(name[q], k), (*claimed[q])[i], measured[q]);
        else
          c.at_least("claimed peak " + std::string(name[q]) + " has one value per joint", 0.0, 1.0);
      }
    }
  }
}

void check_torque_everywhere(Checks& c, const Robot& robot, const JointPath& p, double t) {
  const TorqueCertificate cert = certify_torque(robot, p, t, 0.0);
  c.at_least("torque certificate (every r)", cert.verdict == Verdict::proven ? 1.0 : 0.0, 1.0,
             "largest |torque| / limit is at most " + std::to_string(cert.worst_upper) + " over " +
                 std::to_string(cert.intervals) + " intervals" +
                 (cert.verdict == Verdict::undecided ? " (undecided)" : ""));
}

void check_claims(Checks& c, const Trajectory& trajectory, const Result& r) {
  const int intervals = simpson_intervals(r.options.samples);
  double total = 0.0;
  const JointPath& path = trajectory.path();
  for (int k = 0; k < path.dof(); ++k) total += travel_distance(path, k, intervals);
  c.agrees("claimed path fitness", r.path.fitness, 1.0 / total);
  c.agrees("claimed trajectory fitness", r.duration.fitness,
           1.0 / trajectory_cost(trajectory.robot(), r.options, trajectory.path(), trajectory.duration()));
}

}  // namespace

bool Verification::passed() const {
  return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.passed; });
}

Verification verify(const Problem& problem, const Result& result) {
  Checks c;
  c.at_least("status is success", result.success() ? 1.0 : 0.0, 1.0,
             std::string("status: ") + to_string(result.status));
  if (!result.success() || !result.trajectory) return c.take();
  const Trajectory& trajectory = *result.trajectory;
  const auto rows = static_cast<double>(trajectory.dof());
  c.at_most("coefficient rows minus joints", std::abs(rows - problem.robot.dof()), 0.0,
            "one row of coefficients per joint");
  if (trajectory.dof() != problem.robot.dof()) return c.take();
  const JointPath& path = trajectory.path();
  // The checks below read the path through its pieces: they need a tiling of [0, 1], C3 at knots.
  const std::string defect = path_defect(path, problem.robot.dof());
  c.at_most("path pieces tile [0, 1], smooth at knots", defect.empty() ? 0.0 : 1.0, 0.0,
            defect.empty() ? "angle, velocity, acceleration and jerk continuous at every knot" : defect);
  if (!defect.empty()) return c.take();
  check_boundaries(c, problem, path);
  check_joint_ranges(c, problem.robot, path);
  check_collisions(c, problem, path, result);
  check_limits(c, problem.robot, path, trajectory.duration(), result.duration.peak);
  check_torque_everywhere(c, problem.robot, path, trajectory.duration());
  check_claims(c, trajectory, result);
  return c.take();
}

}  // namespace heptaplan
