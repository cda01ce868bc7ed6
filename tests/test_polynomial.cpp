// Roots and extrema against polynomials built from known roots and against dense sampling.
#include "core/math/polynomial.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace heptaplan;

namespace {

// Coefficients of scale * prod (x - r_i), ascending.
std::vector<double> from_roots(const std::vector<double>& roots, double scale = 1.0) {
  std::vector<double> c{scale};
  for (double r : roots) {
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i + 1] += c[i];
      next[i] -= r * c[i];
    }
    c = next;
  }
  return c;
}

}  // namespace

TEST(Polynomial, EvaluateAndDerivative) {
  const std::vector<double> p{1.0, -2.0, 3.0};  // 1 - 2x + 3x^2
  EXPECT_DOUBLE_EQ(polynomial::evaluate(p, 2.0), 9.0);
  EXPECT_EQ(polynomial::derivative(p), (std::vector<double>{-2.0, 6.0}));
  EXPECT_EQ(polynomial::derivative(std::vector<double>{5.0}), (std::vector<double>{0.0}));
}

TEST(Polynomial, FindsKnownSimpleRootsOfRandomPolynomials) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> roots(1 + trial % 6);
    for (double& r : roots) r = u(rng);
    std::sort(roots.begin(), roots.end());
    // Keep the roots apart so each is well conditioned.
    bool apart = true;
    for (std::size_t i = 1; i < roots.size(); ++i) apart &= roots[i] - roots[i - 1] > 1e-3;
    if (!apart) continue;
    const std::vector<double> p = from_roots(roots, trial % 2 ? 3.0 : -0.25);
    std::vector<double> inside;
    for (double r : roots)
      if (r >= 0.0 && r <= 1.0) inside.push_back(r);
    const std::vector<double> found = polynomial::real_roots(p, 0.0, 1.0);
    ASSERT_EQ(found.size(), inside.size()) << "trial " << trial;
    for (std::size_t i = 0; i < inside.size(); ++i) EXPECT_NEAR(found[i], inside[i], 1e-9);
  }
}

// Beyond the 16 numbers the cascade keeps in place (polynomial.cpp), its buffers move to the
// heap: a degree-19 polynomial still has its roots found, and trailing zeros change nothing.
TEST(Polynomial, FindsTheRootsOfAPolynomialOfHighDegree) {
  std::vector<double> roots;
  for (int i = 0; i < 19; ++i) roots.push_back(0.05 * i + 0.01);
  std::vector<double> p = from_roots(roots, 1e6);
  ASSERT_GT(p.size(), 16u);
  const std::vector<double> found = polynomial::real_roots(p, 0.0, 1.0);
  ASSERT_EQ(found.size(), roots.size());
  // Evenly spaced roots are ill conditioned (Wilkinson): the rounded coefficients move them by up
  // to ~5e-5.
  for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_NEAR(found[i], roots[i], 1e-4) << i;
  p.insert(p.end(), 3, 0.0);
  EXPECT_EQ(polynomial::real_roots(p, 0.0, 1.0), found);
  const auto [lo, hi] = polynomial::extrema(p, 0.0, 1.0);
  double sampled_lo = 0.0, sampled_hi = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double y = polynomial::evaluate(p, i / 100000.0);
    sampled_lo = std::min(sampled_lo, y), sampled_hi = std::max(sampled_hi, y);
  }
  EXPECT_LE(lo, sampled_lo);
  EXPECT_GE(hi, sampled_hi);
  EXPECT_NEAR(lo, sampled_lo, 1e-6 * (hi - lo));
  EXPECT_NEAR(hi, sampled_hi, 1e-6 * (hi - lo));
}

