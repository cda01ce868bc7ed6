// The two time-parameterisations against checks of their own: positions sampled densely,
// derivatives by finite differences, torque from inverse dynamics at those derivatives.
#include "retime.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/io/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace heptaplan;
using namespace heptaplan::bench;

namespace {

Problem scene(const char* name) {
  return load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml").problem;
}

// A zig-zag through the joint box with a repeated waypoint, long and short segments. Under
// gravity the arm must be able to hold every pose, so there only the midpoint is added.
Waypoints zigzag(const Problem& s) {
  Waypoints w = {s.start};
  if (s.robot.gravity.norm() > 0.0) {
    std::vector<double> mid = s.start;
    for (std::size_t k = 0; k < mid.size(); ++k) mid[k] = 0.5 * (s.start[k] + s.goal[k]) + 0.1;
    return {s.start, mid, mid, s.goal};
  }
  std::vector<double> q = s.start;
  for (std::size_t k = 0; k < q.size(); ++k) q[k] += 0.9 * (k % 2 ? -1.0 : 1.0);
  w.push_back(q);
  w.push_back(q);  // zero length: left out
  for (double& x : q) x += 0.02;
  w.push_back(q);
  w.push_back(s.goal);
  return w;
}

std::vector<double> at(const WaypointTrajectory& tr, double t) {
  const std::size_t n = tr.segments.front().from.size();
  std::vector<double> q(n), qd(n), qdd(n);
  tr.state(t, q, qd, qdd);
  return q;
}

// Largest |finite difference| of order 1..3 per joint over each segment, each segment sampled
// on its own so that differences never straddle two segments.
struct Sampled {
  std::vector<double> velocity, acceleration, jerk, torque;
  std::vector<double> segment_peak_share;  // per segment: the largest share of any limit met
};

Sampled sample(const Robot& robot, const WaypointTrajectory& tr, int steps, bool with_jerk) {
  const auto n = static_cast<std::size_t>(robot.dof());
  Sampled s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), {}};
  double begin = 0.0;
  std::vector<double> qd(n), qdd(n), tau(n);
  for (const TimedSegment& seg : tr.segments) {
    const double h = seg.duration / steps;
    std::vector<std::vector<double>> q;
    for (int i = 0; i <= steps; ++i) q.push_back(at(tr, begin + std::min(i * h, seg.duration * (1 - 1e-15))));
    double share = 0.0;
    for (int i = 1; i + 2 <= steps; ++i) {
      for (std::size_t k = 0; k < n; ++k) {
        const double v = (q[i + 1][k] - q[i - 1][k]) / (2 * h);
        const double a = (q[i + 1][k] - 2 * q[i][k] + q[i - 1][k]) / (h * h);
        const double j = (q[i + 2][k] - 3 * q[i + 1][k] + 3 * q[i][k] - q[i - 1][k]) / (h * h * h);
        qd[k] = v, qdd[k] = a;
        const Link& l = robot.links[k];
        s.velocity[k] = std::max(s.velocity[k], std::abs(v));
        s.acceleration[k] = std::max(s.acceleration[k], std::abs(a));
        if (with_jerk) s.jerk[k] = std::max(s.jerk[k], std::abs(j));
        share = std::max({share, std::abs(v) / l.max_velocity, std::abs(a) / l.max_acceleration,
                          with_jerk ? std::abs(j) / l.max_jerk : 0.0});
      }
      inverse_dynamics(robot, q[i], qd, qdd, robot.gravity, tau);
      for (std::size_t k = 0; k < n; ++k) {
        s.torque[k] = std::max(s.torque[k], std::abs(tau[k]));
        if (with_jerk) share = std::max(share, std::abs(tau[k]) / robot.links[k].max_torque);
      }
    }
    s.segment_peak_share.push_back(share);
    begin += seg.duration;
  }
  return s;
}

void expect_at_rest_at_every_waypoint(const WaypointTrajectory& tr) {
  double t = 0.0;
  for (const TimedSegment& seg : tr.segments) {
    for (const double end : {t, t + seg.duration}) {
      const std::size_t n = seg.from.size();
      std::vector<double> q(n), qd(n), qdd(n);
      tr.state(end, q, qd, qdd);
      for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(qd[k], 0.0, 1e-12);
    }
    // By positions alone: a tiny step from each end moves the joints by o(step).
    const double h = 1e-6 * seg.duration;
    const auto a = at(tr, t), b = at(tr, t + h), c = at(tr, t + seg.duration - h),
               d = at(tr, t + seg.duration * (1 - 1e-15));
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k], seg.from[k], 1e-12);
      EXPECT_NEAR(d[k], seg.to[k], 1e-12);
      EXPECT_LT(std::abs(b[k] - a[k]) / h, 1e-4);
      EXPECT_LT(std::abs(d[k] - c[k]) / h, 1e-4);
    }
    t += seg.duration;
  }
}

