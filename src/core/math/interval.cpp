#include "core/math/interval.hpp"

#include <numbers>

namespace heptaplan::interval {
namespace {

constexpr double pi = std::numbers::pi;

// Whether [lo, hi] contains x0 + 2 pi k for some integer k. Near-misses at the ends are
// harmless: there sin or cos is within (1e-15)^2 of its extreme, far below the widening.
bool contains_periodic(double lo, double hi, double x0) {
  const double k = std::ceil((lo - x0) / (2.0 * pi));
  return x0 + 2.0 * pi * k <= hi;
}

// sin(x + shift) over x in [lo, hi], shift 0 (sin) or pi/2 (cos), from its values a and b at
// the ends: the extremes of sin lie at pi/2 and -pi/2 modulo 2 pi, those of cos at 0 and pi.
Interval periodic(Interval x, double a, double b, double at_max, double at_min) {
  if (!(x.hi - x.lo < 2.0 * pi)) return {-1.0, 1.0};  // also NaN
  double lo = std::min(a, b), hi = std::max(a, b);
  if (contains_periodic(x.lo, x.hi, at_max)) hi = 1.0;
  if (contains_periodic(x.lo, x.hi, at_min)) lo = -1.0;
  // libm's sin and cos are within 1 ulp: widen by two.
  return {std::max(-1.0, down(down(lo))), std::min(1.0, up(up(hi)))};
}

}  // namespace

Interval sin(Interval x) { return periodic(x, std::sin(x.lo), std::sin(x.hi), pi / 2, -pi / 2); }
Interval cos(Interval x) { return periodic(x, std::cos(x.lo), std::cos(x.hi), 0.0, pi); }
SinCos sin_cos(Interval x) {
  const double sl = std::sin(x.lo), cl = std::cos(x.lo), sh = std::sin(x.hi), ch = std::cos(x.hi);
  return {periodic(x, sl, sh, pi / 2, -pi / 2), periodic(x, cl, ch, 0.0, pi)};
}

}  // namespace heptaplan::interval
