#include "core/certify/certificate.hpp"

#include "core/math/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

namespace heptaplan {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Bounds how far any point of each link can move while r stays within `half` of a midpoint.
// Joint j turns at most d_j: the smaller of V_j h (V_j = peak |dtheta_j/dr|) and the Taylor
// bound |theta'| h + |theta''| h^2 / 2 + J_j h^3 / 6 from the midpoint (J_j = peak jerk in r),
// much tighter where the joint is slow, e.g. near the ends of the path. Link i's absolute angle
// then turns at most Phi_i = d_1 + ... + d_i, and as |e(x) - e(y)| <= min(|x - y|, 2) for unit
// vectors, a point of link k moves at most sum_{i<k} l_i min(Phi_i, 2) + l_k min(Phi_k, 2).
// Valid across knots of a piecewise path: the peaks are exact over all pieces, and as the path is
// C3 the Taylor bound holds about any midpoint whichever pieces [mid - half, mid + half] meets.
class Sweep {
 public:
  Sweep(const Robot& robot, const JointPath& path) : robot_(robot), path_(path) {
    for (int k = 0; k < path.dof(); ++k) {
      const std::vector<double> peaks = path.peaks(k, 1, 3);
      speed_.push_back(peaks[0]);
      jerk_.push_back(peaks[2]);
    }
    velocity_.resize(path.dof());
    acceleration_.resize(path.dof());
  }

  void link_bounds(double mid, double half, std::span<double> out) {
    path_.evaluate(mid, 1, velocity_);
    path_.evaluate(mid, 2, acceleration_);
    double phi = 0.0;
    double joint = 0.0;  // the bound for the joint at the start of link k
    for (int k = 0; k < path_.dof(); ++k) {
      const double taylor =
          half * (std::abs(velocity_[k]) + half * (0.5 * std::abs(acceleration_[k]) + half * jerk_[k] / 6));
      phi += std::min(speed_[k] * half, taylor);
      out[k] = joint + robot_.links[k].length * std::min(phi, 2.0);
      joint = out[k];
    }
  }

 private:
  const Robot& robot_;
  const JointPath& path_;
  std::vector<double> speed_, jerk_, velocity_, acceleration_;
};

}  // namespace

Certificate certify_path(const Robot& robot, const World& world, const JointPath& path,
                         const CertificateOptions& options) {
  return certify_path(robot, WorldIndex(world), path, options);
}

Certificate certify_path(const Robot& robot, const WorldIndex& world, const JointPath& path,
                         const CertificateOptions& options) {
  Certificate cert;
  // Verdict only: proven as soon as every leaf is positive, whatever the tolerance asked.
  const double tolerance = options.verdict_only ? inf : options.tolerance;
  cert.tolerance = tolerance;
  if (world.world().empty()) {
    cert.verdict = Verdict::proven;
    cert.clearance_lower = cert.clearance_upper = inf;
    return cert;
  }
  if (path.dof() != robot.dof()) throw std::invalid_argument("certify_path: the path and the robot differ in joints");

  Sweep sweep(robot, path);
  std::vector<double> theta(robot.dof()), clearance(robot.dof()), moves(robot.dof()),
      caps(options.verdict_only ? robot.dof() : 0);
  cert.clearance_upper = inf;

  // Measures the clearance at the midpoint and bounds it over [a, b] (the key); none on a collision.
  auto examine = [&](double a, double b) -> std::optional<BisectionLeaf> {
    const double mid = 0.5 * (a + b);
    const double half = 0.5 * (b - a);
    path.evaluate(mid, 0, theta);
    sweep.link_bounds(mid, half, moves);
    // Verdict only: a clearance above 2 x its bound reads as that cap, and its leaf's key stays
    // positive (bound + 1e-12 at least). Every key <= 0 is the exact one, so the best-first
    // bisection splits the same leaves in the same order, finds the same collisions (a clearance
    // <= 0 is below any cap) and stops at the same leaf (tests/test_certificate.cpp).
    for (std::size_t k = 0; k < caps.size(); ++k) caps[k] = 2 * moves[k] + 1e-12;
    link_clearances(robot, world, theta, clearance, caps);
    double measured = inf;
    double lower = inf;
    for (int k = 0; k < robot.dof(); ++k) {
      measured = std::min(measured, clearance[k]);
      lower = std::min(lower, clearance[k] - moves[k]);
    }
    if (measured < cert.clearance_upper) {
      cert.clearance_upper = measured;
      cert.witness = mid;
    }
    if (measured <= 0) return std::nullopt;
    return BisectionLeaf{a, b, lower};
  };
  // The leaves examined grow as 1 / tolerance where the clearance stays near its minimum over a
  // stretch of r (the bound's slack is linear in a leaf's width), hence the relative tolerance.
  auto allowed = [&] { return std::max(tolerance, options.relative_tolerance * cert.clearance_upper); };
  // Once the weakest leaf is positive and within tolerance of the measured minimum, every
  // other leaf is at least as good.
  auto settle = [&](const BisectionLeaf& weakest) {
    cert.clearance_lower = weakest.key;
    return weakest.key > 0 && weakest.key >= cert.clearance_upper - allowed() ? Verdict::proven : Verdict::undecided;
  };
  const BisectionLimits limits{options.max_intervals, options.min_width, options.deadline};
  const Bisection<BisectionLeaf> bisection =
      best_first_bisection<BisectionLeaf>(0.0, 1.0, options.initial_intervals, limits, examine, settle);
  cert.verdict = bisection.verdict;
  cert.intervals = bisection.examined;
  if (cert.verdict == Verdict::proven) cert.tolerance = allowed();
  if (cert.verdict == Verdict::violated) {
    // Distances are >= 0, so no clearance is below minus the largest link radius.
    double radius = 0.0;
    for (const Link& link : robot.links) radius = std::max(radius, link.radius);
    cert.clearance_lower = std::min(-radius, cert.clearance_upper);
  }
  return cert;
}

}  // namespace heptaplan
