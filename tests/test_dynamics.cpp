// Newton-Euler inverse dynamics checked against an independent Lagrangian model: COM
// Jacobians written from the geometry, torques from finite differences of L = T - V.
#include "core/model/dynamics.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>

#include "allocation_counter.hpp"

namespace heptaplan {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double pi = std::numbers::pi;

std::span<const double> view(const VectorXd& v) { return {v.data(), std::size_t(v.size())}; }

VectorXd id(const Robot& robot, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, const Vec2& g) {
  VectorXd tau(q.size());
  inverse_dynamics(robot, view(q), view(qd), view(qdd), g, {tau.data(), std::size_t(tau.size())});
  return tau;
}

// ---- the independent model ----

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 left_normal(const Vec2& v) { return {-v.y(), v.x()}; }

// Position of the centre of mass of link k.
Vec2 com_position(const Robot& robot, const VectorXd& q, int k) {
  Vec2 p = robot.base;
  double phi = 0.0;
  for (int i = 0; i < k; ++i) p += robot.links[i].length * unit(phi += q[i]);
  return p + robot.links[k].com * robot.links[k].length * unit(phi + q[k]);
}

// d c_k / d q (2 x N): joint j swings every link i >= j about p_{j-1}, so its column is the
// left normal of the lever from p_{j-1} to c_k.
MatrixXd com_jacobian(const Robot& robot, const VectorXd& q, int k) {
  const int n = robot.dof();
  MatrixXd J = MatrixXd::Zero(2, n);
  std::vector<double> phi(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) phi[i] = sum += q[i];
  for (int j = 0; j <= k; ++j) {
    Vec2 lever = robot.links[k].com * robot.links[k].length * unit(phi[k]);
    for (int i = j; i < k; ++i) lever += robot.links[i].length * unit(phi[i]);
    J.col(j) = left_normal(lever);
  }
  return J;
}

double lagrangian(const Robot& robot, const VectorXd& q, const VectorXd& qd, const Vec2& g) {
  double L = 0.0, omega = 0.0;
  for (int k = 0; k < robot.dof(); ++k) {
    const Link& link = robot.links[k];
    omega += qd[k];
    const Vec2 v = com_jacobian(robot, q, k) * qd;
    L += 0.5 * link.mass * v.squaredNorm() + 0.5 * link.inertia * omega * omega;  // T
    L += link.mass * g.dot(com_position(robot, q, k));                            // -V
  }
  return L;
}

// Fourth-order central difference of a scalar function at 0.
template <class F>
double derivative(F f, double h) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

// tau = d/dt (dL/dqd) - dL/dq along q(t) = q + qd t + qdd t^2 / 2.
VectorXd lagrange_torque(const Robot& robot, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd,
                         const Vec2& g) {
  const int n = robot.dof();
  VectorXd tau(n);
  for (int i = 0; i < n; ++i) {
    const VectorXd e = VectorXd::Unit(n, i);
    // L is quadratic in qd, so a central difference with a big step is exact for dL/dqd.
    auto momentum = [&](const VectorXd& qt, const VectorXd& qdt) {
      return (lagrangian(robot, qt, qdt + e, g) - lagrangian(robot, qt, qdt - e, g)) / 2.0;
    };
    const double dp_dt =
        derivative([&](double t) { return momentum(q + qd * t + qdd * (t * t / 2), qd + qdd * t); }, 1e-3);
    const double dL_dq = derivative([&](double h) { return lagrangian(robot, q + h * e, qd, g); }, 1e-3);
    tau[i] = dp_dt - dL_dq;
  }
  return tau;
}

MatrixXd jacobian_mass_matrix(const Robot& robot, const VectorXd& q) {
  const int n = robot.dof();
  MatrixXd M = MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    const MatrixXd J = com_jacobian(robot, q, k);
    const VectorXd w = (VectorXd::LinSpaced(n, 0, n - 1).array() <= k).cast<double>();
    M += robot.links[k].mass * J.transpose() * J + robot.links[k].inertia * w * w.transpose();
  }
  return M;
}

// ---- random cases ----

struct Case {
  Robot robot;
  VectorXd q, qd, qdd;
};

