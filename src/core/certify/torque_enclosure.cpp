#include "core/certify/torque_enclosure.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace heptaplan {
namespace {

using interval::down;
using interval::Interval;
using interval::up;

// Taylor coefficients of the joint polynomial at m, p^(j)(m) / j!, by repeated Horner steps;
// m is an exact double (or an interval that holds the centre), so only the rounding needs enclosing.
template <class Centre>
std::array<Interval, 8> taylor(const Coefficients& coefficients, Centre m) {
  std::array<Interval, 8> p;
  for (std::size_t i = 0; i < 8; ++i) p[i] = Interval(coefficients[i]);
  for (std::size_t j = 0; j < 7; ++j)
    for (std::size_t i = 7; i-- > j;) p[i] = p[i] + m * p[i + 1];
  return p;
}

// s^i over s in [lo, hi], lo <= 0 <= hi, exactly up to rounding: even powers are >= 0.
std::array<Interval, 8> powers(Interval s) {
  std::array<Interval, 8> out;
  double neg = 1.0, pos = 1.0;  // (-lo)^i and hi^i, rounded up
  out[0] = Interval(1.0);
  for (std::size_t i = 1; i < 8; ++i) {
    neg = up(neg * -s.lo);
    pos = up(pos * s.hi);
    out[i] = i % 2 ? Interval(-neg, pos) : Interval(0.0, std::max(neg, pos));
  }
  return out;
}

// The d-th derivative over m + s: sum_j j!/(j-d)! c_j s^(j-d), in power form (tighter than
// Horner on an interval around 0).
Interval derivative_over(const std::array<Interval, 8>& c, const std::array<Interval, 8>& s, int d) {
  Interval sum(0.0);
  for (int j = d; j < 8; ++j) {
    double falling = 1.0;  // exact small integer
    for (int i = 0; i < d; ++i) falling *= j - i;
    sum = sum + (falling * c[static_cast<std::size_t>(j)]) * s[static_cast<std::size_t>(j - d)];
  }
  return sum;
}

// 1 / x for an interval of positive x.
Interval reciprocal(Interval x) { return {down(1.0 / x.hi), up(1.0 / x.lo)}; }

}  // namespace

TorqueEncloser::TorqueEncloser(const Robot& robot, const JointPath& path, double duration)
    : robot_(robot),
      path_(path),
      n_(static_cast<std::size_t>(robot.dof())),
      inv_t_(Interval(1.0) / duration),
      inv_t2_(sqr(inv_t_)),
      q_(n_),
      qd_(n_),
      qdd_(n_),
      dq_(n_),
      dqd_(n_),
      dqdd_(n_),
      dtau_(n_),
      links_(n_),
      dual_links_(n_),
      in_r_(!path.piecewise()) {
  if (path.dof() != robot.dof()) throw std::invalid_argument("certify_torque: the path and the robot differ in joints");
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("certify_torque: the duration must be positive and finite");
}

void TorqueEncloser::enclose(double a, double b, std::span<Interval> mid, std::span<Interval> rate,
                             std::span<Interval> value) {
  if (in_r_)
    enclose_in_r(a, b);
  else
    enclose_in_piece(a, b);
  newton_euler<Interval>(robot_, q_, qd_, qdd_, robot_.gravity, mid, links_);
  newton_euler<DualInterval>(robot_, dq_, dqd_, dqdd_, robot_.gravity, dtau_, dual_links_);
  for (std::size_t k = 0; k < n_; ++k) {
    rate[k] = dtau_[k].d;
    value[k] = dtau_[k].v;
  }
}

// The paper's path: the rows are polynomials of r itself.
void TorqueEncloser::enclose_in_r(double a, double b) {
  const double m = 0.5 * (a + b);
  const std::array<Interval, 8> s = powers(Interval(down(a - m), up(b - m)));
  for (std::size_t k = 0; k < n_; ++k) {
    const std::array<Interval, 8> c = taylor(path_.joints()[k], m);
    q_[k] = c[0];
    qd_[k] = c[1] * inv_t_;
    qdd_[k] = (2.0 * c[2]) * inv_t2_;
    std::array<Interval, 4> over;  // theta, theta_r, theta_rr, theta_rrr over [a, b]
    for (int d = 0; d < 4; ++d) over[d] = derivative_over(c, s, d);
    dq_[k] = {over[0], over[1]};
    dqd_[k] = {over[1] * inv_t_, over[2] * inv_t_};
    dqdd_[k] = {over[2] * inv_t2_, over[3] * inv_t2_};
  }
}

// One piece's rows in u = (r - begin) / L: the expansion about u(m), an interval as u(m) is
// rounded, in powers of (r - m) / L, and each derivative in u times L^-d for one in r.
void TorqueEncloser::enclose_in_piece(double a, double b) {
  const PathPiece& piece = path_.pieces[path_.piece_at(a)];  // [a, b] lies in it: a knot is an edge
  const double m = 0.5 * (a + b);
  const Interval inv_length = reciprocal(Interval(piece.end) - Interval(piece.begin));
  const std::array<Interval, 4> chain = {Interval(1.0), inv_length, sqr(inv_length), sqr(inv_length) * inv_length};
  const Interval centre = (Interval(m) - piece.begin) * inv_length;
  const std::array<Interval, 8> s = powers(Interval(down(a - m), up(b - m)) * inv_length);
  for (std::size_t k = 0; k < n_; ++k) {
    const std::array<Interval, 8> c = taylor(piece.joints[k], centre);
    q_[k] = c[0];
    qd_[k] = c[1] * chain[1] * inv_t_;
    qdd_[k] = (2.0 * c[2]) * chain[2] * inv_t2_;
    std::array<Interval, 4> over;  // theta, theta_r, theta_rr, theta_rrr over [a, b]
    for (int d = 0; d < 4; ++d) over[d] = derivative_over(c, s, d) * chain[static_cast<std::size_t>(d)];
    dq_[k] = {over[0], over[1]};
    dqd_[k] = {over[1] * inv_t_, over[2] * inv_t_};
    dqdd_[k] = {over[2] * inv_t2_, over[3] * inv_t2_};
  }
}

}  // namespace heptaplan
