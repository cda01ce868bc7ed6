#include "core/certify/torque_certificate.hpp"

#include "core/model/dynamics.hpp"
#include "core/certify/torque_detail.hpp"
#include "core/math/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

namespace heptaplan {
namespace torque_detail {
namespace {

constexpr double pi = std::numbers::pi;

// Whether [lo, hi] contains x0 + 2 pi k for some integer k. Near-misses at the ends are
// harmless: there sin or cos is within (1e-15)^2 of its extreme, far below the widening.
bool contains_periodic(double lo, double hi, double x0) {
  const double k = std::ceil((lo - x0) / (2.0 * pi));
  return x0 + 2.0 * pi * k <= hi;
}

// sin(x + shift) over x in [lo, hi], shift 0 (sin) or pi/2 (cos): the extremes of sin lie at
// pi/2 and -pi/2 modulo 2 pi, those of cos at 0 and pi.
Interval periodic(Interval x, double (*f)(double), double at_max, double at_min) {
  if (!(x.hi - x.lo < 2.0 * pi)) return {-1.0, 1.0};  // also NaN
  const double a = f(x.lo), b = f(x.hi);
  double lo = std::min(a, b), hi = std::max(a, b);
  if (contains_periodic(x.lo, x.hi, at_max)) hi = 1.0;
  if (contains_periodic(x.lo, x.hi, at_min)) lo = -1.0;
  // libm's sin and cos are within 1 ulp: widen by two.
  return {std::max(-1.0, down(down(lo))), std::min(1.0, up(up(hi)))};
}

}  // namespace

Interval sin(Interval x) {
  return periodic(x, [](double v) { return std::sin(v); }, pi / 2, -pi / 2);
}
Interval cos(Interval x) {
  return periodic(x, [](double v) { return std::cos(v); }, 0.0, pi);
}

namespace {

// Encloses the torques of one path at one duration; buffers are allocated once.
class Encloser {
 public:
  Encloser(const Robot& robot, const JointPath& path, double duration)
      : robot_(robot), path_(path), n_(static_cast<std::size_t>(robot.dof())),
        inv_t_(Interval(1.0) / duration), inv_t2_(sqr(inv_t_)),
        q_(n_), qd_(n_), qdd_(n_), dq_(n_), dqd_(n_), dqdd_(n_), dtau_(n_) {
    if (path.dof() != robot.dof())
      throw std::invalid_argument("certify_torque: the path and the robot differ in joints");
    if (!(duration > 0.0) || !std::isfinite(duration))
      throw std::invalid_argument("certify_torque: the duration must be positive and finite");
  }

  // mid: tau(m) for m the midpoint of [a, b]; rate, value: dtau/dr and tau over [a, b].
  void enclose(double a, double b, std::span<Interval> mid, std::span<Interval> rate,
               std::span<Interval> value) {
    const double m = 0.5 * (a + b);
    const std::array<Interval, 8> s = powers(Interval(down(a - m), up(b - m)));
    for (std::size_t k = 0; k < n_; ++k) {
      const std::array<Interval, 8> c = taylor(path_.joints[k], m);
      q_[k] = c[0];
      qd_[k] = c[1] * inv_t_;
      qdd_[k] = (2.0 * c[2]) * inv_t2_;
      std::array<Interval, 4> over;  // theta, theta_r, theta_rr, theta_rrr over [a, b]
      for (int d = 0; d < 4; ++d) over[d] = derivative_over(c, s, d);
      dq_[k] = {over[0], over[1]};
      dqd_[k] = {over[1] * inv_t_, over[2] * inv_t_};
      dqdd_[k] = {over[2] * inv_t2_, over[3] * inv_t2_};
    }
    newton_euler<Interval>(robot_, q_, qd_, qdd_, robot_.gravity, mid);
    newton_euler<Dual<Interval>>(robot_, dq_, dqd_, dqdd_, robot_.gravity, dtau_);
    for (std::size_t k = 0; k < n_; ++k) {
      rate[k] = dtau_[k].d;
      value[k] = dtau_[k].v;
    }
  }

