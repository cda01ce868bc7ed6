#include "retime.hpp"

#include "core/math/polynomial.hpp"
#include "core/model/dynamics.hpp"
#include "core/path/path_search.hpp"
#include "core/timing/motion_peaks.hpp"
#include "core/timing/time_scaling.hpp"
#include "heptaplan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace heptaplan::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kGrid = 500;  // sub-intervals per smooth piece: torque grid (trapezoid), Simpson (Eq. 9)

struct Rate {
  double s, ds, dds;  // path parameter and its first two time derivatives
};

// The path parameter of a segment at local time tau.
Rate rate(Retiming retiming, const TimedSegment& seg, double tau) {
  const double t = seg.duration;
  tau = std::clamp(tau, 0.0, t);
  if (retiming == Retiming::smooth7) {
    const double u = tau / t;
    const double u3 = u * u * u;
    return {u3 * u * (35.0 + u * (-84.0 + u * (70.0 - 20.0 * u))),
            u3 * (140.0 + u * (-420.0 + u * (420.0 - 140.0 * u))) / t,
            u * u * (420.0 + u * (-1680.0 + u * (2100.0 - 840.0 * u))) / (t * t)};
  }
  const double ra = seg.ramp, vp = 1.0 / (t - ra), a = vp / ra;  // s(T) = vp (T - ra) = 1
  if (tau < ra) return {0.5 * a * tau * tau, a * tau, a};
  if (tau < t - ra) return {0.5 * a * ra * ra + vp * (tau - ra), vp, 0.0};
  const double w = t - tau;
  return {1.0 - 0.5 * a * w * w, a * w, -a};
}

// Break points of a segment's pieces, within which its motion is a polynomial in time.
std::vector<double> pieces(Retiming retiming, const TimedSegment& seg) {
  if (retiming == Retiming::smooth7) return {0.0, seg.duration};
  if (2.0 * seg.ramp >= seg.duration) return {0.0, seg.ramp, seg.duration};  // triangle
  return {0.0, seg.ramp, seg.duration - seg.ramp, seg.duration};
}

bool moves(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] != b[k]) return true;
  return false;
}

WaypointTrajectory segments_of(Retiming retiming, const Waypoints& waypoints) {
  WaypointTrajectory out;
  out.retiming = retiming;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    if (moves(waypoints[i - 1], waypoints[i])) out.segments.push_back({waypoints[i - 1], waypoints[i], 0.0, 0.0});
  return out;
}

}  // namespace

double WaypointTrajectory::duration() const {
  double t = 0.0;
  for (const TimedSegment& s : segments) t += s.duration;
  return t;
}

void WaypointTrajectory::state(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const {
  if (segments.empty()) throw std::logic_error("WaypointTrajectory::state: a trajectory without motion has no state");
  std::size_t i = 0;
  while (i + 1 < segments.size() && t >= segments[i].duration) t -= segments[i++].duration;
  const TimedSegment& seg = segments[i];
  const Rate r = rate(retiming, seg, t);
  for (std::size_t k = 0; k < seg.from.size(); ++k) {
    const double d = seg.to[k] - seg.from[k];
    q[k] = seg.from[k] + d * r.s;
    qd[k] = d * r.ds;
    qdd[k] = d * r.dds;
  }
}

WaypointTrajectory trapezoid_retime(const Robot& robot, const Waypoints& waypoints) {
  WaypointTrajectory out = segments_of(Retiming::trapezoid, waypoints);
  const double keep = 1.0 - kLimitMargin;
  for (TimedSegment& seg : out.segments) {
    double v = kInf, a = kInf;  // bounds on s' and s''
    for (std::size_t k = 0; k < seg.from.size(); ++k) {
      const double d = std::abs(seg.to[k] - seg.from[k]);
      if (d == 0.0) continue;
      v = std::min(v, keep * robot.links[k].max_velocity / d);
      a = std::min(a, keep * robot.links[k].max_acceleration / d);
    }
    if (v * v >= a) {  // the triangle's peak speed sqrt(a) stays within v
      seg.ramp = 1.0 / std::sqrt(a);
      seg.duration = 2.0 * seg.ramp;
    } else {
      seg.ramp = v / a;
      seg.duration = 1.0 / v + v / a;
    }
  }
  return out;
}

JointPath smoothstep_path(std::span<const double> from, std::span<const double> to) {
  std::vector<Coefficients> joints;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const double d = to[k] - from[k];
    joints.push_back({from[k], 0.0, 0.0, 0.0, 35.0 * d, -84.0 * d, 70.0 * d, -20.0 * d});
  }
  return JointPath::single(std::move(joints));
}

JointPath straight_path(std::span<const double> from, std::span<const double> to) {
  std::vector<Coefficients> joints;
  for (std::size_t k = 0; k < from.size(); ++k) joints.push_back({from[k], to[k] - from[k], 0, 0, 0, 0, 0, 0});
  return JointPath::single(std::move(joints));
}