TEST(Polynomial, FindsDoubleRootAndEndpointRoots) {
  const auto p = from_roots({0.3, 0.3, 0.8});  // touches zero at 0.3
  const auto roots = polynomial::real_roots(p, 0.0, 1.0);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0], 0.3, 1e-7);
  EXPECT_NEAR(roots[1], 0.8, 1e-12);
  const auto q = from_roots({0.0, 1.0, 0.5});
  const auto ends = polynomial::real_roots(q, 0.0, 1.0);
  ASSERT_EQ(ends.size(), 3u);
  EXPECT_DOUBLE_EQ(ends.front(), 0.0);
  EXPECT_DOUBLE_EQ(ends.back(), 1.0);
}

TEST(Polynomial, NoRootsForConstantsAndRootlessPolynomials) {
  EXPECT_TRUE(polynomial::real_roots(std::vector<double>{0.0, 0.0}, 0.0, 1.0).empty());
  EXPECT_TRUE(polynomial::real_roots(std::vector<double>{2.0}, 0.0, 1.0).empty());
  EXPECT_TRUE(polynomial::real_roots(std::vector<double>{1.0, 0.0, 1.0}, -5.0, 5.0).empty());  // 1 + x^2
}

TEST(Polynomial, ExtremaMatchDenseSampling) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> p(1 + trial % 8);
    for (double& c : p) c = u(rng);
    const auto [lo, hi] = polynomial::extrema(p, 0.0, 1.0);
    double sampled_lo = INFINITY, sampled_hi = -INFINITY;
    for (int i = 0; i <= 100000; ++i) {
      const double y = polynomial::evaluate(p, i / 100000.0);
      sampled_lo = std::min(sampled_lo, y);
      sampled_hi = std::max(sampled_hi, y);
    }
    const double scale = 1e-7 * (1.0 + std::abs(sampled_hi) + std::abs(sampled_lo));
    // Exact extrema are never inside the sampled range, and barely outside it.
    EXPECT_LE(lo, sampled_lo + 1e-12 * scale);
    EXPECT_GE(hi, sampled_hi - 1e-12 * scale);
    EXPECT_NEAR(lo, sampled_lo, scale);
    EXPECT_NEAR(hi, sampled_hi, scale);
  }
}

TEST(Polynomial, ExtremaOfDerivativesAreEachDerivativesExtremaToTheBit) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int trial = 0; trial < 600; ++trial) {
    // Degrees 0-7, some with double roots and with a zero leading coefficient (the cascade stops
    // early and the derivatives below it are searched on their own).
    std::vector<double> p = trial % 5 == 0 ? from_roots({0.3, 0.3, 0.7}, u(rng)) : std::vector<double>(1 + trial % 8);
    if (trial % 5 != 0)
      for (double& c : p) c = u(rng);
    if (trial % 7 == 0) p.push_back(0.0);
    const int first = trial % 3, last = first + trial % 4;
    const auto together = polynomial::extrema_of_derivatives(p, first, last, 0.0, 1.0);
    ASSERT_EQ(together.size(), static_cast<std::size_t>(last - first + 1));
    std::vector<double> q = p;
    for (int j = 0; j < first; ++j) q = polynomial::derivative(q);
    for (int j = first; j <= last; ++j, q = polynomial::derivative(q)) {
      const auto alone = polynomial::extrema(q, 0.0, 1.0);
      EXPECT_EQ(together[static_cast<std::size_t>(j - first)].first, alone.first) << trial << " d" << j;
      EXPECT_EQ(together[static_cast<std::size_t>(j - first)].second, alone.second) << trial << " d" << j;
    }
  }
}

TEST(Polynomial, ExtremaOfNoDerivativesAreNone) {
  const std::vector<double> p{1.0, -2.0, 0.5, 3.0};
  EXPECT_TRUE(polynomial::extrema_of_derivatives(p, 3, 1, 0.0, 1.0).empty());
  EXPECT_TRUE(polynomial::extrema_of_derivatives(p, -1, 2, 0.0, 1.0).empty());
  EXPECT_EQ(polynomial::extrema_of_derivatives(p, 0, 0, 0.0, 1.0).front(), polynomial::extrema(p, 0.0, 1.0));
}
