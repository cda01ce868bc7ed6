// Forward-mode dual numbers v + d eps (eps^2 = 0): carried through a formula, d is the
// derivative of its value along the direction the inputs' d were seeded with.
#pragma once

#include "core/math/sine_cosine.hpp"

#include <cmath>

namespace heptaplan::dual {

// T: double, or a type such as interval::Interval with +, -, *, sin, cos and sqr of its own.
template <class T>
struct Dual {
  T v{}, d{};
};

template <class T>
Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) {
  return {a.v + b.v, a.d + b.d};
}
template <class T>
Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <class T>
Dual<T> operator-(const Dual<T>& a) {
  return {-a.v, -a.d};
}
template <class T>
Dual<T> operator-(const Dual<T>& a, double b) {
  return {a.v - b, a.d};
}
template <class T>
Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {a.v * b.v, a.v * b.d + a.d * b.v};
}
template <class T>
Dual<T> operator*(double a, const Dual<T>& b) {
  return {a * b.v, a * b.d};
}
template <class T>
Dual<T> sin(const Dual<T>& a) {
  using std::cos, std::sin;
  return {sin(a.v), cos(a.v) * a.d};
}
template <class T>
Dual<T> cos(const Dual<T>& a) {
  using std::cos, std::sin;
  return {cos(a.v), -(sin(a.v) * a.d)};
}
// {sin a, cos a}, each as sin and cos above, from one sine_cosine of v.
template <class T>
struct SinCos {
  Dual<T> sin, cos;
};
template <class T>
SinCos<T> sin_cos(const Dual<T>& a) {
  const auto [s, c] = sine_cosine(a.v);
  return {{s, c * a.d}, {c, -(s * a.d)}};
}
// v's own square where T has one (an interval's is tighter than v * v).
template <class T>
Dual<T> sqr(const Dual<T>& a) {
  if constexpr (requires { sqr(a.v); })
    return {sqr(a.v), 2.0 * (a.v * a.d)};
  else
    return {a.v * a.v, 2.0 * (a.v * a.d)};
}

}  // namespace heptaplan::dual
