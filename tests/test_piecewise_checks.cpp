// The core's certificates and checks on piecewise paths: the torque certificate's verdict and
// bound against dense Newton-Euler sampling (and a violation only inside the second piece), the
// collision certificate at a knot, the exact joint-range check inside a short middle piece,
// Eq. 9's travel distance per piece against a fine quadrature (and the paper's bits on one piece),
// verify() on a piecewise trajectory and a broken knot, and the exact duration end to end.
#include "core/certify/certificate.hpp"
#include "core/certify/torque_certificate.hpp"
#include "core/model/dynamics.hpp"
#include "core/path/path_search.hpp"
#include "core/pieces/hermite_path.hpp"
#include "core/timing/motion_peaks.hpp"
#include "core/timing/time_scaling.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/trajectory.hpp"
#include "heptaplan/verify.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr int kDense = 100'001;

Robot arm(int dof, Vec2 gravity = Vec2(0, -9.81)) {
  Robot r;
  r.gravity = gravity;
  for (int k = 0; k < dof; ++k)
    r.links.push_back(Link{.length = 0.3,
                           .mass = 2.0,
                           .max_velocity = 3.0,
                           .max_acceleration = 10.0,
                           .max_jerk = 100.0,
                           .max_torque = 30.0,
                           .inertia = 2.0 * 0.09 / 12,
                           .joint_min = -10.0,
                           .joint_max = 10.0});
  return r;
}

// A random C3 chain of `pieces` pieces from `start` to `goal`, at rest at both ends.
JointPath random_chain(std::mt19937_64& rng, int pieces, const std::vector<double>& start,
                       const std::vector<double>& goal, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), gap(0.3, 1.0);
  std::vector<double> r{0.0};
  for (int i = 0; i < pieces; ++i) r.push_back(r.back() + gap(rng));
  for (double& x : r) x /= r.back();
  r.back() = 1.0;
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < r.size(); ++i) {
    Knot k{r[i], {}};
    const bool first = i == 0, last = i + 1 == r.size();
    for (std::size_t j = 0; j < start.size(); ++j) {
      const double angle = first ? start[j] : last ? goal[j] : start[j] + r[i] * (goal[j] - start[j]) + 0.5 * u(rng);
      const bool end = first || last;
      k.joints.push_back(
          {angle, end ? 0.0 : scale * 3 * u(rng), end ? 0.0 : scale * 20 * u(rng), scale * 100 * u(rng)});
    }
    knots.push_back(k);
  }
  return hermite_path(knots);
}

// |tau_k(r)| / max_torque_k by the ordinary inverse dynamics, at most over kDense points.
struct Dense {
  double ratio = 0.0, r = 0.0;
  std::vector<double> peak;  // per joint, N m
};
Dense dense_torque(const Robot& robot, const JointPath& path, double t, double lo = 0.0, double hi = 1.0) {
  const Trajectory trajectory(robot, path, t);
  State s;
  Dense out;
  out.peak.assign(robot.links.size(), 0.0);
  for (int i = 0; i < kDense; ++i) {
    const double r = lo + (hi - lo) * i / (kDense - 1);
    trajectory.dynamics_at(r, s);
    for (std::size_t k = 0; k < robot.links.size(); ++k) {
      out.peak[k] = std::max(out.peak[k], std::abs(s.torque[k]));
      const double ratio = std::abs(s.torque[k]) / robot.links[k].max_torque;
      if (ratio > out.ratio) out.ratio = ratio, out.r = r;
    }
  }
  return out;
}

double torque_at(const Robot& robot, const JointPath& path, double t, double r, int joint) {
  State s;
  Trajectory(robot, path, t).dynamics_at(r, s);
  return s.torque[static_cast<std::size_t>(joint)];
}

}  // namespace

// --- torque certificate

