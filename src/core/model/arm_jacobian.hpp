// The arm's joint points and their derivatives with respect to the joint angles, for the
// gradient-based path search. Angles are relative (phi_k = theta_1 + ... + theta_k), so turning
// joint m rotates every point beyond it about p_{m-1}: dp_j / dtheta_m = perp(p_j - p_{m-1})
// for m <= j and 0 otherwise, with perp(x, y) = (-y, x).
#pragma once

#include "core/model/geometry_queries.hpp"  // cross
#include "heptaplan/robot.hpp"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>

namespace heptaplan {

// p_0 = base, p_k = p_{k-1} + l_k (cos phi_k, sin phi_k) into out (robot.dof() + 1 points), with
// the same arithmetic as the collision checks' links (arm_probes.hpp).
inline void joint_points(const Robot& robot, std::span<const double> theta, std::span<Vec2> out) {
  assert(out.size() == robot.links.size() + 1 && theta.size() >= robot.links.size());
  Vec2 p = robot.base;
  out[0] = p;
  double phi = 0.0;
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    phi += theta[k];
    p = p + robot.links[k].length * Vec2(std::cos(phi), std::sin(phi));
    out[k + 1] = p;
  }
}

// dp_j / dtheta_m (m 1-based, as joint m moves link m).
inline Vec2 point_derivative(std::span<const Vec2> points, std::size_t j, std::size_t m) {
  if (m == 0 || m > j) return Vec2::Zero();
  const Vec2 d = points[j] - points[m - 1];
  return {-d.y(), d.x()};
}

// The gradient over the angles of a function of link k's end points (1-based: the segment
// p_{k-1} p_k) whose gradients with respect to them are da and db: out[m - 1] =
// da . dp_{k-1}/dtheta_m + db . dp_k/dtheta_m = cross(p_{k-1} - p_{m-1}, da) + cross(p_k - p_{m-1}, db)
// for m <= k (the first term vanishes at m = k), and 0 beyond.
inline void angle_gradient(std::span<const Vec2> points, std::size_t k, const Vec2& da, const Vec2& db,
                           std::span<double> out) {
  const double fixed = cross(points[k - 1], da) + cross(points[k], db);
  const Vec2 sum = da + db;
  for (std::size_t m = 1; m <= k; ++m) out[m - 1] = fixed - cross(points[m - 1], sum);
  for (std::size_t m = k + 1; m <= out.size(); ++m) out[m - 1] = 0.0;
}

}  // namespace heptaplan
