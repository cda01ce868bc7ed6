#include "core/timing/time_scaling.hpp"

#include "core/certify/torque_certificate.hpp"
#include "core/model/dynamics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace heptaplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// When nothing limits T (a path that does not move), the shortest duration considered.
constexpr double kShortestDuration = 1e-3;
// The certificate proves a little more than the solver asks, so a limit the solver makes bind
// at max_torque (1 - kLimitMargin) can still be proven, with room for rounding.
constexpr double kCertifyMargin = 0.5 * kLimitMargin;
constexpr int kMaxCuttingRounds = 20;
// The least-cost T is found to this relative width of its bracket (or to the last bit).
constexpr double kSlopeTolerance = 1e-13;

// Appends the inertial and gravity torque parts at each r to the rows of `inertial`, `gravity`.
void add_torque_points(const Robot& robot, const JointPath& path, std::span<const double> rs,
                       std::vector<double>& r_out, std::vector<double>& inertial, std::vector<double>& gravity) {
  const auto dof = static_cast<std::size_t>(robot.dof());
  std::vector<double> q(dof), qd(dof), qdd(dof), zero(dof, 0.0);
  const bool has_gravity = robot.gravity.squaredNorm() > 0.0;
  inertial.reserve(inertial.size() + rs.size() * dof);
  gravity.reserve(gravity.size() + rs.size() * dof);
  for (const double r : rs) {
    path.evaluate(r, 0, q);
    path.evaluate(r, 1, qd);
    path.evaluate(r, 2, qdd);
    r_out.push_back(r);
    inertial.resize(inertial.size() + dof);
    gravity.resize(gravity.size() + dof, 0.0);
    inverse_dynamics(robot, q, qd, qdd, Vec2::Zero(), std::span(inertial).last(dof));
    if (has_gravity) inverse_dynamics(robot, q, zero, zero, robot.gravity, std::span(gravity).last(dof));
  }
}

// The torque parts at n evenly spaced points of r.
void torque_parts(const Robot& robot, const JointPath& path, int n, std::vector<double>& r_out,
                  std::vector<double>& inertial, std::vector<double>& gravity) {
  std::vector<double> rs(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) rs[static_cast<std::size_t>(j)] = static_cast<double>(j) / (n - 1);
  add_torque_points(robot, path, rs, r_out, inertial, gravity);
}

// |A u + G| for vectors A, G of `dof` elements.
double torque_norm(const double* a, const double* g, int dof, double u) {
  double s = 0.0;
  for (int k = 0; k < dof; ++k) s += (a[k] * u + g[k]) * (a[k] * u + g[k]);
  return std::sqrt(s);
}

// S(u): the mean over the cost samples of the torque norm at u = 1/T^2.
double torque_term(const DurationProfile& p, double u) {
  const std::size_t n = p.cost_inertial.size() / static_cast<std::size_t>(p.dof);
  double sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t at = j * static_cast<std::size_t>(p.dof);
    sum += torque_norm(&p.cost_inertial[at], &p.cost_gravity[at], p.dof, u);
  }
  return sum / static_cast<double>(n);
}

// The points the torque constraints start from: the dense grid, or the samples without one.
struct TorquePoints {
  const std::vector<double>&r, &inertial, &gravity;
};

TorquePoints torque_points(const DurationProfile& p) {
  if (p.check_r.empty()) return {p.cost_r, p.cost_inertial, p.cost_gravity};
  return {p.check_r, p.check_inertial, p.check_gravity};
}

// The derivative in u = 1/T^2 of Eq. 11's cost a u^(-1/2) + (1 - a) S(u). The cost is convex in
// u: u^(-1/2) is, and S is a mean of norms of the affine functions A_j u + G_j (where one
// vanishes, 0 stands for its subgradient).
double cost_slope(const DurationProfile& p, double u, double a) {
  const std::size_t n = p.cost_inertial.size() / static_cast<std::size_t>(p.dof);
  double sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double* inertial = &p.cost_inertial[j * static_cast<std::size_t>(p.dof)];
    const double* gravity = &p.cost_gravity[j * static_cast<std::size_t>(p.dof)];
    double along = 0.0, squares = 0.0;  // A . (A u + G) and |A u + G|^2
    for (int k = 0; k < p.dof; ++k) {
      const double tau = inertial[k] * u + gravity[k];
      along += inertial[k] * tau;
      squares += tau * tau;
    }
    if (squares > 0.0) sum += along / std::sqrt(squares);
  }
  return -0.5 * a / (u * std::sqrt(u)) + (1.0 - a) * sum / static_cast<double>(n);
}