 private:
  // Taylor coefficients of the joint polynomial at m, p^(j)(m) / j!, by repeated Horner
  // steps; m is an exact double, so only the rounding needs enclosing.
  static std::array<Interval, 8> taylor(const Coefficients& coefficients, double m) {
    std::array<Interval, 8> p;
    for (std::size_t i = 0; i < 8; ++i) p[i] = Interval(coefficients[i]);
    for (std::size_t j = 0; j < 7; ++j)
      for (std::size_t i = 7; i-- > j;) p[i] = p[i] + m * p[i + 1];
    return p;
  }

  // s^i over s in [lo, hi], lo <= 0 <= hi, exactly up to rounding: even powers are >= 0.
  static std::array<Interval, 8> powers(Interval s) {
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
  static Interval derivative_over(const std::array<Interval, 8>& c, const std::array<Interval, 8>& s, int d) {
    Interval sum(0.0);
    for (int j = d; j < 8; ++j) {
      double falling = 1.0;  // exact small integer
      for (int i = 0; i < d; ++i) falling *= j - i;
      sum = sum + (falling * c[static_cast<std::size_t>(j)]) * s[static_cast<std::size_t>(j - d)];
    }
    return sum;
  }

  const Robot& robot_;
  const JointPath& path_;
  std::size_t n_;
  Interval inv_t_, inv_t2_;
  std::vector<Interval> q_, qd_, qdd_;
  std::vector<Dual<Interval>> dq_, dqd_, dqdd_, dtau_;
};

}  // namespace

void enclose_torque(const Robot& robot, const JointPath& path, double duration, double a,
                    double b, std::span<Interval> mid, std::span<Interval> rate,
                    std::span<Interval> value) {
  Encloser(robot, path, duration).enclose(a, b, mid, rate, value);
}

}  // namespace torque_detail

namespace {

using torque_detail::down;
using torque_detail::Interval;
using torque_detail::up;

constexpr double inf = std::numeric_limits<double>::infinity();

// A leaf of the bisection: [a, b] and the torque bound certified on it. Its key is minus
// max_k bound_k / limit_k, that ratio raised above 1 unless proven: the nearest to its limit first.
struct Piece : BisectionLeaf {
  double upper;  // max_k bound_k / max_torque_k, rounded up
  bool proven;   // bound_k <= limit_k for every k
};

// A point where the torque was enclosed: the candidate witness.
struct Sample {
  bool violates = false;  // min |tau_k| over the enclosure > limit_k
  double ratio = -1.0;    // min |tau_k| / max_torque_k, rounded down
  double r = 0.0, width = 0.0;
  int joint = 0;
  // Violations first, then the larger ratio.
  bool better_than(const Sample& o) const {
    return violates != o.violates ? violates : ratio > o.ratio;
  }
};

class Certifier {
 public:
  Certifier(const Robot& robot, const JointPath& path, double duration, double margin)
      : robot_(robot), encloser_(robot, path, duration), n_(static_cast<std::size_t>(robot.dof())),
        mid_(n_), rate_(n_), value_(n_) {
    for (const Link& link : robot.links) limit_.push_back(link.max_torque * (1.0 - margin));
  }

  // Bounds |tau| on [a, b] by the mean-value form tau(m) + [tau'] [a - m, b - m], intersected
  // with the plain interval extension, and records tau(m) as a sample.
  Piece evaluate(double a, double b) {
    const double m = 0.5 * (a + b);
    encloser_.enclose(a, b, mid_, rate_, value_);
    const Interval s(down(a - m), up(b - m));
    Piece piece{{a, b}, 0.0, true};
    double nearest = 0.0;  // to its limit: max_k bound_k / limit_k, above 1 unless proven
    for (std::size_t k = 0; k < n_; ++k) {
      const double bound = intersect(mid_[k] + rate_[k] * s, value_[k]).mag();
      const double max_torque = robot_.links[k].max_torque;
      const bool ok = bound <= limit_[k];  // false for NaN
      piece.proven = piece.proven && ok;
      const double ratio = limit_[k] > 0.0 ? bound / limit_[k] : bound > 0.0 ? inf : 0.0;
      nearest = std::max(nearest, std::isnan(ratio) ? inf : ok ? ratio : std::max(ratio, kAboveOne));
      piece.upper = std::max(piece.upper, std::isnan(bound) ? inf : up(bound / max_torque));
      const Sample sample{mid_[k].mig() > limit_[k], down(mid_[k].mig() / max_torque), m, b - a,
                          static_cast<int>(k)};
      if (sample.better_than(worst_)) worst_ = sample;
    }
    piece.key = -nearest;
    return piece;
  }