TEST(PiecewiseTorque, BoundAndVerdictAgreeWithDenseSampling) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    const Robot robot = arm(3, trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_chain(rng, 2 + trial % 3, {0.5, 1.0, -0.5}, {1.5, -0.5, 0.5});
    ASSERT_EQ(path_defect(path, 3), "");
    const double t = 1.5;
    const Dense dense = dense_torque(robot, path, t);
    TorqueCertificateOptions tight;
    tight.tolerance = 1e-6;
    const TorqueCertificate c = certify_torque(robot, path, t, 0.0, tight);
    // A bound of the true maximum, which dense sampling approaches from below.
    EXPECT_GE(c.worst_upper, dense.ratio) << trial;
    EXPECT_LE(c.worst_upper, dense.ratio + 1e-5) << trial;
    EXPECT_LE(c.worst_sampled, c.worst_upper) << trial;
    // Limits 1% above and below each joint's sampled peak: proven, then violated at a real point.
    Robot above = robot, below = robot;
    for (std::size_t k = 0; k < 3; ++k) above.links[k].max_torque = 1.01 * dense.peak[k];
    EXPECT_EQ(certify_torque(above, path, t, 0.0).verdict, Verdict::proven) << trial;
    for (std::size_t k = 0; k < 3; ++k) below.links[k].max_torque = 0.99 * dense.peak[k];
    const TorqueCertificate v = certify_torque(below, path, t, 0.0);
    ASSERT_EQ(v.verdict, Verdict::violated) << trial;
    EXPECT_GT(std::abs(torque_at(below, path, t, v.witness, v.joint)),
              below.links[static_cast<std::size_t>(v.joint)].max_torque)
        << trial;
  }
}

// Three pieces, the short middle one moving joint 1 four times as fast on average as its knots:
// a torque limit above the outer pieces' peaks but below the middle one's is found violated, at
// a point inside the middle piece; one above the middle piece's peak is proven.
TEST(PiecewiseTorque, AViolationOnlyInsideTheSecondPieceIsFound) {
  const std::vector<Knot> knots{
      {0.0, {{0.0, 0, 0, 0}, {0.0, 0, 0, 0}}},
      {0.4, {{0.2, 0.5, 0, 0}, {0.1, 0.2, 0, 0}}},
      {0.6, {{0.6, 0.5, 0, 0}, {0.2, 0.2, 0, 0}}},
      {1.0, {{1.0, 0, 0, 0}, {0.3, 0, 0, 0}}},
  };
  const JointPath path = hermite_path(knots);
  ASSERT_EQ(path_defect(path, 2), "");
  const Robot robot = arm(2, Vec2::Zero());
  const double t = 1.0;
  const double outer =
      std::max(dense_torque(robot, path, t, 0.0, 0.4).peak[0], dense_torque(robot, path, t, 0.6, 1.0).peak[0]);
  const double middle = dense_torque(robot, path, t, 0.4, 0.6).peak[0];
  ASSERT_GT(middle, 1.2 * outer);
  Robot limited = robot;
  limited.links[0].max_torque = 0.5 * (outer + middle);
  limited.links[1].max_torque = 1e3;
  const TorqueCertificate c = certify_torque(limited, path, t, 0.0);
  ASSERT_EQ(c.verdict, Verdict::violated);
  EXPECT_EQ(c.joint, 0);
  EXPECT_EQ(path.piece_at(c.witness), 1u) << c.witness;
  EXPECT_GT(std::abs(torque_at(limited, path, t, c.witness, 0)), limited.links[0].max_torque);
  limited.links[0].max_torque = 1.001 * middle;
  EXPECT_EQ(certify_torque(limited, path, t, 0.0).verdict, Verdict::proven);
}

// A short piece that lies inside one leaf of the first uniform partition ([0.25, 0.3125]) and
// moves fast: its torque peak is seen only if that leaf is split at its knots (the polynomial of
// the piece before, carried across the knot, is slow there).
TEST(PiecewiseTorque, APieceInsideOneFirstLeafIsSeen) {
  const std::vector<Knot> knots{
      {0.0, {{0.0, 0, 0, 0}}}, {0.26, {{0.1, 0.5, 0, 0}}}, {0.3, {{0.4, 0.5, 0, 0}}}, {1.0, {{0.5, 0, 0, 0}}}};
  const JointPath path = hermite_path(knots);
  Robot robot = arm(1, Vec2::Zero());
  const Dense dense = dense_torque(robot, path, 1.0);
  ASSERT_EQ(path.piece_at(dense.r), 1u);
  robot.links[0].max_torque = 0.9 * dense.peak[0];
  const TorqueCertificate c = certify_torque(robot, path, 1.0, 0.0);
  ASSERT_EQ(c.verdict, Verdict::violated);
  EXPECT_EQ(path.piece_at(c.witness), 1u);
  robot.links[0].max_torque = 1.001 * dense.peak[0];
  EXPECT_EQ(certify_torque(robot, path, 1.0, 0.0).verdict, Verdict::proven);
}

