// The recursive Newton-Euler inverse dynamics of the planar arm, written once for any scalar
// S with +, -, *, sin and cos: double for the planner (inverse_dynamics), intervals and dual
// numbers over them for the torque certificate.
#pragma once

#include "core/math/sine_cosine.hpp"
#include "heptaplan/robot.hpp"

#include <cmath>
#include <span>

namespace heptaplan {

// What the backward pass needs from the forward pass, per link.
template <class S>
struct NewtonEulerLink {
  S rx, ry;  // p_k - p_{k-1}
  S fx, fy;  // m_k (a_c_k - g): net force on the link plus the weight it must carry
  S alpha;   // absolute angular acceleration
};

namespace newton_euler_detail {

// x^2 by S's own sqr where it has one (an interval's is never negative, unlike x * x).
template <class S>
S square(const S& x) {
  if constexpr (requires { sqr(x); })
    return sqr(x);
  else
    return x * x;
}

}  // namespace newton_euler_detail

// Joint torques tau for joint angles q, rates qd and accelerations qdd under `gravity`; every
// span has robot.dof() elements, `links` is the caller's scratch. Every planned torque, and
// so every plan, depends on the double results to the bit: keep the order of operations
// (written as the Eigen Vec2 code it replaced evaluated it), even where another grouping of
// the same sums would give narrower intervals.
template <class S>
void newton_euler(const Robot& robot, std::span<const S> q, std::span<const S> qd, std::span<const S> qdd,
                  const Vec2& gravity, std::span<S> tau, std::span<NewtonEulerLink<S>> links) {
  const std::size_t n = robot.links.size();

  // Forward: absolute angles, rates and accelerations accumulate from the base.
  S phi{}, omega{}, alpha{};
  S ax{}, ay{};  // acceleration of p_{k-1}; the base is fixed
  for (std::size_t k = 0; k < n; ++k) {
    const Link& link = robot.links[k];
    phi = phi + q[k];
    omega = omega + qd[k];
    alpha = alpha + qdd[k];
    const auto [sin_phi, cos_phi] = sine_cosine(phi);
    const S rx = link.length * cos_phi, ry = link.length * sin_phi;
    const S rcx = link.com * rx, rcy = link.com * ry;
    const S w2 = newton_euler_detail::square(omega);
    // a_c = a_{k-1} + alpha x r_c - omega^2 r_c, and a_k likewise with r.
    const S acx = (ax + alpha * -rcy) - w2 * rcx, acy = (ay + alpha * rcx) - w2 * rcy;
    ax = ax + (alpha * -ry - w2 * rx);
    ay = ay + (alpha * rx - w2 * ry);
    links[k] = {rx, ry, link.mass * (acx - gravity.x()), link.mass * (acy - gravity.y()), alpha};
  }

  // Backward: each joint carries its link and everything beyond it,
  // tau_k = tau_{k+1} + I alpha + r_c x F_k + r x f_{k+1}.
  S fx{}, fy{};  // force joint k+1 exerts on link k+1
  S moment{};    // torque at joint k+1
  for (std::size_t k = n; k-- > 0;) {
    const Link& link = robot.links[k];
    const NewtonEulerLink<S>& s = links[k];
    const S own = link.inertia * s.alpha + ((link.com * s.rx) * s.fy - (link.com * s.ry) * s.fx);
    moment = moment + (own + (s.rx * fy - s.ry * fx));
    fx = fx + s.fx;
    fy = fy + s.fy;
    tau[k] = moment;
  }
}

}  // namespace heptaplan
