// The largest |f_k| over an evenly spaced grid of r in [0, 1], for several functions f_k at
// once, evaluating only the points that a bound on their rate of change does not rule out. The
// scan knows nothing of torque (motion_peaks.cpp hands it the inverse dynamics and the interval
// enclosure of dtau/dr), so tests can give it functions whose rate is known exactly.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace heptaplan {

// The largest |f_k| over the grid and the first r_j that has it.
struct GridMaxima {
  std::vector<double> value, at;
  int points = 0;  // grid points evaluated
};

enum class GridScan {
  pruned,       // points only where the rate bound does not rule them out
  every_point,  // the reference: all of them
};

struct GridSource {
  std::size_t functions = 0;
  // f_k(r) for every k into out (its size is `functions`).
  std::function<void(double r, std::span<double> out)> values;
  // For a <= b in one block: at least max over [a, b] of |df_k/dr|, for every k. Whatever it
  // returns is trusted: a bound too small makes the scan skip points it must not.
  std::function<void(double a, double b, std::span<double> out)> rate_bounds;
  // Whether one rate bound may span [a, b] (false where f is only piecewise smooth and a break
  // lies inside); empty: always.
  std::function<bool(double a, double b)> one_block;
};

// Over the points r_j = j / (points - 1), j = 0 .. points - 1 (points >= 2). GridScan::pruned:
// every stride-th point first; then, per block of `block` points (shortened where one_block
// says so), the rate bound rules out each other point whose |f_k| cannot reach the largest
// value found so far, for every k, from either of its nearest evaluated neighbours. A point is
// ruled out only with a relative margin of 1e-9 (and 1e-12 absolute), far above the rounding
// of one evaluation, so the result is the every-point scan's to the bit.
GridMaxima scan_grid(const GridSource& source, int points, GridScan scan, int stride = 10, int block = 100);

}  // namespace heptaplan