  const Sample& worst() const { return worst_; }

 private:
  static constexpr double kAboveOne = 1.0 + 0x1p-52;
  const Robot& robot_;
  torque_detail::Encloser encloser_;
  std::size_t n_;
  std::vector<double> limit_;
  std::vector<Interval> mid_, rate_, value_;
  Sample worst_;
};

// |tau_joint(r; T)| by the ordinary inverse dynamics.
double torque_abs(const Robot& robot, const JointPath& path, double duration, int joint, double r,
                  std::vector<double>& buffer) {
  const std::size_t n = static_cast<std::size_t>(robot.dof());
  buffer.resize(4 * n);
  const std::span<double> q(buffer.data(), n), qd(q.data() + n, n), qdd(qd.data() + n, n),
      tau(qdd.data() + n, n);
  path.evaluate(r, 0, q);
  path.evaluate(r, 1, qd);
  path.evaluate(r, 2, qdd);
  for (std::size_t k = 0; k < n; ++k) {
    qd[k] /= duration;
    qdd[k] /= duration * duration;
  }
  inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
  return std::abs(tau[static_cast<std::size_t>(joint)]);
}

}  // namespace

double local_torque_peak(const Robot& robot, const JointPath& path, double duration, int joint,
                         double r0, double h, double* r_at) {
  std::vector<double> buffer;
  double best_r = r0, best = torque_abs(robot, path, duration, joint, r0, buffer);
  auto f = [&](double r) {
    const double v = torque_abs(robot, path, duration, joint, r, buffer);
    if (v > best) best = v, best_r = r;
    return v;
  };
  double lo = std::max(0.0, r0 - h), hi = std::min(1.0, r0 + h);
  f(lo);
  f(hi);
  // Golden-section search: keeps a bracket [lo, hi] with two interior points in ratio g.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    if (f1 >= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  if (r_at) *r_at = best_r;
  return best;
}

TorqueCertificate certify_torque(const Robot& robot, const JointPath& path, double duration,
                                 double margin, const TorqueCertificateOptions& options) {
  TorqueCertificate out;
  if (robot.dof() == 0) {
    out.verdict = Verdict::proven;
    return out;
  }
  Certifier certifier(robot, path, duration, margin);
  auto examine = [&](double a, double b) -> std::optional<Piece> { return certifier.evaluate(a, b); };
  // The weakest leaf bounds every other, so once it is proven all are.
  auto settle = [&](const Piece& weakest) {
    const Sample& worst = certifier.worst();
    const bool tight = weakest.upper - worst.ratio <= options.tolerance;
    if (worst.violates && (std::isinf(options.tolerance) || tight)) return Verdict::violated;
    return weakest.proven && tight ? Verdict::proven : Verdict::undecided;
  };
  // A split examines two leaves: none that would pass max_intervals.
  const BisectionLimits limits{options.max_intervals - 1, options.min_width, options.deadline};
  const Bisection<Piece> bisection =
      best_first_bisection<Piece>(0.0, 1.0, options.initial_intervals, limits, examine, settle);
  out.intervals = bisection.examined;
  const bool all_proven = bisection.leaves.front().proven;
  for (const Piece& piece : bisection.leaves) out.worst_upper = std::max(out.worst_upper, piece.upper);

  // Polish the witness to the nearby local peak: a better cutting plane and lower bound.
  const Sample& worst = certifier.worst();
  double r_peak = worst.r;
  local_torque_peak(robot, path, duration, worst.joint, worst.r, std::max(worst.width, 1e-9), &r_peak);
  if (r_peak != worst.r) certifier.evaluate(r_peak, r_peak);
  const Sample& final = certifier.worst();
  out.worst_sampled = std::max(0.0, final.ratio);
  out.witness = final.r;
  out.joint = final.joint;
  out.verdict = final.violates ? Verdict::violated : all_proven ? Verdict::proven : Verdict::undecided;
  return out;
}

}  // namespace heptaplan