// A knot at a uniform edge of the first partition, and one just beside it: the certificate
// agrees with sampling either way (leaves never straddle a knot).
TEST(PiecewiseTorque, KnotsOnAndBesideTheFirstPartitionsEdges) {
  for (const double knot : {0.25, 0.25 + 1e-9, 0.5 - 1e-12}) {
    const std::vector<Knot> knots{{0.0, {{0.0, 0, 0, 0}}}, {knot, {{0.4, 2.0, -5.0, 30.0}}}, {1.0, {{1.0, 0, 0, 0}}}};
    const JointPath path = hermite_path(knots);
    const Robot robot = arm(1);
    const Dense dense = dense_torque(robot, path, 1.0);
    TorqueCertificateOptions tight;
    tight.tolerance = 1e-6;
    const TorqueCertificate c = certify_torque(robot, path, 1.0, 0.0, tight);
    EXPECT_GE(c.worst_upper, dense.ratio) << knot;
    EXPECT_LE(c.worst_upper, dense.ratio + 1e-5) << knot;
  }
}

// --- collision certificate

// Two links that reach, at the knot r = 0.4, the pose the obstacle is put at: the contact there
// is found; the same obstacle moved away is proven clear, with a bound below the sampled minimum.
// The grid scan's runs of points never straddle a knot, wherever the knots fall (here also on
// grid points): the maxima and their first points are those of all 1001.
TEST(PiecewiseTorque, TheGridScanFindsTheWholeGridsMaxima) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 12; ++trial) {
    const Robot robot = arm(3, trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    JointPath path = random_chain(rng, 2 + trial % 3, {0.5, 1.0, -0.5}, {1.5, -0.5, 0.5});
    if (trial % 4 == 3) {  // the same chain with its knots moved onto grid points
      for (std::size_t i = 1; i < path.pieces.size(); ++i)
        path.pieces[i].begin = path.pieces[i - 1].end = std::round(path.pieces[i].begin * 1000) / 1000;
    }
    for (const double t : {2.0, 6.0}) {
      const GridMaxima scan = torque_grid_maxima(robot, path, t);
      const GridMaxima all = torque_grid_maxima(robot, path, t, GridScan::every_point);
      EXPECT_EQ(scan.value, all.value) << trial << " T " << t;
      EXPECT_EQ(scan.at, all.at) << trial << " T " << t;
      EXPECT_LT(scan.points, all.points / 2) << trial << " T " << t;
    }
  }
}

TEST(PiecewiseCollision, ContactAtAKnotIsFoundAndAClearPathProven) {
  Robot robot = arm(2);
  for (Link& l : robot.links) l.radius = 0.01;
  const std::vector<Knot> knots{
      {0.0, {{0.0, 0, 0, 0}, {0.0, 0, 0, 0}}},
      {0.4, {{1.0, 2.0, 1.0, -3.0}, {0.8, 1.0, -2.0, 5.0}}},
      {1.0, {{2.0, 0, 0, 0}, {1.2, 0, 0, 0}}},
  };
  const JointPath path = hermite_path(knots);
  const std::vector<Vec2> at_knot = joint_positions(robot, std::vector<double>{1.0, 0.8});
  const Vec2 tip = at_knot.back(), out = (tip - at_knot[1]).normalized();
  World touching;
  touching.circles.push_back({tip + 0.02 * out, 0.015});  // 0.005 into the capsule at r = 0.4
  const Certificate hit = certify_path(robot, touching, path);
  ASSERT_EQ(hit.verdict, Verdict::violated);
  EXPECT_NEAR(hit.witness, 0.4, 0.05);
  std::vector<double> q(2);
  path.evaluate(hit.witness, 0, q);
  EXPECT_LE(arm_clearance(robot, touching, q), 0.0);

  World clear;
  clear.circles.push_back({tip + 0.06 * out, 0.015});
  double sampled = INFINITY;
  for (int i = 0; i < kDense; ++i) {
    path.evaluate(static_cast<double>(i) / (kDense - 1), 0, q);
    sampled = std::min(sampled, arm_clearance(robot, clear, q));
  }
  ASSERT_GT(sampled, 0.0);
  ASSERT_LT(sampled, 0.05);  // the knot's pose passes close
  const Certificate proof = certify_path(robot, clear, path);
  EXPECT_EQ(proof.verdict, Verdict::proven);
  EXPECT_LE(proof.clearance_lower, sampled);
  EXPECT_GE(proof.clearance_lower, sampled - 1e-5);
}

// --- joint ranges

