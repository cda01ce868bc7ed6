// The recursive Newton-Euler inverse dynamics of the planar arm, generic over the scalar S
// (anything with +, -, *, sin and cos): intervals and dual numbers over them for the torque
// certificate.
#pragma once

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
// span has robot.dof() elements, `links` is the caller's scratch. The physics of
// src/core/model/dynamics.cpp, regrouped so that intervals stay narrow.
template <class S>
void newton_euler(const Robot& robot, std::span<const S> q, std::span<const S> qd,
                  std::span<const S> qdd, const Vec2& gravity, std::span<S> tau,
                  std::span<NewtonEulerLink<S>> links) {
  using std::cos, std::sin;
  const std::size_t n = robot.links.size();

  S phi{}, omega{}, alpha{}, ax{}, ay{};  // ax, ay: acceleration of p_{k-1}
  for (std::size_t k = 0; k < n; ++k) {
    const Link& link = robot.links[k];
    phi = phi + q[k];
    omega = omega + qd[k];
    alpha = alpha + qdd[k];
    const S rx = link.length * cos(phi), ry = link.length * sin(phi);
    const S w2 = newton_euler_detail::square(omega);
    // Acceleration of p_k relative to p_{k-1}: alpha x r - omega^2 r; the centre of mass
    // moves by the fraction com of it.
    const S ex = (-1.0 * (alpha * ry)) - w2 * rx, ey = alpha * rx - w2 * ry;
    links[k] = {rx, ry, link.mass * ((ax + link.com * ex) - gravity.x()),
                link.mass * ((ay + link.com * ey) - gravity.y()), alpha};
    ax = ax + ex;
    ay = ay + ey;
  }
  // Backward: tau_k = tau_{k+1} + I alpha + (com r) x F_k + r x f_{k+1}.
  S fx{}, fy{}, moment{};
  for (std::size_t k = n; k-- > 0;) {
    const Link& link = robot.links[k];
    const NewtonEulerLink<S>& s = links[k];
    moment = moment + link.inertia * s.alpha + (s.rx * (link.com * s.fy + fy) - s.ry * (link.com * s.fx + fx));
    fx = fx + s.fx;
    fy = fy + s.fy;
    tau[k] = moment;
  }
}

}  // namespace heptaplan
