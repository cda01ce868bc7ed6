// Piecewise paths: 7th-degree Hermite pieces meet their knots' values and derivatives at random
// data and lengths; a random C3 chain passes path_defect, agrees with itself across knots, and
// its exact peaks and ranges bound dense sampling tightly; path_defect names each malformed
// tiling; the one-piece path is the paper's polynomial.
#include "core/math/polynomial.hpp"
#include "core/pieces/hermite_path.hpp"
#include "heptaplan/joint_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

// A random chain of `pieces` pieces over `joints` joints, zero velocity and acceleration at both ends.
JointPath random_chain(std::mt19937_64& rng, int pieces, int joints) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), gap(0.2, 1.0);
  std::vector<double> r{0.0};
  for (int i = 0; i < pieces; ++i) r.push_back(r.back() + gap(rng));
  for (double& x : r) x /= r.back();
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < r.size(); ++i) {
    Knot k{r[i], {}};
    const bool end = i == 0 || i + 1 == r.size();
    for (int j = 0; j < joints; ++j)
      k.joints.push_back({2 + u(rng), end ? 0.0 : 5 * u(rng), end ? 0.0 : 50 * u(rng), 500 * u(rng)});
    knots.push_back(k);
  }
  return hermite_path(knots);
}

}  // namespace

TEST(HermiteRow, MeetsBothEndsToTheThirdDerivative) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0), length(0.02, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    // A motion's data: the angle moves by about the speed times the length.
    const double l = length(rng);
    const KnotValue a{u(rng), u(rng), 10 * u(rng), 100 * u(rng)};
    const KnotValue b{a[0] + l * u(rng), u(rng), 10 * u(rng), 100 * u(rng)};
    const JointPath p = JointPath::single({hermite_row(a, b, l)});
    for (int d = 0; d <= 3; ++d) {  // p is in u: a d-th derivative in r is that in u over l^d
      const double scale = std::pow(l, -d);
      // Within formats.md's knot tolerance, for pieces as short as 1/50 of the motion.
      EXPECT_NEAR(p.value(0, 0.0, d) * scale, a[d], 1e-9 * std::max(1.0, std::abs(a[d])));
      EXPECT_NEAR(p.value(0, 1.0, d) * scale, b[d], 1e-9 * std::max(1.0, std::abs(b[d])));
    }
  }
}

// A chain at rest at every knot (the straight segments between waypoints): each row is the
// smoothstep times its move, and its derivatives at the knots must come out exactly zero, or
// the jerk's rounding, divided by the length cubed, breaks formats.md's 1e-9 on short pieces.
TEST(HermiteRow, AChainAtRestAtItsKnotsIsExactlyStillThere) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-6.0, 6.0), length(0.001, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Knot> knots;
    double r = 0.0;
    const int pieces = 2 + trial % 12;
    std::vector<double> lengths;
    for (int i = 0; i < pieces; ++i) lengths.push_back(length(rng)), r += lengths.back();
    double at = 0.0;
    for (int i = 0; i <= pieces; ++i) {
      Knot k{i == pieces ? 1.0 : at / r, {}};
      for (int j = 0; j < 3; ++j) k.joints.push_back({angle(rng), 0.0, 0.0, 0.0});
      knots.push_back(k);
      if (i < pieces) at += lengths[static_cast<std::size_t>(i)];
    }
    const JointPath p = hermite_path(knots);
    ASSERT_EQ(path_defect(p, 3), "") << trial;
    for (const PathPiece& piece : p.pieces)
      for (std::size_t j = 0; j < 3; ++j)
        for (int d = 1; d <= 3; ++d) {
          const JointPath alone = JointPath::single({piece.joints[j]});
          EXPECT_EQ(alone.value(0, 0.0, d), 0.0) << trial;
          EXPECT_EQ(alone.value(0, 1.0, d), 0.0) << trial;
        }
    for (std::size_t i = 0; i < knots.size(); ++i)  // the angles, to well within the tolerance
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(p.value(j, knots[i].r, 0), knots[i].joints[static_cast<std::size_t>(j)][0], 1e-10);
  }
}

