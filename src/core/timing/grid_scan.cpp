#include "core/timing/grid_scan.hpp"

#include <algorithm>
#include <cmath>

namespace heptaplan {
namespace {

// A point is skipped only this far below the best, relatively and absolutely: values at the
// level of rounding are never skipped.
constexpr double kSlack = 1e-9, kFloor = 1e-12;

class Scanner {
 public:
  Scanner(const GridSource& source, int points)
      : source_(source),
        n_(source.functions),
        points_(points),
        value_(static_cast<std::size_t>(points) * n_, -1.0),
        best_(n_, -1.0),
        rate_(n_),
        out_(n_) {}

  GridMaxima run(GridScan scan, int stride, int block) {
    if (n_ == 0) return {};
    if (scan == GridScan::every_point) {
      for (int j = 0; j < points_; ++j) evaluate(j);
      return maxima();
    }
    for (int j = 0; j < points_; j += stride) evaluate(j);
    if ((points_ - 1) % stride != 0) evaluate(points_ - 1);
    for (int first = 0; first < points_ - 1;) {
      int last = std::min(first + block, points_ - 1);
      while (last > first + 1 && source_.one_block && !source_.one_block(r(first), r(last))) --last;
      scan_block(first, last);
      first = last;
    }
    return maxima();
  }

 private:
  double r(int j) const { return static_cast<double>(j) / (points_ - 1); }

  void evaluate(int j) {
    if (evaluated(j)) return;
    source_.values(r(j), out_);
    ++evaluations_;
    for (std::size_t k = 0; k < n_; ++k) {
      const double v = std::abs(out_[k]);
      value_[static_cast<std::size_t>(j) * n_ + k] = v;
      best_[k] = std::max(best_[k], v);
    }
  }
  bool evaluated(int j) const { return value_[static_cast<std::size_t>(j) * n_] >= 0.0; }
  double value(int j, std::size_t k) const { return value_[static_cast<std::size_t>(j) * n_ + k]; }

  // The points of first .. last, the ends evaluated (a block that begins at a break may begin
  // between the points scanned first).
  void scan_block(int first, int last) {
    evaluate(first);
    evaluate(last);
    if (last - first < 2) return;
    source_.rate_bounds(r(first), r(last), rate_);
    int left = first;   // the nearest evaluated point at or before j
    int right = first;  // ... after j, once sought: the points between are not evaluated
    for (int j = first + 1; j < last; ++j) {
      if (evaluated(j)) {
        left = j;
        continue;
      }
      if (right <= j)
        for (right = j + 1; right < last && !evaluated(right);) ++right;
      if (!skippable(j, left, right)) evaluate(j), left = j;
    }
  }

  // True when no |f_k| at point j can reach its best so far: |f(r_j)| <= |f(r_n)| + |r_j - r_n|
  // max |df/dr| from either neighbour n.
  bool skippable(int j, int left, int right) const {
    const double at = r(j), dl = at - r(left), dr = r(right) - at;
    for (std::size_t k = 0; k < n_; ++k) {
      const double bound = std::min(value(left, k) + rate_[k] * dl, value(right, k) + rate_[k] * dr);
      if (!(bound * (1 + kSlack) < best_[k] * (1 - kSlack) - kFloor)) return false;
    }
    return true;
  }

  // The largest value and the first point that has it, over the points evaluated.
  GridMaxima maxima() const {
    GridMaxima out{std::vector<double>(n_, -1.0), std::vector<double>(n_, 0.0), evaluations_};
    for (int j = 0; j < points_; ++j)
      for (std::size_t k = 0; k < n_; ++k)
        if (const double v = value(j, k); v > out.value[k]) out.value[k] = v, out.at[k] = r(j);
    return out;
  }

  const GridSource& source_;
  std::size_t n_;
  int points_;
  std::vector<double> value_;  // |f_k| at point j, at j * n_ + k; -1 where not evaluated
  std::vector<double> best_;   // the largest |f_k| evaluated so far
  std::vector<double> rate_;   // the current block's bound on |df_k/dr|
  std::vector<double> out_;
  int evaluations_ = 0;
};

}  // namespace

GridMaxima scan_grid(const GridSource& source, int points, GridScan scan, int stride, int block) {
  return Scanner(source, std::max(points, 2)).run(scan, std::max(stride, 1), std::max(block, 1));
}

}  // namespace heptaplan