struct KinematicBound {
  double duration = 0.0;  // the shortest T meeting every kinematic limit
  std::string binding;
};

KinematicBound kinematic_bound(const Robot& robot, const DurationProfile& p) {
  KinematicBound out;
  auto consider = [&](double t, const char* what, int k) {
    t *= 1.0 + kLimitMargin;
    if (t > out.duration) {
      out.duration = t;
      out.binding = std::string(what) + " joint " + std::to_string(k + 1);
    }
  };
  for (int k = 0; k < p.dof; ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(k);
    consider(p.peak_velocity[i] / l.max_velocity, "velocity", k);
    consider(std::sqrt(p.peak_acceleration[i] / l.max_acceleration), "acceleration", k);
    consider(std::cbrt(p.peak_jerk[i] / l.max_jerk), "jerk", k);
  }
  return out;
}

// The interval of u = 1/T^2 where every |A u + G| <= max_torque on the check grid.
struct UInterval {
  double lo = 0.0, hi = kInf;
  std::string binding;  // the constraint that sets hi
  // A torque point that sets hi: its r and joint (0-based; -1 for none).
  double binding_r = 0.0;
  int binding_joint = -1;
  bool empty() const { return !(lo <= hi); }
};

// Over torque parts at points r (row-major [j * dof + k]).
UInterval torque_feasible_u(const Robot& robot, const std::vector<double>& inertial, const std::vector<double>& gravity,
                            const std::vector<double>& r) {
  UInterval u;
  const auto dof = static_cast<std::size_t>(robot.dof());
  std::size_t binding_j = 0, binding_k = 0;
  for (std::size_t j = 0; j < r.size(); ++j) {
    for (std::size_t k = 0; k < dof; ++k) {
      const double a = inertial[j * dof + k], g = gravity[j * dof + k];
      const double limit = robot.links[k].max_torque * (1.0 - kLimitMargin);
      if (a == 0.0) {
        if (std::abs(g) > limit) u.lo = kInf;
        continue;
      }
      double lo = (-limit - g) / a, hi = (limit - g) / a;
      if (a < 0.0) std::swap(lo, hi);
      u.lo = std::max(u.lo, lo);
      if (hi < u.hi) u.hi = hi, binding_j = j, binding_k = k;
    }
  }
  if (!std::isinf(u.hi)) {
    u.binding = "torque joint " + std::to_string(binding_k + 1) + " at r = " + std::to_string(r[binding_j]);
    u.binding_r = r[binding_j], u.binding_joint = static_cast<int>(binding_k);
  }
  return u;
}

// u-interval a, narrowed to b; the binding is whichever sets the upper end.
UInterval intersect(UInterval a, const UInterval& b) {
  a.lo = std::max(a.lo, b.lo);
  if (b.hi < a.hi) a.hi = b.hi, a.binding = b.binding, a.binding_r = b.binding_r, a.binding_joint = b.binding_joint;
  return a;
}

// The interval of T that the kinematic limits, `torque` (an interval of u = 1/T^2) and
// duration_range allow; found false when empty.
DurationResult duration_interval(const KinematicBound& kin, UInterval u, const Options& o) {
  DurationResult out;
  auto cap = [&](double t, const std::string& why) {
    if (t > 0.0 && 1.0 / (t * t) <= u.hi) u.hi = 1.0 / (t * t), u.binding = why;
  };
  cap(kin.duration, kin.binding);
  cap(o.duration.range.min, "duration_range");
  if (std::isinf(u.hi)) cap(kShortestDuration, "nothing (the path does not move)");
  u.lo = std::max(u.lo, 1.0 / (o.duration.range.max * o.duration.range.max));
  if (u.empty()) return out;
  out.found = true;
  out.feasible_min = 1.0 / std::sqrt(u.hi);
  out.feasible_max = 1.0 / std::sqrt(u.lo);
  out.binding = u.binding;
  return out;
}

}  // namespace

DurationProfile duration_profile(const Robot& robot, const JointPath& path, int samples, TorqueChecks checks) {
  DurationProfile p;
  p.dof = robot.dof();
  p.path = path;
  for (int k = 0; k < p.dof; ++k) {
    const std::vector<double> peaks = path.peaks(k, 1, 3);
    p.peak_velocity.push_back(peaks[0]);
    p.peak_acceleration.push_back(peaks[1]);
    p.peak_jerk.push_back(peaks[2]);
  }
  if (checks == TorqueChecks::dense_grid)
    torque_parts(robot, path, kTorqueGrid, p.check_r, p.check_inertial, p.check_gravity);
  torque_parts(robot, path, std::max(2, samples), p.cost_r, p.cost_inertial, p.cost_gravity);
  return p;
}