TEST(PiecewisePath, ARandomChainIsC3AndValid) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const JointPath p = random_chain(rng, 1 + trial % 5, 3);
    ASSERT_EQ(path_defect(p, 3), "") << trial;
    for (double r : p.knots())
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d <= 3; ++d) {
          const double left = p.value(k, std::nextafter(r, 0.0), d), right = p.value(k, r, d);
          EXPECT_NEAR(left, right, 1e-6 * std::max(1.0, std::abs(right))) << "r " << r << " d " << d;
        }
    EXPECT_NEAR(p.value(0, 1.0, 1), 0.0, 1e-9);  // at rest at the far end
    EXPECT_NEAR(p.value(0, 1.0, 2), 0.0, 1e-7);
  }
}

// The one-pass angles, velocities and accelerations (Trajectory's inverse dynamics read them) are
// evaluate()'s with each derivative, and evaluate()'s are value()'s, to the bit, on chains of one
// to five pieces and at knots.
TEST(PiecewisePath, OnePassEvaluationGivesEachDerivativesBits) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const JointPath p = random_chain(rng, 1 + trial % 5, 3);
    std::vector<double> rs{0.0, 1.0};
    for (double knot : p.knots()) rs.push_back(knot);
    for (int i = 0; i < 20; ++i) rs.push_back(u(rng));
    for (double r : rs) {
      std::vector<double> q(3), qd(3), qdd(3), expected(3);
      p.evaluate(r, q, qd, qdd);
      int d = 0;
      for (const std::vector<double>* got : {&q, &qd, &qdd}) {
        p.evaluate(r, d, expected);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(expected[static_cast<std::size_t>(k)], p.value(k, r, d)) << k;
        EXPECT_EQ(*got, expected) << trial << " r " << r << " d " << d;
        ++d;
      }
    }
  }
}

TEST(PiecewisePath, PeaksAndRangesAreExactAgainstDenseSampling) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const JointPath p = random_chain(rng, 2 + trial % 4, 2);
    for (int k = 0; k < 2; ++k) {
      double lo = INFINITY, hi = -INFINITY;
      std::array<double, 4> sampled{};
      for (int i = 0; i <= 100000; ++i) {
        const double r = i / 100000.0;
        const double q = p.value(k, r);
        lo = std::min(lo, q), hi = std::max(hi, q);
        for (int d = 1; d <= 3; ++d) sampled[d] = std::max(sampled[d], std::abs(p.value(k, r, d)));
      }
      const auto [elo, ehi] = p.range(k);
      EXPECT_LE(elo, lo + 1e-12);
      EXPECT_GE(ehi, hi - 1e-12);
      EXPECT_NEAR(elo, lo, 1e-6);
      EXPECT_NEAR(ehi, hi, 1e-6);
      const std::vector<double> together = p.peaks(k, 1, 3);
      EXPECT_TRUE(p.peaks(k, 3, 1).empty());
      EXPECT_TRUE(p.peaks(k, -1, 1).empty());
      for (int d = 1; d <= 3; ++d) {
        EXPECT_EQ(together[static_cast<std::size_t>(d - 1)], p.peak(k, d)) << "found together as alone, to the bit";
        EXPECT_GE(p.peak(k, d), sampled[d] * (1 - 1e-12));
        EXPECT_NEAR(p.peak(k, d), sampled[d], 1e-3 * sampled[d]) << "d " << d;
      }
    }
  }
}

TEST(PiecewisePath, OnePieceWithTheEndJerksIsThePapersPolynomial) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gene(-100.0, 100.0);
  for (int trial = 0; trial < 200; ++trial) {
    const JointPath paper = JointPath::single({joint_polynomial(0.5, 2.0, gene(rng), gene(rng))});
    const JointPath again = hermite_path(knots_of(paper));
    ASSERT_FALSE(again.piecewise());
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(again.joints()[0][i], paper.joints()[0][i], 1e-9 * 300);
  }
}