// A middle piece 0.005 long whose knots' velocities swing joint 1 up and back: it rises above
// joint_max only between two of the search's 101 samples. The exact checks catch it there.
TEST(PiecewiseRanges, AnExcursionInsideAShortMiddlePieceIsCaught) {
  const std::vector<Knot> knots{
      {0.0, {{0.0, 0, 0, 0}}},
      {0.3, {{1.0, 4.0, 0, 0}}},
      {0.305, {{1.0, -4.0, 0, 0}}},
      {1.0, {{0.5, 0, 0, 0}}},
  };
  const JointPath path = hermite_path(knots);
  ASSERT_EQ(path_defect(path, 1), "");
  const double limit = 1.002;
  double sampled = -INFINITY;  // at the search's samples
  for (int i = 0; i <= 100; ++i) sampled = std::max(sampled, path.value(0, i / 100.0));
  ASSERT_LT(sampled, limit);
  double outside = -INFINITY, inside = -INFINITY;  // densely, outside and inside the middle piece
  for (int i = 0; i < kDense; ++i) {
    const double r = static_cast<double>(i) / (kDense - 1), q = path.value(0, r);
    double& side = r > 0.3 && r < 0.305 ? inside : outside;
    side = std::max(side, q);
  }
  ASSERT_LT(outside, limit);
  ASSERT_GT(inside, limit);
  EXPECT_NEAR(path.range(0).second, inside, 1e-6);
  Problem problem;
  problem.robot = arm(1);
  problem.robot.links[0].joint_max = limit;
  problem.start = {0.0};
  problem.goal = {0.5};
  EXPECT_FALSE(within_joint_limits(problem.robot, path));
  const CandidateCheck check = certify_candidate(problem, Options{}, path);
  EXPECT_FALSE(check.certified);
  EXPECT_GT(check.witness, 0.3);
  EXPECT_LT(check.witness, 0.305);
  // Within range once joint_max clears the excursion.
  problem.robot.links[0].joint_max = inside + 1e-3;
  EXPECT_TRUE(within_joint_limits(problem.robot, path));
  EXPECT_TRUE(certify_candidate(problem, Options{}, path).certified);
}

// --- Eq. 9

namespace {

// The paper's Simpson's rule as it was written for one polynomial of r (the pinned bits).
double paper_travel_distance(const Coefficients& c, int intervals) {
  const int m = intervals + intervals % 2;
  const double h = 1.0 / m;
  auto integrand = [&](double r) {
    double d = 0.0;
    for (int i = 7; i >= 1; --i) d = d * r + i * c[static_cast<std::size_t>(i)];
    return std::sqrt(1.0 + d * d);
  };
  double sum = integrand(0.0) + integrand(1.0);
  for (int i = 1; i < m; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(i * h);
  return sum * h / 3.0;
}

// The trapezoid rule on n points of r, by value(): independent of the pieces' Simpson rule.
double trapezoid_travel(const JointPath& path, int joint, int n) {
  double sum = 0.0, previous = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = path.value(joint, static_cast<double>(i) / (n - 1), 1), f = std::sqrt(1.0 + d * d);
    if (i > 0) sum += 0.5 * (previous + f);
    previous = f;
  }
  return sum / (n - 1);
}

}  // namespace

TEST(PiecewiseTravel, AgreesWithAFineTrapezoidRule) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    const JointPath path = random_chain(rng, 2 + trial, {0.2, 1.0}, {1.0, 0.0}, 0.3);
    for (int k = 0; k < 2; ++k) {
      const double simpson = travel_distance(path, k, 4000);
      EXPECT_NEAR(simpson, trapezoid_travel(path, k, 1'000'001), 1e-9) << trial << " joint " << k;
    }
  }
}

TEST(PiecewiseTravel, OnePieceIsThePapersBits) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> gene(-60.0, 60.0), angle(0.5, 5.5);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<double> start{angle(rng), angle(rng)}, goal{angle(rng), angle(rng)};
    const std::vector<double> genes{gene(rng), gene(rng), gene(rng), gene(rng)};
    const JointPath path = JointPath::from_genes(start, goal, genes);
    for (int k = 0; k < 2; ++k)
      for (int n : {2, 100, 101, 1000}) {
        const double paper = paper_travel_distance(path.joints()[static_cast<std::size_t>(k)], n);
        EXPECT_EQ(travel_distance(path.joints()[static_cast<std::size_t>(k)], n), paper);
        EXPECT_EQ(travel_distance(path, k, n), paper);
      }
  }
}

