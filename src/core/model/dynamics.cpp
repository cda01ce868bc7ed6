#include "core/model/dynamics.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace heptaplan {

namespace {

// What the backward pass needs from the forward pass, per link.
struct LinkState {
  Vec2 r;        // p_k - p_{k-1}
  Vec2 force;    // m_k (a_c_k - g): net force on the link plus the weight it must carry
  double alpha;  // absolute angular acceleration
};

// alpha x r for alpha along z and r in the plane.
Vec2 perp(const Vec2& r) { return {-r.y(), r.x()}; }

void newton_euler(const Robot& robot, std::span<const double> q, std::span<const double> qd,
                  std::span<const double> qdd, const Vec2& gravity, std::span<double> tau,
                  std::span<LinkState> state) {
  const std::size_t n = robot.links.size();

  // Forward: absolute angles, rates and accelerations accumulate from the base.
  double phi = 0.0, omega = 0.0, alpha = 0.0;
  Vec2 a_joint = Vec2::Zero();  // acceleration of p_{k-1}; the base is fixed
  for (std::size_t k = 0; k < n; ++k) {
    const Link& link = robot.links[k];
    phi += q[k];
    omega += qd[k];
    alpha += qdd[k];
    const Vec2 r = link.length * Vec2(std::cos(phi), std::sin(phi));
    const Vec2 rc = link.com * r;
    const Vec2 a_com = a_joint + alpha * perp(rc) - omega * omega * rc;
    a_joint += alpha * perp(r) - omega * omega * r;
    state[k] = {r, link.mass * (a_com - gravity), alpha};
  }

  // Backward: each joint carries its link and everything beyond it.
  Vec2 f = Vec2::Zero();  // force joint k+1 exerts on link k+1
  double moment = 0.0;    // torque at joint k+1
  for (std::size_t k = n; k-- > 0;) {
    const Link& link = robot.links[k];
    const LinkState& s = state[k];
    moment += link.inertia * s.alpha + cross(link.com * s.r, s.force) + cross(s.r, f);
    f += s.force;
    tau[k] = moment;
  }
}

}  // namespace

void inverse_dynamics(const Robot& robot, std::span<const double> q, std::span<const double> qd,
                      std::span<const double> qdd, const Vec2& gravity, std::span<double> tau) {
  const std::size_t n = robot.links.size();
  if (q.size() != n || qd.size() != n || qdd.size() != n || tau.size() != n)
    throw std::invalid_argument("inverse_dynamics: every span needs dof() elements");
  // The planner calls this in its innermost loop: keep the common sizes off the heap.
  constexpr std::size_t stack_links = 64;
  if (n <= stack_links) {
    std::array<LinkState, stack_links> state;
    newton_euler(robot, q, qd, qdd, gravity, tau, std::span(state).first(n));
  } else {
    std::vector<LinkState> state(n);
    newton_euler(robot, q, qd, qdd, gravity, tau, state);
  }
}

}  // namespace heptaplan