Case random_case(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  Case c;
  c.robot.base = Vec2(in(-1, 1), in(-1, 1));
  for (int k = 0; k < n; ++k) {
    Link link;
    link.length = in(0.1, 1.0);
    link.mass = in(0.2, 5.0);
    link.com = u(rng);
    link.inertia = in(0.0, 0.2) * link.mass * link.length * link.length;
    c.robot.links.push_back(link);
  }
  c.q = VectorXd::NullaryExpr(n, [&] { return in(-pi, pi); });
  c.qd = VectorXd::NullaryExpr(n, [&] { return in(-3, 3); });
  c.qdd = VectorXd::NullaryExpr(n, [&] { return in(-10, 10); });
  return c;
}

Vec2 random_gravity(std::mt19937& rng) {
  const double a = std::uniform_real_distribution<double>(-pi, pi)(rng);
  return 9.81 * unit(a);
}

// ---- tests ----

TEST(DynamicsModel, ComJacobianMatchesFiniteDifferences) {
  // The reference model itself must be right before anything is compared with it.
  std::mt19937 rng(1);
  for (int n = 1; n <= 5; ++n) {
    const Case c = random_case(n, rng);
    for (int k = 0; k < n; ++k) {
      const MatrixXd J = com_jacobian(c.robot, c.q, k);
      for (int j = 0; j < n; ++j) {
        const VectorXd e = VectorXd::Unit(n, j);
        const Vec2 fd = (com_position(c.robot, c.q + 1e-6 * e, k) - com_position(c.robot, c.q - 1e-6 * e, k)) / 2e-6;
        EXPECT_NEAR((J.col(j) - fd).norm(), 0.0, 1e-8) << "n=" << n << " k=" << k << " j=" << j;
      }
    }
  }
}

void expect_matches_lagrangian(const Case& c, const Vec2& g, double rel_tol) {
  const VectorXd ne = id(c.robot, c.q, c.qd, c.qdd, g);
  const VectorXd lagrange = lagrange_torque(c.robot, c.q, c.qd, c.qdd, g);
  const double err = (ne - lagrange).lpNorm<Eigen::Infinity>();
  EXPECT_LE(err, rel_tol * (1.0 + lagrange.lpNorm<Eigen::Infinity>()))
      << "N=" << c.robot.dof() << " g=" << g.transpose() << "\nNE:       " << ne.transpose()
      << "\nLagrange: " << lagrange.transpose();
}

TEST(InverseDynamics, MatchesLagrangianWithAndWithoutGravity) {
  std::mt19937 rng(2);
  for (int n = 1; n <= 5; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const Case c = random_case(n, rng);
      expect_matches_lagrangian(c, Vec2::Zero(), 1e-7);
      expect_matches_lagrangian(c, Vec2(0.0, -9.81), 1e-7);
      expect_matches_lagrangian(c, random_gravity(rng), 1e-7);
    }
  }
}

TEST(InverseDynamics, MatchesLagrangianBeyondTheStackLimit) {
  // 65 links takes the heap fallback; small links keep the arm well-conditioned.
  std::mt19937 rng(3);
  Case c = random_case(65, rng);
  for (Link& link : c.robot.links) link.length /= 10.0, link.inertia /= 100.0;
  expect_matches_lagrangian(c, Vec2(0.0, -9.81), 1e-6);
}

TEST(InverseDynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesJacobians) {
  std::mt19937 rng(4);
  for (int n = 1; n <= 6; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      const Case c = random_case(n, rng);
      MatrixXd M(n, n);
      const VectorXd zero = VectorXd::Zero(n);
      for (int j = 0; j < n; ++j) M.col(j) = id(c.robot, c.q, zero, VectorXd::Unit(n, j), Vec2::Zero());
      const double scale = M.norm();
      EXPECT_LE((M - M.transpose()).norm(), 1e-12 * scale);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
      EXPECT_EQ(Eigen::LLT<MatrixXd>(M).info(), Eigen::Success);
      EXPECT_LE((M - jacobian_mass_matrix(c.robot, c.q)).norm(), 1e-12 * scale);
    }
  }
}