TEST(PiecewisePath, KnotsOfRebuildsAChain) {
  std::mt19937_64 rng(9);
  const JointPath p = random_chain(rng, 4, 3);
  const JointPath q = hermite_path(knots_of(p));
  ASSERT_EQ(q.pieces.size(), p.pieces.size());
  for (double r = 0; r <= 1; r += 1.0 / 997)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(q.value(k, r), p.value(k, r), 1e-9);
}

TEST(PathDefect, NamesEveryMalformedTiling) {
  std::mt19937_64 rng(1);
  const JointPath good = random_chain(rng, 3, 2);
  ASSERT_EQ(path_defect(good, 2), "");
  EXPECT_NE(path_defect(good, 3).find("rows"), std::string::npos);
  JointPath gap = good;
  gap.pieces[1].begin += 1e-6;
  EXPECT_NE(path_defect(gap, 2).find("begins at"), std::string::npos);
  JointPath order = good;
  std::swap(order.pieces[0], order.pieces[1]);
  EXPECT_NE(path_defect(order, 2), "");
  JointPath short_end = good;
  short_end.pieces.back().end = 0.99;
  EXPECT_NE(path_defect(short_end, 2).find("not 1"), std::string::npos);
  JointPath empty_piece = good;
  empty_piece.pieces[1].end = empty_piece.pieces[1].begin;
  empty_piece.pieces[2].begin = empty_piece.pieces[1].begin;
  EXPECT_NE(path_defect(empty_piece, 2).find("no length"), std::string::npos);
  JointPath jerk = good;
  jerk.pieces[1].joints[1][3] += 1e-3;  // the third derivative at u = 0 of joint 2
  const std::string why = path_defect(jerk, 2);
  EXPECT_NE(why.find("joint 2"), std::string::npos) << why;
  JointPath nan = good;
  nan.pieces[0].joints[0][5] = NAN;
  EXPECT_NE(path_defect(nan, 2).find("non-finite"), std::string::npos);
  EXPECT_NE(path_defect(JointPath{}, 2), "");
}

// A straight piece's peaks skip the root cascade (the waypoint search certifies thousands of
// segments): the same numbers, to the bit, as the cascade's extrema of its derivatives, for
// slopes of either sign and zero, alone and as one piece of a chain.
TEST(PiecewisePath, PeaksOfAStraightPieceAreTheCascadesToTheBit) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double slope = trial % 10 == 0 ? 0.0 : u(rng);
    const Coefficients line{u(rng), slope, 0, 0, 0, 0, 0, 0};
    const double length = trial % 2 ? 1.0 : 0.25 + 0.5 * (u(rng) + 3) / 6;
    JointPath p;
    p.pieces.push_back({0.0, length, {line}});
    if (length < 1.0) p.pieces.push_back({length, 1.0, {Coefficients{0.1, 0.2, 0.3, -0.4, 0.5, -0.6, 0.7, -0.8}}});
    for (int first = 0; first <= 3; ++first)
      for (int last = first; last <= 3; ++last) {
        std::vector<double> expected(static_cast<std::size_t>(last - first + 1), 0.0);
        for (const PathPiece& piece : p.pieces) {
          const Coefficients& c = piece.joints[0];
          const auto extrema =
              polynomial::extrema_of_derivatives(std::vector<double>(c.begin(), c.end()), first, last, 0.0, 1.0);
          for (std::size_t i = 0; i < expected.size(); ++i)
            expected[i] = std::max(expected[i], std::max(std::abs(extrema[i].first), std::abs(extrema[i].second)) *
                                                    std::pow(piece.end - piece.begin, -(first + static_cast<int>(i))));
        }
        EXPECT_EQ(p.peaks(0, first, last), expected) << trial << " " << first << ".." << last;
      }
  }
}
