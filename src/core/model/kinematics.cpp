#include "heptaplan/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace heptaplan {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// |cos theta_2| this close to 1 is a stretched or folded arm: both elbows coincide.
constexpr double singular_tolerance = 1e-12;

Vec2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

}  // namespace

void joint_positions(const Robot& robot, std::span<const double> theta, std::span<Vec2> out) {
  const std::size_t n = robot.links.size();
  if (theta.size() != n || out.size() != n + 1)
    throw std::invalid_argument("joint_positions: expected dof() angles and dof() + 1 outputs");
  double phi = 0.0;  // absolute angle: relative joint angles accumulate
  out[0] = robot.base;
  for (std::size_t k = 0; k < n; ++k) {
    phi += theta[k];
    out[k + 1] = out[k] + robot.links[k].length * direction(phi);
  }
}

std::vector<Vec2> joint_positions(const Robot& robot, std::span<const double> theta) {
  std::vector<Vec2> out(robot.links.size() + 1);
  joint_positions(robot, theta, out);
  return out;
}

std::optional<double> shift_into_limits(double angle, double lo, double hi) {
  if (!std::isfinite(angle) || !std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return std::nullopt;
  const double mid = 0.5 * lo + 0.5 * hi;
  // angle + 2 pi k rounds, so a shift meant to land exactly on a limit may miss it by a few
  // ulps: accept that and clamp, so the result is always inside [lo, hi].
  const double tol = 1e-12 * (1.0 + std::max({std::abs(angle), std::abs(lo), std::abs(hi)}));
  // The limits are symmetric about mid, so only the two k nearest the ideal real k can be
  // the answer; floor comes first so that it wins a tie (it gives the lower angle).
  const double k_ideal = (mid - angle) / two_pi;
  std::optional<double> best;
  for (const double k : {std::floor(k_ideal), std::ceil(k_ideal)}) {
    const double shifted = angle + k * two_pi;  // k == 0 leaves angle bit-exact
    if (shifted < lo - tol || shifted > hi + tol) continue;
    const double v = std::clamp(shifted, lo, hi);
    if (!best || std::abs(v - mid) < std::abs(*best - mid) - tol) best = v;
  }
  return best;
}

std::optional<std::array<double, 3>> inverse_kinematics(const Robot& robot, const Pose& pose) {
  if (robot.dof() != 3) throw std::invalid_argument("inverse_kinematics: needs exactly 3 links");
  const double l1 = robot.links[0].length;
  const double l2 = robot.links[1].length;
  const double l3 = robot.links[2].length;
  const Vec2 d = pose.position - l3 * direction(pose.orientation) - robot.base;  // base -> wrist

  // Law of cosines for the two-link arm reaching the wrist.
  double c2 = (d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!std::isfinite(c2) || std::abs(c2) > 1.0 + singular_tolerance) return std::nullopt;
  double s2 = 0.0;
  if (std::abs(c2) >= 1.0 - singular_tolerance) {
    c2 = std::copysign(1.0, c2);  // stretched or folded: the elbow branch does not matter
  } else {
    s2 = std::sqrt(1.0 - c2 * c2);
    if (pose.elbow == Elbow::up) s2 = -s2;  // up: sin(theta_2) < 0
  }
  const double t2 = std::atan2(s2, c2);
  const double t1 = std::atan2(d.y(), d.x()) - std::atan2(l2 * s2, l1 + l2 * c2);
  const double t3 = pose.orientation - t1 - t2;

  std::array<double, 3> theta{t1, t2, t3};
  for (int k = 0; k < 3; ++k) {
    const Link& link = robot.links[k];
    const auto shifted = shift_into_limits(theta[k], link.joint_min, link.joint_max);
    if (!shifted) return std::nullopt;
    theta[k] = *shifted;
  }
  return theta;
}

}  // namespace heptaplan
