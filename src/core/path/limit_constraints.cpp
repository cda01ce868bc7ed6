#include "core/path/limit_constraints.hpp"

#include "core/math/dual.hpp"
#include "core/math/polynomial.hpp"
#include "core/model/newton_euler.hpp"
#include "heptaplan/joint_path.hpp"

#include <cmath>
#include <stdexcept>

namespace heptaplan {
namespace {

// p, p', p'', p''' at r.
std::array<double, 4> derivatives_at(const Coefficients& p, double r) {
  std::array<double, 4> out{};
  std::vector<double> c(p.begin(), p.end());
  for (std::size_t d = 0; d < out.size(); ++d) {
    out[d] = polynomial::evaluate(c, r);
    c = polynomial::derivative(c);
  }
  return out;
}

double limit_of(const Link& link, LimitKind kind) {
  switch (kind) {
    case LimitKind::velocity: return link.max_velocity;
    case LimitKind::acceleration: return link.max_acceleration;
    case LimitKind::jerk: return link.max_jerk;
    case LimitKind::torque: return link.max_torque;
  }
  return 0.0;
}

}  // namespace

LimitConstraints::LimitConstraints(const Problem& problem, std::span<const double> r)
    : problem_(problem), dof_(problem.robot.dof()) {
  // The basis of chromosome.hpp as polynomials: the quintic and the shapes of a6 and a7.
  const Coefficients quintic = joint_polynomial(0.0, 1.0, 0.0, 0.0);
  const Coefficients shape6 = joint_polynomial(0.0, 0.0, 1.0, 0.0);
  const Coefficients shape7 = joint_polynomial(0.0, 0.0, 0.0, 1.0);
  for (double x : r) {
    if (!(x >= 0.0 && x <= 1.0)) throw std::invalid_argument("LimitConstraints: a point outside [0, 1]");
    points_.push_back({x, derivatives_at(quintic, x), derivatives_at(shape6, x), derivatives_at(shape7, x)});
  }
}

void LimitConstraints::evaluate(std::span<const double> genes, double duration, std::span<double> values,
                                std::span<double> gradient) const {
  using D = dual::Dual<double>;
  const auto n = static_cast<std::size_t>(dof_), vars = variables();
  const double T = duration;
  const double scale[4] = {1.0 / T, 1.0 / (T * T), 1.0 / (T * T * T), 0.0};  // d/dr^k to d/dt^k
  const bool with_gradient = !gradient.empty();
  if (values.size() != size() || (with_gradient && gradient.size() != size() * vars))
    throw std::invalid_argument("LimitConstraints::evaluate: wrong output size");
  if (with_gradient) std::fill(gradient.begin(), gradient.end(), 0.0);

  thread_local std::vector<D> q, qd, qdd, tau;
  thread_local std::vector<NewtonEulerLink<D>> scratch;
  q.resize(n), qd.resize(n), qdd.resize(n), tau.resize(n), scratch.resize(n);
  thread_local std::vector<std::array<double, 4>> theta;  // joint k's r-derivatives 0..3
  theta.resize(n);

  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Point& p = points_[i];
    for (std::size_t k = 0; k < n; ++k) {
      const double span = problem_.goal[k] - problem_.start[k];
      for (std::size_t d = 0; d < 4; ++d)
        theta[k][d] = span * p.quintic[d] + genes[2 * k] * p.shape6[d] + genes[2 * k + 1] * p.shape7[d];
      theta[k][0] += problem_.start[k];
    }
    // Velocity, acceleration and jerk of joint k depend on its own genes and T only.
    for (std::size_t k = 0; k < n; ++k) {
      const Link& link = problem_.robot.links[k];
      for (std::size_t kind = 0; kind < 3; ++kind) {
        const std::size_t c = (i * n + k) * 4 + kind;
        const double limit = limit_of(link, static_cast<LimitKind>(kind));
        const double x = theta[k][kind + 1] * scale[kind];
        values[c] = std::abs(x) / limit - 1.0;
        if (!with_gradient) continue;
        const double sign = x < 0 ? -1.0 : 1.0;
        double* g = gradient.data() + c * vars;
        g[2 * k] = sign * p.shape6[kind + 1] * scale[kind] / limit;
        g[2 * k + 1] = sign * p.shape7[kind + 1] * scale[kind] / limit;
        g[2 * n] = -static_cast<double>(kind + 1) * sign * x / T / limit;  // x ~ T^-(kind+1)
      }
    }
    // Torques: one forward-mode pass per variable (the value comes with each).
    const std::size_t passes = with_gradient ? vars : 1;
    for (std::size_t v = 0; v < passes; ++v) {
      for (std::size_t k = 0; k < n; ++k) {
        q[k] = {theta[k][0], 0.0};
        qd[k] = {theta[k][1] / T, 0.0};
        qdd[k] = {theta[k][2] / (T * T), 0.0};
      }
      if (!with_gradient) {
      } else if (v < 2 * n) {  // gene v belongs to joint v / 2
        const std::size_t k = v / 2;
        const std::array<double, 4>& s = v % 2 == 0 ? p.shape6 : p.shape7;
        q[k].d = s[0], qd[k].d = s[1] / T, qdd[k].d = s[2] / (T * T);
      } else {  // T
        for (std::size_t k = 0; k < n; ++k)
          qd[k].d = -theta[k][1] / (T * T), qdd[k].d = -2.0 * theta[k][2] / (T * T * T);
      }
      newton_euler<D>(problem_.robot, q, qd, qdd, problem_.robot.gravity, tau, scratch);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t c = (i * n + k) * 4 + 3;
        const double limit = problem_.robot.links[k].max_torque;
        values[c] = std::abs(tau[k].v) / limit - 1.0;
        if (with_gradient) gradient[c * vars + v] = (tau[k].v < 0 ? -1.0 : 1.0) * tau[k].d / limit;
      }
    }
  }
}

}  // namespace heptaplan
