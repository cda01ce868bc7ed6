// The pruned grid scan (core/timing/grid_scan.hpp) on functions whose rate of change is known
// exactly, so that a scan which skips a point it must not is caught: with the exact bound it
// finds every maximum, with 0.9 of it the same scan misses them. The torque's own scan is
// checked against every point in test_time_scaling.cpp and test_piecewise_checks.cpp.
#include "core/timing/grid_scan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr int kPoints = 1001;

double grid_r(int j) { return static_cast<double>(j) / (kPoints - 1); }

// f_0 = max(0, B - 10 |r - r_B|, P - s |r - r_P|): a gentle peak B at a point the scan evaluates
// first (r_B on the stride) and a steep one P > B between such points, whose scanned neighbours
// lie far below B. sup |f_0'| = s = 100, so `rate` = s is the exact bound and 0.9 s rules the
// steep peak out.
GridSource two_peaks(int steep_at, double rate) {
  GridSource source;
  source.functions = 1;
  source.values = [steep_at](double r, std::span<double> out) {
    out[0] = std::max({0.0, 0.999 - 10.0 * std::abs(r - grid_r(200)), 1.0 - 100.0 * std::abs(r - grid_r(steep_at))});
  };
  source.rate_bounds = [rate](double, double, std::span<double> out) { out[0] = rate; };
  return source;
}

}  // namespace

TEST(GridScan, ASteepPeakBetweenTheScannedPointsIsFoundWithTheExactRateAndMissedBelowIt) {
  // Every offset from the scanned points, at the start, the middle and the end of the grid: the
  // distances to both neighbours count.
  for (const int base : {0, 500, 990})
    for (int offset = 1; offset < 10; ++offset) {
      const int j = base + offset;
      const GridMaxima exact = scan_grid(two_peaks(j, 100.0), kPoints, GridScan::pruned);
      ASSERT_EQ(exact.value.size(), 1u);
      EXPECT_EQ(exact.value[0], 1.0) << j;
      EXPECT_EQ(exact.at[0], grid_r(j)) << j;
      EXPECT_LT(exact.points, kPoints / 2) << j;
      // The test can fail: a bound 10% too small skips the peak.
      const GridMaxima under = scan_grid(two_peaks(j, 90.0), kPoints, GridScan::pruned);
      EXPECT_EQ(under.value[0], 0.999) << j;
      EXPECT_EQ(under.at[0], grid_r(200)) << j;
    }
}

// Several functions at once, each a sum of sines (sup |f'| <= sum |A| w, a sound bound), some of
// them piecewise with a break the blocks must not straddle: the maxima and the first point that
// has each are every point's, to the bit, at any stride and block.
TEST(GridScan, SumsOfSinesHaveEveryPointsMaximaToTheBit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Wave {
    double a, w, phase;
  };
  long pruned_points = 0, all_points = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t functions = 1 + trial % 4;
    const double knot = trial % 2 ? 0.1 + 0.8 * u(rng) : 2.0;  // beyond 1: no break
    // waves[piece][k]: the waves of function k on either side of the knot.
    std::vector<std::vector<std::vector<Wave>>> waves(2, std::vector<std::vector<Wave>>(functions));
    std::vector<double> offset(functions);
    for (std::size_t k = 0; k < functions; ++k) {
      offset[k] = 4 * u(rng) - 2;
      for (auto& piece : waves)
        for (int i = 0; i < 3; ++i) piece[k].push_back({2 * u(rng) - 1, 1 + 60 * u(rng), 6.3 * u(rng)});
    }
    auto piece = [knot](double r) { return r < knot ? 0 : 1; };
    GridSource source;
    source.functions = functions;
    source.values = [&](double r, std::span<double> out) {
      for (std::size_t k = 0; k < functions; ++k) {
        double f = offset[k];
        for (const Wave& v : waves[piece(r)][k]) f += v.a * std::sin(v.w * r + v.phase);
        out[k] = f;
      }
    };
    source.rate_bounds = [&](double a, double b, std::span<double> out) {
      ASSERT_EQ(piece(a), piece(b)) << "a block straddles the break";
      for (std::size_t k = 0; k < functions; ++k) {
        out[k] = 0.0;
        for (const Wave& v : waves[piece(a)][k]) out[k] += std::abs(v.a) * v.w;
      }
    };
    source.one_block = [&](double a, double b) { return piece(a) == piece(b); };
    const int stride = 5 + trial % 3 * 5, block = trial % 2 ? 100 : 37;
    const GridMaxima all = scan_grid(source, kPoints, GridScan::every_point);
    const GridMaxima pruned = scan_grid(source, kPoints, GridScan::pruned, stride, block);
    EXPECT_EQ(pruned.value, all.value) << trial;
    EXPECT_EQ(pruned.at, all.at) << trial;
    EXPECT_EQ(all.points, kPoints);
    pruned_points += pruned.points, all_points += all.points;
  }
  EXPECT_LT(pruned_points, all_points * 3 / 4);
}