void expect_on_straight_lines(const WaypointTrajectory& tr) {
  double t = 0.0;
  for (const TimedSegment& seg : tr.segments) {
    double last = 0.0;
    for (int i = 0; i <= 200; ++i) {
      const auto q = at(tr, t + seg.duration * i / 200.0 * (1 - 1e-15));
      // q = from + lambda (to - from): lambda from the joint that moves most, the others agree.
      std::size_t big = 0;
      for (std::size_t k = 0; k < q.size(); ++k)
        if (std::abs(seg.to[k] - seg.from[k]) > std::abs(seg.to[big] - seg.from[big])) big = k;
      const double lambda = (q[big] - seg.from[big]) / (seg.to[big] - seg.from[big]);
      EXPECT_GE(lambda, last - 1e-12);  // monotone: never backs up
      last = lambda;
      for (std::size_t k = 0; k < q.size(); ++k)
        EXPECT_NEAR(q[k], seg.from[k] + lambda * (seg.to[k] - seg.from[k]), 1e-12);
    }
    t += seg.duration;
  }
}

}  // namespace

TEST(Trapezoid, MeetsVelocityAndAccelerationLimitsAndOneOfThemBindsOnEverySegment) {
  const Problem s = scene("paper_case_1");
  const WaypointTrajectory tr = trapezoid_retime(s.robot, zigzag(s));
  ASSERT_EQ(tr.segments.size(), 3u);  // the repeated waypoint is left out
  const Sampled f = sample(s.robot, tr, 20000, false);
  for (std::size_t k = 0; k < f.velocity.size(); ++k) {
    EXPECT_LE(f.velocity[k], s.robot.links[k].max_velocity * (1 + 1e-7)) << k;
    EXPECT_LE(f.acceleration[k], s.robot.links[k].max_acceleration * (1 + 1e-5)) << k;
  }
  // Least time along the line: the bound on s' or s'' is met, so some limit binds.
  for (const double share : f.segment_peak_share) EXPECT_GT(share, 0.999);
  expect_at_rest_at_every_waypoint(tr);
  expect_on_straight_lines(tr);
}

TEST(Trapezoid, NeverFasterThanEachJointAloneAtItsLimits) {
  const Problem s = scene("five_links");
  const WaypointTrajectory tr = trapezoid_retime(s.robot, zigzag(s));
  for (const TimedSegment& seg : tr.segments) {
    for (std::size_t k = 0; k < seg.from.size(); ++k) {
      // One joint, rest to rest over d at v and a: sqrt(4 d / a) as a triangle, else d/v + v/a.
      const double d = std::abs(seg.to[k] - seg.from[k]), v = s.robot.links[k].max_velocity,
                   a = s.robot.links[k].max_acceleration;
      const double alone = d * a <= v * v ? 2.0 * std::sqrt(d / a) : d / v + v / a;
      EXPECT_GE(seg.duration, alone * (1 - 1e-12));
    }
  }
}

TEST(Trapezoid, JerkIsUnboundedAndTheMeasuresMatchSampling) {
  const Problem s = scene("vertical_plane");
  const WaypointTrajectory tr = trapezoid_retime(s.robot, zigzag(s));
  const Measures m = measure(s.robot, tr);
  const Sampled f = sample(s.robot, tr, 20000, false);
  for (std::size_t k = 0; k < m.jerk.size(); ++k) {
    EXPECT_TRUE(std::isinf(m.jerk[k]));
    // A triangle's peak falls between samples: within a * h of it.
    EXPECT_NEAR(m.velocity[k], f.velocity[k], 1e-4 * s.robot.links[k].max_velocity);
    EXPECT_NEAR(m.acceleration[k], f.acceleration[k], 1e-3 * s.robot.links[k].max_acceleration);
    EXPECT_NEAR(m.torque[k], f.torque[k], 1e-2 * m.torque[k]);  // a grid against a grid
  }
  EXPECT_DOUBLE_EQ(m.duration, tr.duration());
}

TEST(Smooth7, MeetsVelocityAccelerationJerkAndTorqueLimitsAndOneBindsOnEverySegment) {
  for (const char* name : {"paper_case_1", "vertical_plane", "five_links"}) {
    const Problem s = scene(name);
    const SmoothRetime r = smooth_retime(s.robot, zigzag(s));
    ASSERT_TRUE(r.found) << name << ": " << r.why;
    const Sampled f = sample(s.robot, r.trajectory, 4000, true);
    for (std::size_t k = 0; k < f.velocity.size(); ++k) {
      const Link& l = s.robot.links[k];
      EXPECT_LE(f.velocity[k], l.max_velocity * (1 + 1e-6)) << name << k;
      EXPECT_LE(f.acceleration[k], l.max_acceleration * (1 + 1e-5)) << name << k;
      EXPECT_LE(f.jerk[k], l.max_jerk * (1 + 1e-3)) << name << k;
      EXPECT_LE(f.torque[k], l.max_torque * (1 + 1e-5)) << name << k;
    }
    for (const double share : f.segment_peak_share) EXPECT_GT(share, 0.995) << name;  // least duration
    expect_at_rest_at_every_waypoint(r.trajectory);
    expect_on_straight_lines(r.trajectory);
  }
}

