// Outward-rounded interval arithmetic: every operation encloses the exact result of its
// operands, so a chain of them encloses the exact value of the formula.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace heptaplan::interval {

// Outward rounding: x - d with d >= ulp(x) rounds (monotonically, to nearest) strictly below x.
inline double down(double x) { return x - (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min()); }
inline double up(double x) { return x + (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min()); }

// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0, hi = 0.0;
  Interval() = default;
  explicit Interval(double x) : lo(x), hi(x) {}
  Interval(double l, double h) : lo(l), hi(h) {}
  bool contains(double x) const { return lo <= x && x <= hi; }
  double mag() const { return std::max(std::abs(lo), std::abs(hi)); }  // max |x|
  double mig() const { return lo > 0.0 ? lo : hi < 0.0 ? -hi : 0.0; }  // min |x|
};

inline Interval operator+(Interval a, Interval b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
inline Interval operator-(Interval a, Interval b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
inline Interval operator-(Interval a) { return {-a.hi, -a.lo}; }
inline Interval operator-(Interval a, double b) { return {down(a.lo - b), up(a.hi - b)}; }
inline Interval operator*(Interval a, Interval b) {
  const double p = a.lo * b.lo, q = a.lo * b.hi, r = a.hi * b.lo, s = a.hi * b.hi;
  return {down(std::min({p, q, r, s})), up(std::max({p, q, r, s}))};
}
inline Interval operator*(double a, Interval b) {
  return a >= 0.0 ? Interval{down(a * b.lo), up(a * b.hi)} : Interval{down(a * b.hi), up(a * b.lo)};
}
inline Interval operator/(Interval a, double b) {  // b > 0
  return {down(a.lo / b), up(a.hi / b)};
}
// x^2 without the dependency problem of x * x (which gives [-1, 1] for [-1, 1]).
inline Interval sqr(Interval a) {
  const double l = a.mig(), h = a.mag();
  return {std::max(0.0, down(l * l)), up(h * h)};
}
// The intersection; assumes the two overlap (both enclose the same quantity).
inline Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }
// Exact-range sin and cos: the ends, plus +-1 wherever a maximum or minimum lies inside.
Interval sin(Interval x);
Interval cos(Interval x);
// Both at once, the same bits as sin(x) and cos(x) (tests/test_interval.cpp): Newton-Euler needs
// both of every link's angle, and the ends' libm calls are shared.
struct SinCos {
  Interval sin, cos;
};
SinCos sin_cos(Interval x);

}  // namespace heptaplan::interval