SmoothRetime smooth_retime(const Robot& robot, const Waypoints& waypoints) {
  SmoothRetime out;
  out.trajectory = segments_of(Retiming::smooth7, waypoints);
  Options options;  // only the range of T is read: keep it out of the way
  options.duration.range.min = 0.0;
  options.duration.range.max = 1e6;
  for (TimedSegment& seg : out.trajectory.segments) {
    const DurationResult d =
        feasible_durations(robot, duration_profile(robot, smoothstep_path(seg.from, seg.to), options.samples), options);
    if (!d.found) {
      out.why = d.binding.empty() ? "no feasible duration" : d.binding;
      return out;
    }
    seg.duration = d.feasible_min;
  }
  out.found = true;
  return out;
}

Measures measure(const Robot& robot, const WaypointTrajectory& tr) {
  const auto n = static_cast<std::size_t>(robot.dof());
  Measures m;
  m.duration = tr.duration();
  m.velocity.assign(n, 0.0);
  m.acceleration.assign(n, 0.0);
  m.jerk.assign(n, tr.retiming == Retiming::trapezoid && !tr.segments.empty() ? kInf : 0.0);
  m.torque.assign(n, 0.0);
  std::vector<double> eq9(n, 0.0), q(n), qd(n), qdd(n), tau(n);
  for (const TimedSegment& seg : tr.segments) {
    for (std::size_t k = 0; k < n; ++k) m.joint_travel += std::abs(seg.to[k] - seg.from[k]);
    if (tr.retiming == Retiming::smooth7) {  // exact kinematic peaks, torque refined to its local peak
      const DurationProfile p = duration_profile(robot, smoothstep_path(seg.from, seg.to), 101);
      const Peaks peaks = motion_peaks(robot, p, seg.duration);
      for (std::size_t k = 0; k < n; ++k) {
        m.velocity[k] = std::max(m.velocity[k], peaks.velocity[k]);
        m.acceleration[k] = std::max(m.acceleration[k], peaks.acceleration[k]);
        m.jerk[k] = std::max(m.jerk[k], peaks.jerk[k]);
        m.torque[k] = std::max(m.torque[k], peaks.torque[k]);
      }
    }
    // Per polynomial piece: Simpson for Eq. 9 and, for a trapezoid, the torque and kinematic
    // peaks on the grid, each phase with its own (one-sided) acceleration at its ends.
    const std::vector<double> cuts = pieces(tr.retiming, seg);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double h = (cuts[c + 1] - cuts[c]) / kGrid, mid = 0.5 * (cuts[c] + cuts[c + 1]);
      const double a_phase = rate(tr.retiming, seg, mid).dds;
      for (int j = 0; j <= kGrid; ++j) {
        const double t = cuts[c] + j * h;
        const Rate r = rate(tr.retiming, seg, t);
        const double weight = (j == 0 || j == kGrid) ? 1.0 : (j % 2 ? 4.0 : 2.0);
        for (std::size_t k = 0; k < n; ++k) {
          const double d = seg.to[k] - seg.from[k];
          q[k] = seg.from[k] + d * r.s;
          qd[k] = d * r.ds;
          qdd[k] = d * (tr.retiming == Retiming::trapezoid ? a_phase : r.dds);
          const double slope = m.duration * qd[k];  // dtheta/dr with r = t / duration
          eq9[k] += weight * h / 3.0 * std::sqrt(1.0 + slope * slope);
        }
        if (tr.retiming != Retiming::trapezoid) continue;
        inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
        for (std::size_t k = 0; k < n; ++k) {
          m.velocity[k] = std::max(m.velocity[k], std::abs(qd[k]));
          m.acceleration[k] = std::max(m.acceleration[k], std::abs(qdd[k]));
          m.torque[k] = std::max(m.torque[k], std::abs(tau[k]));
        }
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) m.eq9 += m.duration > 0.0 ? eq9[k] / m.duration : 1.0;
  return m;
}

double joint_travel(const JointPath& path) {
  double total = 0.0;
  for (const Coefficients& c : path.joints()) {
    std::vector<double> r = polynomial::real_roots(polynomial::derivative(c), 0.0, 1.0);
    r.insert(r.begin(), 0.0);
    r.push_back(1.0);
    for (std::size_t i = 1; i < r.size(); ++i)
      total += std::abs(polynomial::evaluate(c, r[i]) - polynomial::evaluate(c, r[i - 1]));
  }
  return total;
}

double eq9_length(const JointPath& path) {
  double total = 0.0;
  for (const Coefficients& c : path.joints()) total += travel_distance(c, 2 * kGrid);
  return total;
}

double euclidean_length(const JointPath& path) {
  const int m = 4 * kGrid;  // Simpson sub-intervals
  std::vector<double> d(static_cast<std::size_t>(path.dof()));
  double sum = 0.0;
  for (int i = 0; i <= m; ++i) {
    path.evaluate(static_cast<double>(i) / m, 1, d);
    double norm2 = 0.0;
    for (const double x : d) norm2 += x * x;
    sum += (i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0)) * std::sqrt(norm2);
  }
  return sum / (3.0 * m);
}

double worst_share(std::span<const double> peaks, const Robot& robot, double Link::*limit) {
  double worst = 0.0;
  for (std::size_t k = 0; k < peaks.size(); ++k) worst = std::max(worst, peaks[k] / (robot.links[k].*limit));
  return worst;
}

}  // namespace heptaplan::bench