// A piece's share: a two-piece chain whose halves are the same polynomial of r as a one-piece
// path is integrated to the same value (to the Simpson error of their grids).
TEST(PiecewiseTravel, SplittingAPolynomialAtAKnotKeepsItsLength) {
  const JointPath one =
      JointPath::from_genes(std::vector<double>{0.5}, std::vector<double>{2.0}, std::vector<double>{3.0, -2.0});
  const std::vector<Knot> knots = knots_of(one);
  std::vector<Knot> split{knots.front()};
  Knot middle{0.4, {{one.value(0, 0.4), one.value(0, 0.4, 1), one.value(0, 0.4, 2), one.value(0, 0.4, 3)}}};
  split.push_back(middle);
  split.push_back(knots.back());
  const JointPath two = hermite_path(split);
  EXPECT_NEAR(travel_distance(two, 0, 1000), travel_distance(one, 0, 1000), 1e-10);
}

// --- the duration and verify()

namespace {

struct Planned {
  Problem problem;
  Result result;
};

// A piecewise path through three via points for a 3-link arm in a vertical plane, timed by the
// exact duration solver as plan() does, recorded as a Result.
Planned piecewise_plan() {
  Planned p;
  p.problem.robot = arm(3);
  p.problem.start = {0.5, 1.0, -0.5};
  p.problem.goal = {1.5, -0.5, 0.5};
  p.problem.world.circles.push_back({Vec2(2.0, 2.0), 0.2});  // far out of reach: the certificates run
  std::mt19937_64 rng(21);
  const JointPath path = random_chain(rng, 3, p.problem.start, p.problem.goal);
  Options& o = p.result.options;
  const DurationProfile profile = duration_profile(p.problem.robot, path, o.samples, TorqueChecks::samples_only);
  const DurationResult d = exact_duration(p.problem.robot, profile, o, Deadline{});
  EXPECT_TRUE(d.found);
  EXPECT_TRUE(d.torque_certified);
  double total = 0.0;
  for (int k = 0; k < 3; ++k) total += travel_distance(path, k, simpson_intervals(o.samples));
  p.result.status = Status::success;
  p.result.trajectory.emplace(p.problem.robot, path, d.duration);
  p.result.path.fitness = 1.0 / total;
  p.result.duration.fitness = d.fitness;
  return p;
}

}  // namespace

TEST(PiecewiseDuration, ExactDurationMeetsEveryLimitAtDenseSamples) {
  const Planned p = piecewise_plan();
  const Trajectory& trajectory = *p.result.trajectory;
  ASSERT_TRUE(trajectory.path().piecewise());
  const Robot& robot = p.problem.robot;
  double worst[4] = {0, 0, 0, 0};  // velocity, acceleration, jerk, torque over their limits
  for (int i = 0; i < kDense; ++i) {
    const State s = trajectory.state(trajectory.duration() * i / (kDense - 1));
    for (std::size_t k = 0; k < 3; ++k) {
      const Link& l = robot.links[k];
      worst[0] = std::max(worst[0], std::abs(s.velocity[k]) / l.max_velocity);
      worst[1] = std::max(worst[1], std::abs(s.acceleration[k]) / l.max_acceleration);
      worst[2] = std::max(worst[2], std::abs(s.jerk[k]) / l.max_jerk);
      worst[3] = std::max(worst[3], std::abs(s.torque[k]) / l.max_torque);
    }
  }
  for (double w : worst) EXPECT_LE(w, 1.0);
}

TEST(PiecewiseVerify, APiecewiseTrajectoryPassesAndABrokenKnotIsNamed) {
  const Planned p = piecewise_plan();
  const Verification ok = verify(p.problem, p.result);
  for (const Check& c : ok.checks) EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
  EXPECT_TRUE(ok.passed());

  Result broken = p.result;
  JointPath path = broken.trajectory->path();
  path.pieces[2].joints[1][0] += 1e-3;  // joint 2's angle jumps at the second knot
  broken.trajectory.emplace(p.problem.robot, path, p.result.trajectory->duration());
  const Verification bad = verify(p.problem, broken);
  EXPECT_FALSE(bad.passed());
  const auto named = std::find_if(bad.checks.begin(), bad.checks.end(),
                                  [](const Check& c) { return c.name == "path pieces tile [0, 1], smooth at knots"; });
  ASSERT_NE(named, bad.checks.end());
  EXPECT_FALSE(named->passed);
  EXPECT_NE(named->detail.find("joint 2"), std::string::npos) << named->detail;
}
