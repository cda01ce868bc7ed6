// Internals of the torque certificate: outward-rounded interval arithmetic, forward-mode dual
// numbers over it, and Newton-Euler generic over the scalar. Private to the library (and its
// tests, which check each piece on its own).
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace heptaplan {

namespace torque_detail {

// Outward rounding: x - d with d >= ulp(x) rounds (monotonically, to nearest) strictly below x.
inline double down(double x) {
  return x - (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}
inline double up(double x) {
  return x + (std::abs(x) * 0x1p-52 + std::numeric_limits<double>::denorm_min());
}

// A closed interval [lo, hi]; every operation encloses the exact result of its operands.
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
inline double sqr(double x) { return x * x; }
// The intersection; assumes the two overlap (both enclose the same quantity).
inline Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }
// Exact-range sin and cos: the ends, plus +-1 wherever a maximum or minimum lies inside.
Interval sin(Interval x);
Interval cos(Interval x);

// Forward-mode dual number v + d eps (eps^2 = 0): d carries the derivative along r.
template <class T>
struct Dual {
  T v{}, d{};
};
template <class T> Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) { return {a.v + b.v, a.d + b.d}; }
template <class T> Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) { return {a.v - b.v, a.d - b.d}; }
template <class T> Dual<T> operator-(const Dual<T>& a, double b) { return {a.v - b, a.d}; }
template <class T> Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {a.v * b.v, a.v * b.d + a.d * b.v};
}
template <class T> Dual<T> operator*(double a, const Dual<T>& b) { return {a * b.v, a * b.d}; }
template <class T> Dual<T> sqr(const Dual<T>& a) { return {sqr(a.v), 2.0 * (a.v * a.d)}; }
template <class T> Dual<T> sin(const Dual<T>& a) {
  using std::cos, std::sin;
  return {sin(a.v), cos(a.v) * a.d};
}
template <class T> Dual<T> cos(const Dual<T>& a) {
  using std::cos, std::sin;
  return {cos(a.v), -(sin(a.v) * a.d)};
}

// The recursive Newton-Euler of src/dynamics.cpp on any scalar S (double, Interval,
// Dual<Interval>, ...): the same physics, regrouped so that intervals stay narrow.
template <class S>
void newton_euler(const Robot& robot, std::span<const S> q, std::span<const S> qd,
                  std::span<const S> qdd, const Vec2& gravity, std::span<S> tau) {
  using std::cos, std::sin;
  const std::size_t n = robot.links.size();
  struct State {
    S rx, ry;  // p_k - p_{k-1}
    S fx, fy;  // m_k (a_c_k - g)
    S alpha;   // absolute angular acceleration
  };
  constexpr std::size_t stack_links = 16;
  std::array<State, stack_links> fixed;
  std::vector<State> heap(n > stack_links ? n : 0);
  const std::span<State> state = n > stack_links ? std::span<State>(heap) : std::span<State>(fixed).first(n);

  S phi{}, omega{}, alpha{}, ax{}, ay{};  // ax, ay: acceleration of p_{k-1}
  for (std::size_t k = 0; k < n; ++k) {
    const Link& link = robot.links[k];
    phi = phi + q[k];
    omega = omega + qd[k];
    alpha = alpha + qdd[k];
    const S rx = link.length * cos(phi), ry = link.length * sin(phi);
    const S w2 = sqr(omega);
    // Acceleration of p_k relative to p_{k-1}: alpha x r - omega^2 r; the centre of mass
    // moves by the fraction com of it.
    const S ex = (-1.0 * (alpha * ry)) - w2 * rx, ey = alpha * rx - w2 * ry;
    state[k] = {rx, ry, link.mass * ((ax + link.com * ex) - gravity.x()),
                link.mass * ((ay + link.com * ey) - gravity.y()), alpha};
    ax = ax + ex;
    ay = ay + ey;
  }
  // Backward: tau_k = tau_{k+1} + I alpha + (com r) x F_k + r x f_{k+1}.
  S fx{}, fy{}, moment{};
  for (std::size_t k = n; k-- > 0;) {
    const Link& link = robot.links[k];
    const State& s = state[k];
    moment = moment + link.inertia * s.alpha + (s.rx * (link.com * s.fy + fy) - s.ry * (link.com * s.fx + fx));
    fx = fx + s.fx;
    fy = fy + s.fy;
    tau[k] = moment;
  }
}

// For r in [a, b] and m the midpoint (as rounded), at T = duration, gravity included:
// mid[k] encloses tau_k(m), rate[k] dtau_k/dr and value[k] tau_k(r) over all of [a, b].
void enclose_torque(const Robot& robot, const JointPath& path, double duration, double a,
                    double b, std::span<Interval> mid, std::span<Interval> rate,
                    std::span<Interval> value);

}  // namespace torque_detail
}  // namespace heptaplan