double duration_cost(const DurationProfile& p, double duration, double a) {
  const double u = 1.0 / (duration * duration);
  return a * duration + (1.0 - a) * torque_term(p, u);
}

double torque_ratio(const Robot& robot, const DurationProfile& p, double duration) {
  const double u = 1.0 / (duration * duration);
  const TorquePoints points = torque_points(p);
  double worst = 0.0;
  for (std::size_t at = 0; at < points.inertial.size(); ++at) {
    const double tau = points.inertial[at] * u + points.gravity[at];
    worst = std::max(worst, std::abs(tau) / robot.links[at % static_cast<std::size_t>(p.dof)].max_torque);
  }
  return worst;
}

// Cutting planes: the interval from the check grid (plus the points added so far) is certified
// for all r at both ends; as |A u + G| is convex in u, that certifies every T in between. A
// violation at an end adds its local torque peak as a constraint, and the interval is redone.
DurationResult feasible_durations(const Robot& robot, const DurationProfile& p, const Options& o,
                                  const Deadline& deadline) {
  auto uncertified = [&] {
    DurationResult none;
    none.binding = deadline.reached() ? "time limit reached before torque was certified"
                                      : "torque could not be certified between grid points";
    return none;
  };
  TorqueCertificateOptions certificate;
  certificate.deadline = &deadline;
  certificate.polish_proven = false;  // only a violation's witness is used
  // Only the verdict, or a violation's witness (polished to its local peak), is used: a coarse
  // first partition, refined where the bound reaches the limit. Where torque is far below it,
  // 4 leaves prove what 16 did (free_space: 10% fewer instructions a plan, five_links and paper
  // case 1 3%); where it binds, the first leaves are split anyway (vertical_plane +0.5%). Every
  // golden output is the same.
  certificate.initial_intervals = 4;
  // Without gravity |tau| = |A| u grows with u: the shortest T (the largest u) proven, so is the longest.
  const bool no_gravity = robot.gravity.squaredNorm() == 0.0;
  const KinematicBound kin = kinematic_bound(robot, p);
  const TorquePoints points = torque_points(p);
  const UInterval grid = torque_feasible_u(robot, points.inertial, points.gravity, points.r);
  std::vector<double> extra_r, extra_inertial, extra_gravity, proven;
  int certificates = 0;
  // The first round runs even after the deadline: a path that certifies quickly still gets a
  // duration, while the certificate itself gives up (undecided) soon after the deadline.
  // The torque interval of the grid and the points added so far.
  auto torque_now = [&] { return intersect(grid, torque_feasible_u(robot, extra_inertial, extra_gravity, extra_r)); };
  for (int round = 0; round < kMaxCuttingRounds && (round == 0 || !deadline.expired()); ++round) {
    const UInterval torque = torque_now();
    DurationResult out = duration_interval(kin, torque, o);
    if (!out.found) return out;
    // Where torque at a sample sets the shortest T, its peak lies between samples but near it:
    // the local peak there is the cut the certificate's first violation would add, found without
    // that certificate (on vertical_plane a third of the torque intervals). Not on the paper's
    // dense grid, whose bits stay fixed.
    if (round == 0 && p.check_r.empty() && torque.binding_joint >= 0 && out.binding == torque.binding) {
      const double spacing = 1.0 / static_cast<double>(std::max<std::size_t>(2, points.r.size()) - 1);
      double peak_r = torque.binding_r;
      local_torque_peak(robot, p.path, out.feasible_min, torque.binding_joint, torque.binding_r, spacing, &peak_r);
      add_torque_points(robot, p.path, std::array{peak_r}, extra_r, extra_inertial, extra_gravity);
      out = duration_interval(kin, torque_now(), o);
      if (!out.found) return out;
    }
    bool certified = true;
    for (const double t : {out.feasible_min, out.feasible_max}) {
      if (t == out.feasible_max && no_gravity && certified) continue;
      // An end that a cut did not move was proven in an earlier round: the same proof again.
      if (std::find(proven.begin(), proven.end(), t) != proven.end()) continue;
      const TorqueCertificate c = certify_torque(robot, p.path, t, kCertifyMargin, certificate);
      ++certificates;
      if (c.verdict == Verdict::proven) {
        proven.push_back(t);
        continue;
      }
      certified = false;
      // Never seen: a limit met exactly to within rounding.
      if (c.verdict == Verdict::undecided) return uncertified();
      add_torque_points(robot, p.path, std::array{c.witness}, extra_r, extra_inertial, extra_gravity);
    }
    if (certified) {
      out.torque_certified = true;
      out.torque_points_added = static_cast<int>(extra_r.size());
      out.torque_certificates = certificates;
      return out;
    }
  }
  return uncertified();
}

