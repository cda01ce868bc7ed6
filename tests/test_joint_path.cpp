// The 7th-degree joint path: boundary conditions at random genes, agreement with a direct
// solve of the end conditions, derivatives against finite differences, peaks against sampling.
#include "heptaplan/joint_path.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <random>

using namespace heptaplan;

TEST(JointPath, MeetsAllSixBoundaryConditionsAtRandomGenes) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gene(-100.0, 100.0), angle(0.0, 6.283);
  for (int trial = 0; trial < 1000; ++trial) {
    const double start = angle(rng), goal = angle(rng);
    JointPath p = JointPath::single({joint_polynomial(start, goal, gene(rng), gene(rng))});
    EXPECT_NEAR(p.value(0, 0.0), start, 1e-12);
    EXPECT_NEAR(p.value(0, 1.0), goal, 1e-10);
    for (int d = 1; d <= 2; ++d) {
      EXPECT_NEAR(p.value(0, 0.0, d), 0.0, 1e-12);
      EXPECT_NEAR(p.value(0, 1.0, d), 0.0, 1e-9);
    }
  }
}

TEST(JointPath, AgreesWithDirectSolveOfEndConditions) {
  // a3, a4, a5 from the 3x3 system theta(1) = goal, theta'(1) = 0, theta''(1) = 0.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  Eigen::Matrix3d m;
  m << 1, 1, 1, 3, 4, 5, 6, 12, 20;
  for (int trial = 0; trial < 200; ++trial) {
    const double start = u(rng) / 30, goal = u(rng) / 30, a6 = u(rng), a7 = u(rng);
    const Eigen::Vector3d rhs(goal - start - a6 - a7, -6 * a6 - 7 * a7, -30 * a6 - 42 * a7);
    const Eigen::Vector3d a = m.partialPivLu().solve(rhs);
    const Coefficients c = joint_polynomial(start, goal, a6, a7);
    EXPECT_DOUBLE_EQ(c[0], start);
    EXPECT_EQ(c[1], 0.0);
    EXPECT_EQ(c[2], 0.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[3 + i], a[i], 1e-9 * (1 + std::abs(a[i])));
    EXPECT_EQ(c[6], a6);
    EXPECT_EQ(c[7], a7);
  }
}

TEST(JointPath, ZeroGenesGiveTheQuintic) {
  const Coefficients c = joint_polynomial(1.0, 3.0, 0.0, 0.0);
  EXPECT_EQ(c, (Coefficients{1.0, 0, 0, 20.0, -30.0, 12.0, 0, 0}));
}

TEST(JointPath, DerivativesMatchFiniteDifferences) {
  const JointPath p = JointPath::from_genes(std::vector<double>{0.3, 1.2}, std::vector<double>{2.1, 0.6},
                                            std::vector<double>{57.0, -74.9, -40.3, 77.9});
  const double h = 1e-5;
  for (double r : {0.1, 0.37, 0.5, 0.93}) {
    for (int k = 0; k < 2; ++k) {
      for (int d = 1; d <= 3; ++d) {
        const double fd = (p.value(k, r + h, d - 1) - p.value(k, r - h, d - 1)) / (2 * h);
        EXPECT_NEAR(p.value(k, r, d), fd, 1e-5 * (1 + std::abs(fd)));
      }
    }
  }
}

TEST(JointPath, GenesAreReadInPairsPerJoint) {
  const std::vector<double> start{0.1, 0.2, 0.3}, goal{1.1, 1.2, 1.3}, genes{1, 2, 3, 4, 5, 6};
  const JointPath p = JointPath::from_genes(start, goal, genes);
  ASSERT_EQ(p.dof(), 3);
  EXPECT_EQ(p.joints()[1][6], 3.0);
  EXPECT_EQ(p.joints()[1][7], 4.0);
  EXPECT_THROW(JointPath::from_genes(start, goal, std::vector<double>{1, 2}), std::invalid_argument);
}

TEST(JointPath, PeaksAndRangeMatchDenseSampling) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> gene(-100.0, 100.0), angle(0.0, 6.283);
  for (int trial = 0; trial < 100; ++trial) {
    JointPath p = JointPath::single({joint_polynomial(angle(rng), angle(rng), gene(rng), gene(rng))});
    for (int d = 0; d <= 3; ++d) {
      double sampled = 0.0, lo = INFINITY, hi = -INFINITY;
      for (int i = 0; i <= 20000; ++i) {
        const double y = p.value(0, i / 20000.0, d);
        sampled = std::max(sampled, std::abs(y));
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
      const double peak = p.peak(0, d);
      EXPECT_GE(peak, sampled * (1 - 1e-12));
      EXPECT_NEAR(peak, sampled, 1e-5 * (1 + sampled));
      if (d == 0) {
        const auto [rlo, rhi] = p.range(0);
        EXPECT_NEAR(rlo, lo, 1e-6);
        EXPECT_NEAR(rhi, hi, 1e-6);
      }
    }
  }
}