TEST(InverseDynamics, SinglePendulumClosedForm) {
  std::mt19937 rng(5);
  const double g = 9.81;
  for (int trial = 0; trial < 50; ++trial) {
    Case c = random_case(1, rng);
    const Link& link = c.robot.links[0];
    const double lc = link.com * link.length;
    // The velocity term drops out: centripetal force points at the joint.
    const double expected = (link.inertia + link.mass * lc * lc) * c.qdd[0] + link.mass * g * lc * std::cos(c.q[0]);
    EXPECT_NEAR(id(c.robot, c.q, c.qd, c.qdd, Vec2(0, -g))[0], expected, 1e-12 * (1 + std::abs(expected)));
  }
}

TEST(InverseDynamics, HoldingAgainstGravityByHand) {
  Robot robot;
  robot.links = {Link{.length = 0.5, .mass = 2.0, .com = 0.5, .inertia = 0.1},
                 Link{.length = 0.4, .mass = 1.0, .com = 0.25, .inertia = 0.05}};
  const Vec2 g(0.0, -9.81);
  const VectorXd zero = VectorXd::Zero(2);
  // Horizontal along +x: joint 1 lifts both links (positive, counter-clockwise), joint 2 its own.
  const VectorXd flat = id(robot, zero, zero, zero, g);
  EXPECT_NEAR(flat[0], 9.81 * (2.0 * 0.25 + 1.0 * (0.5 + 0.1)), 1e-12);
  EXPECT_NEAR(flat[1], 9.81 * 1.0 * 0.1, 1e-12);
  // Pointing straight up: no torque needed.
  const VectorXd up = id(robot, VectorXd::Unit(2, 0) * (pi / 2), zero, zero, g);
  EXPECT_NEAR(up[0], 0.0, 1e-12);
  EXPECT_NEAR(up[1], 0.0, 1e-12);
  // Pointing along -x: the opposite torques.
  const VectorXd back = id(robot, VectorXd::Unit(2, 0) * pi, zero, zero, g);
  EXPECT_NEAR(back[0], -flat[0], 1e-12);
  EXPECT_NEAR(back[1], -flat[1], 1e-12);
}

TEST(InverseDynamics, TimeScalingDecomposition) {
  // What the planner relies on: tau(q, qd/T, qdd/T^2, g) = ID(q, qd, qdd, 0)/T^2 + ID(q, 0, 0, g).
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> duration(0.05, 50.0);
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const Case c = random_case(n, rng);
      const Vec2 g = random_gravity(rng);
      const double T = duration(rng);
      const VectorXd zero = VectorXd::Zero(n);
      const VectorXd whole = id(c.robot, c.q, c.qd / T, c.qdd / (T * T), g);
      const VectorXd inertial = id(c.robot, c.q, c.qd, c.qdd, Vec2::Zero()) / (T * T);
      const VectorXd gravity = id(c.robot, c.q, zero, zero, g);
      const double scale = inertial.norm() + gravity.norm();
      EXPECT_LE((whole - inertial - gravity).norm(), 1e-13 * scale) << "n=" << n << " T=" << T;
    }
  }
}

TEST(InverseDynamics, DoesNotAllocateUpToSixtyFourLinks) {
  std::mt19937 rng(7);
  for (int n : {1, 3, 64}) {
    const Case c = random_case(n, rng);
    VectorXd tau(n);
    const std::size_t before = allocations;
    inverse_dynamics(c.robot, view(c.q), view(c.qd), view(c.qdd), Vec2(0, -9.81), {tau.data(), std::size_t(n)});
    EXPECT_EQ(allocations, before) << "n=" << n;
  }
}

TEST(InverseDynamics, WrongSizesThrow) {
  std::mt19937 rng(8);
  const Case c = random_case(3, rng);
  const VectorXd two = VectorXd::Zero(2);
  VectorXd tau(3), short_tau(2);
  EXPECT_THROW(inverse_dynamics(c.robot, view(two), view(c.qd), view(c.qdd), Vec2::Zero(), {tau.data(), 3}),
               std::invalid_argument);
  EXPECT_THROW(inverse_dynamics(c.robot, view(c.q), view(c.qd), view(c.qdd), Vec2::Zero(), {short_tau.data(), 2}),
               std::invalid_argument);
}

}  // namespace
}  // namespace heptaplan
