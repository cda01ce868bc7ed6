#include "core/certify/torque_certificate.hpp"

#include "core/certify/torque_enclosure.hpp"
#include "core/math/bisection.hpp"
#include "heptaplan/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace heptaplan {
namespace {

using interval::down;
using interval::Interval;
using interval::up;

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
  bool better_than(const Sample& o) const { return violates != o.violates ? violates : ratio > o.ratio; }
};

class Certifier {
 public:
  Certifier(const Robot& robot, const JointPath& path, double duration, double margin)
      : robot_(robot),
        encloser_(robot, path, duration),
        n_(static_cast<std::size_t>(robot.dof())),
        mid_(n_),
        rate_(n_),
        value_(n_) {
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
      const Sample sample{mid_[k].mig() > limit_[k], down(mid_[k].mig() / max_torque), m, b - a, static_cast<int>(k)};
      if (sample.better_than(worst_)) worst_ = sample;
    }
    piece.key = -nearest;
    return piece;
  }

  const Sample& worst() const { return worst_; }

 private:
  static constexpr double kAboveOne = 1.0 + 0x1p-52;
  const Robot& robot_;
  TorqueEncloser encloser_;
  std::size_t n_;
  std::vector<double> limit_;
  std::vector<Interval> mid_, rate_, value_;
  Sample worst_;
};

// |tau_joint(r; T)| by the ordinary inverse dynamics.
double torque_abs(const Trajectory& trajectory, int joint, double r, State& buffer) {
  trajectory.dynamics_at(r, buffer);
  return std::abs(buffer.torque[static_cast<std::size_t>(joint)]);
}

// The first partition: n equal leaves of [0, 1], split at every knot too, so that no leaf
// straddles one (the encloser expands one piece's polynomial). The one piece's are the n leaves.
std::vector<double> knot_edges(const JointPath& path, int n) {
  std::vector<double> edges = uniform_edges(0.0, 1.0, n);
  if (!path.piecewise()) return edges;
  // A knot is where the piece before ends: piece_at puts that r in the piece after.
  for (std::size_t p = 0; p + 1 < path.pieces.size(); ++p)
    if (path.pieces[p].end > 0.0 && path.pieces[p].end < 1.0) edges.push_back(path.pieces[p].end);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

double local_torque_peak(const Robot& robot, const JointPath& path, double duration, int joint, double r0, double h,
                         double* r_at) {
  const Trajectory trajectory(robot, path, duration);
  State buffer;
  double best_r = r0, best = torque_abs(trajectory, joint, r0, buffer);
  auto f = [&](double r) {
    const double v = torque_abs(trajectory, joint, r, buffer);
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

TorqueCertificate certify_torque(const Robot& robot, const JointPath& path, double duration, double margin,
                                 const TorqueCertificateOptions& options) {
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
      best_first_bisection<Piece>(knot_edges(path, options.initial_intervals), limits, examine, settle);
  out.intervals = bisection.examined;
  const bool all_proven = bisection.leaves.front().proven;
  for (const Piece& piece : bisection.leaves) out.worst_upper = std::max(out.worst_upper, piece.upper);

  // Polish the witness to the nearby local peak: a better cutting plane and lower bound.
  const Sample& worst = certifier.worst();
  double r_peak = worst.r;
  if (options.polish_proven || !all_proven)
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