double least_duration(const Robot& robot, const JointPath& path, const Options& options, const Deadline& deadline) {
  const DurationProfile profile = duration_profile(robot, path, options.samples, TorqueChecks::samples_only);
  const DurationResult d = feasible_durations(robot, profile, options, deadline);
  return d.found ? d.feasible_min : std::numeric_limits<double>::infinity();
}

double least_duration_at_points(const Robot& robot, const DurationProfile& p, const Options& o) {
  const TorquePoints points = torque_points(p);
  const DurationResult out = duration_interval(kinematic_bound(robot, p),
                                               torque_feasible_u(robot, points.inertial, points.gravity, points.r), o);
  return out.found ? out.feasible_min : std::numeric_limits<double>::infinity();
}

DurationResult exact_duration(const Robot& robot, const DurationProfile& p, const Options& o,
                              const Deadline& deadline) {
  DurationResult out = feasible_durations(robot, p, o, deadline);
  if (!out.found) return out;
  const double a = o.duration.torque_weight;
  // The cost is convex in u = 1/T^2, so its slope in u falls as T grows: the least cost is at the
  // shortest T if the slope there is <= 0, at the longest if it is >= 0 there, else where it is 0.
  auto slope = [&](double t) { return cost_slope(p, 1.0 / (t * t), a); };
  double t1 = out.feasible_min, t2 = out.feasible_max;
  if (slope(t1) <= 0.0) {
    out.duration = t1;
  } else if (slope(t2) >= 0.0) {
    out.duration = t2;
  } else {
    // Bisection on T keeps slope(t1) > 0 > slope(t2), to the last bit or kSlopeTolerance.
    for (double mid = 0.5 * (t1 + t2); t1 < mid && mid < t2 && t2 - t1 > kSlopeTolerance * t2; mid = 0.5 * (t1 + t2))
      (slope(mid) > 0.0 ? t1 : t2) = mid;
    out.duration = duration_cost(p, t1, a) <= duration_cost(p, t2, a) ? t1 : t2;
  }
  out.fitness = 1.0 / duration_cost(p, out.duration, a);
  return out;
}

DurationResult ga_duration(const Robot& robot, const DurationProfile& p, const Options& o, const Deadline& deadline) {
  // Eq. 10 at the samples: T meets the kinematic limits and the torque limits at the samples
  // exactly when T >= the kinematic bound and 1/T^2 lies in the samples' torque interval.
  const double kinematic = kinematic_bound(robot, p).duration;
  const UInterval at_samples = torque_feasible_u(robot, p.cost_inertial, p.cost_gravity, p.cost_r);
  const Fitness fitness = [&](std::span<const double> genes) {
    const double t = genes[0], u = 1.0 / (t * t);
    if (!(t > 0.0) || t < kinematic || u < at_samples.lo || u > at_samples.hi) return 0.0;
    return 1.0 / duration_cost(p, t, o.duration.torque_weight);
  };
  // The exact feasible interval is the yardstick reported beside the GA's answer, and the
  // check on the full torque grid: that check holds exactly where T lies in the interval.
  DurationResult out = feasible_durations(robot, p, o, deadline);
  const Certify certify = [&](std::span<const double> genes) {
    return out.found && genes[0] >= out.feasible_min && genes[0] <= out.feasible_max;
  };
  // A stream of its own, so the duration search does not replay the path search's draws.
  const GaOptions ga{.genetic = o.ga,
                     .generations = o.duration.generations,
                     .genes = o.duration.range,
                     .seed = o.seed ^ 0x9E3779B97F4A7C15ull,
                     .deadline = &deadline};
  out.ga = run_genetic_algorithm(1, ga, fitness, certify);
  out.found = out.ga->best.fitness > 0.0;
  out.duration = out.found ? out.ga->best.genes[0] : 0.0;
  out.fitness = out.ga->best.fitness;
  return out;
}

}  // namespace heptaplan
