// LimitConstraints against independent derivations: its values against the Trajectory's state
// (JointPath derivatives and inverse dynamics computed another way), its gradients against
// central differences of its own values.
#include "core/path/limit_constraints.hpp"

#include "heptaplan/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace heptaplan;

namespace {

Problem random_problem(std::mt19937_64& rng, int links, bool gravity) {
  std::uniform_real_distribution<double> angle(0.5, 2.5), length(0.1, 0.4), mass(0.5, 3.0), limit(2.0, 30.0);
  Problem p;
  if (gravity) p.robot.gravity = Vec2(0.0, -9.81);
  for (int k = 0; k < links; ++k) {
    Link link;
    link.length = length(rng);
    link.mass = mass(rng);
    link.inertia = link.mass * link.length * link.length / 12;
    link.com = 0.3 + 0.4 * std::uniform_real_distribution<double>(0, 1)(rng);
    link.max_velocity = limit(rng), link.max_acceleration = limit(rng);
    link.max_jerk = limit(rng), link.max_torque = limit(rng);
    p.robot.links.push_back(link);
    p.start.push_back(angle(rng));
    p.goal.push_back(angle(rng));
  }
  return p;
}

std::vector<double> random_genes(std::mt19937_64& rng, int links) {
  std::uniform_real_distribution<double> gene(-60.0, 60.0);
  std::vector<double> g(2 * static_cast<std::size_t>(links));
  for (double& x : g) x = gene(rng);
  return g;
}

const std::vector<double> kPoints = {0.0, 0.013, 0.25, 0.5, 0.61, 0.9, 1.0};

}  // namespace

TEST(LimitConstraints, ValuesAreTheTrajectorysQuantitiesOverTheirLimits) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int links = 1 + trial % 5;
    const Problem problem = random_problem(rng, links, trial % 2 == 1);
    const std::vector<double> genes = random_genes(rng, links);
    const double T = std::uniform_real_distribution<double>(0.3, 6.0)(rng);
    const LimitConstraints limits(problem, kPoints);
    std::vector<double> values(limits.size());
    limits.evaluate(genes, T, values, {});

    const Trajectory trajectory(problem.robot, JointPath::from_genes(problem.start, problem.goal, genes), T);
    State s;
    for (std::size_t c = 0; c < limits.size(); ++c) {
      trajectory.state_at(limits.point(c), s);
      const auto k = static_cast<std::size_t>(limits.joint(c));
      const Link& link = problem.robot.links[k];
      double expected = 0.0;
      switch (limits.kind(c)) {
        case LimitKind::velocity: expected = std::abs(s.velocity[k]) / link.max_velocity; break;
        case LimitKind::acceleration: expected = std::abs(s.acceleration[k]) / link.max_acceleration; break;
        case LimitKind::jerk: expected = std::abs(s.jerk[k]) / link.max_jerk; break;
        case LimitKind::torque: expected = std::abs(s.torque[k]) / link.max_torque; break;
      }
      EXPECT_NEAR(values[c], expected - 1.0, 1e-9 * std::max(1.0, expected)) << "constraint " << c;
    }
  }
}

TEST(LimitConstraints, GradientsMatchCentralDifferences) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int links = 1 + trial % 4;
    const Problem problem = random_problem(rng, links, trial % 3 != 0);
    std::vector<double> x = random_genes(rng, links);
    x.push_back(std::uniform_real_distribution<double>(0.5, 5.0)(rng));
    const LimitConstraints limits(problem, kPoints);
    const std::size_t m = limits.size(), vars = limits.variables();
    ASSERT_EQ(vars, x.size());
    std::vector<double> values(m), gradient(m * vars), plus(m), minus(m);
    auto eval = [&](const std::vector<double>& z, std::vector<double>& out, std::span<double> g) {
      limits.evaluate(std::span<const double>(z.data(), vars - 1), z.back(), out, g);
    };
    eval(x, values, gradient);
    for (std::size_t v = 0; v < vars; ++v) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[v]));
      std::vector<double> up = x, down = x;
      up[v] += h, down[v] -= h;
      eval(up, plus, {});
      eval(down, minus, {});
      for (std::size_t c = 0; c < m; ++c) {
        // |x| kinks where a quantity crosses zero: skip constraints whose sign flips within h.
        if ((plus[c] + 1.0) * (minus[c] + 1.0) == 0.0 || std::abs(values[c] + 1.0) < 1e-6) continue;
        const double numeric = (plus[c] - minus[c]) / (2 * h);
        const double analytic = gradient[c * vars + v];
        EXPECT_NEAR(analytic, numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
            << "trial " << trial << " constraint " << c << " variable " << v;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(LimitConstraints, RefusesPointsOutsideTheUnitInterval) {
  std::mt19937_64 rng(3);
  const Problem problem = random_problem(rng, 2, false);
  const std::vector<double> bad = {0.5, 1.5};
  EXPECT_THROW(LimitConstraints(problem, bad), std::invalid_argument);
}