TEST(Smooth7, TorqueBindsUnderGravity) {
  // vertical_plane: a lift against gravity whose duration torque sets. 1% faster, the sampled
  // torque exceeds a limit; at the computed duration it does not (the test above).
  const Problem s = scene("vertical_plane");
  const SmoothRetime r = smooth_retime(s.robot, {s.start, s.goal});
  ASSERT_TRUE(r.found);
  WaypointTrajectory faster = r.trajectory;
  faster.segments[0].duration *= 0.99;
  const Sampled f = sample(s.robot, faster, 4000, true);
  bool over = false;
  for (std::size_t k = 0; k < f.torque.size(); ++k) over |= f.torque[k] > s.robot.links[k].max_torque;
  EXPECT_TRUE(over);
  const Sampled g = sample(s.robot, r.trajectory, 4000, true);
  for (std::size_t k = 0; k < g.torque.size(); ++k) EXPECT_LE(g.torque[k], s.robot.links[k].max_torque * (1 + 1e-6));
}

TEST(Smooth7, SegmentIsASeventhDegreeRestToRestPathWithZeroJerkAtItsEnds) {
  const std::vector<double> from = {0.3, 1.2, -0.4}, to = {2.1, 0.6, 0.5};
  const JointPath p = smoothstep_path(from, to);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(p.value(k, 0.0), from[k]);
    EXPECT_NEAR(p.value(k, 1.0), to[k], 1e-13);
    for (int d = 1; d <= 3; ++d) {  // the terms are ~ 10^3: zero to rounding
      EXPECT_NEAR(p.value(k, 0.0, d), 0.0, 1e-10);
      EXPECT_NEAR(p.value(k, 1.0, d), 0.0, 1e-10);
    }
    EXPECT_GT(std::abs(p.value(k, 0.5, 1)), 2.0 * std::abs(to[k] - from[k]));  // it does move: 35/16 (to - from)
    // Symmetric about r = 1/2 and monotone: theta(r) + theta(1 - r) = from + to.
    for (double r = 0.0; r <= 1.0; r += 0.125) EXPECT_NEAR(p.value(k, r) + p.value(k, 1 - r), from[k] + to[k], 1e-13);
  }
}

TEST(Measures, JointTravelAndEq9AgreeWithDenseSampling) {
  const Problem s = scene("paper_case_1");
  const SmoothRetime r = smooth_retime(s.robot, {s.start, s.goal});
  ASSERT_TRUE(r.found);
  const Measures m = measure(s.robot, r.trajectory);
  const JointPath p = smoothstep_path(s.start, s.goal);
  // One segment: r = t / T, so the trajectory's Eq. 9 is the path's.
  EXPECT_NEAR(m.eq9, eq9_length(p), 1e-9);
  double travel = 0.0;
  for (std::size_t k = 0; k < s.start.size(); ++k) travel += std::abs(s.goal[k] - s.start[k]);
  EXPECT_NEAR(m.joint_travel, travel, 1e-12);
  EXPECT_NEAR(joint_travel(p), travel, 1e-12);

  // A path that overshoots and comes back: travel by sampling, Eq. 9 and arc length by the trapezoidal rule.
  JointPath wavy = JointPath::from_genes(s.start, s.goal, std::vector<double>{40, -30, -25, 10, 60, 5});
  double sampled = 0.0, eq9 = 0.0, arc = 0.0;
  const int n = 200000;
  std::vector<double> a(3), b(3);
  wavy.evaluate(0.0, 0, a);
  for (int i = 1; i <= n; ++i) {
    wavy.evaluate(static_cast<double>(i) / n, 0, b);
    double step2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      sampled += std::abs(b[k] - a[k]);
      eq9 += std::hypot(1.0 / n, b[k] - a[k]);
      step2 += (b[k] - a[k]) * (b[k] - a[k]);
    }
    arc += std::sqrt(step2);
    a = b;
  }
  EXPECT_NEAR(joint_travel(wavy), sampled, 1e-7 * sampled);
  EXPECT_GT(joint_travel(wavy), travel + 0.5);
  EXPECT_NEAR(eq9_length(wavy), eq9, 1e-6 * eq9);
  EXPECT_NEAR(euclidean_length(wavy), arc, 1e-6 * arc);
}
