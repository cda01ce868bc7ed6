// Step 2: the exact duration solver against closed forms, against bisection, against the
// paper's GA, and every returned T re-checked with inverse dynamics directly.
#include "core/certify/torque_certificate.hpp"
#include "core/model/dynamics.hpp"
#include "core/timing/motion_peaks.hpp"
#include "core/timing/time_scaling.hpp"
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

using namespace heptaplan;

namespace {

Robot paper_robot(Vec2 gravity = Vec2::Zero()) {
  Robot r;
  r.gravity = gravity;
  const double jerk[3] = {10, 15, 20}, torque[3] = {30, 25, 25}, length[3] = {0.3, 0.3, 0.2}, mass[3] = {3, 3, 2};
  for (int k = 0; k < 3; ++k) {
    Link l;
    l.length = length[k];
    l.mass = mass[k];
    l.inertia = mass[k] * length[k] * length[k] / 12;
    l.max_velocity = 3;
    l.max_acceleration = 8;
    l.max_jerk = jerk[k];
    l.max_torque = torque[k];
    r.links.push_back(l);
  }
  return r;
}

JointPath random_path(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> gene(-60.0, 60.0), angle(0.5, 5.5);
  std::vector<double> start(3), goal(3), genes(6);
  for (double& x : start) x = angle(rng);
  for (double& x : goal) x = angle(rng);
  for (double& x : genes) x = gene(rng);
  return JointPath::from_genes(start, goal, genes);
}

// Torques of the path timed to T at r, straight from the inverse dynamics.
std::vector<double> torque_at(const Robot& robot, const JointPath& p, double r, double t) {
  std::vector<double> q(3), qd(3), qdd(3), tau(3);
  p.evaluate(r, 0, q);
  p.evaluate(r, 1, qd);
  p.evaluate(r, 2, qdd);
  for (int k = 0; k < 3; ++k) qd[k] /= t, qdd[k] /= t * t;
  inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
  return tau;
}

// Every limit at T, checked from scratch: exact kinematic peaks, torque on a fine grid.
bool feasible(const Robot& robot, const JointPath& p, double t, double slack = 1e-12) {
  for (int k = 0; k < 3; ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    if (p.peak(k, 1) / t > l.max_velocity * (1 + slack) || p.peak(k, 2) / (t * t) > l.max_acceleration * (1 + slack) ||
        p.peak(k, 3) / (t * t * t) > l.max_jerk * (1 + slack))
      return false;
  }
  for (int i = 0; i < kTorqueGrid; ++i) {
    const std::vector<double> tau = torque_at(robot, p, i / double(kTorqueGrid - 1), t);
    for (int k = 0; k < 3; ++k)
      if (std::abs(tau[k]) > robot.links[k].max_torque * (1 + slack)) return false;
  }
  return true;
}

// The shortest feasible T by bisection on the independent check.
double bisect_shortest(const Robot& robot, const JointPath& p, double lo, double hi) {
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(robot, p, mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TEST(TimeScaling, TorqueSplitsIntoInertialOverTSquaredPlusGravity) {
  std::mt19937_64 rng(1);
  const Robot robot = paper_robot(Vec2(0, -9.81));
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  const double t = 3.7;
  const int j = 4321;
  const std::vector<double> tau = torque_at(robot, p, j / double(kTorqueGrid - 1), t);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(tau[k], prof.check_inertial[j * 3 + k] / (t * t) + prof.check_gravity[j * 3 + k], 1e-10);
}

TEST(TimeScaling, ShortestTIsTheBisectionOptimumForTimeOnlyWeight) {
  std::mt19937_64 rng(2);
  for (const Vec2& g : {Vec2(0, 0), Vec2(0, -9.81)}) {
    Robot robot = paper_robot(g);
    for (Link& l : robot.links) l.max_torque *= 3;  // statically feasible in a vertical plane
    Options o;
    o.duration.torque_weight = 1.0;
    for (int trial = 0; trial < static_cast<int>(sweep_seeds(5)); ++trial) {
      const JointPath p = random_path(rng);
      const DurationResult d = exact_duration(robot, duration_profile(robot, p, 101), o);
      ASSERT_TRUE(d.found);
      EXPECT_TRUE(feasible(robot, p, d.duration, 0.0)) << "returned T violates a limit";
      const double shortest = bisect_shortest(robot, p, 1e-3, 100.0);
      EXPECT_NEAR(d.duration, shortest, 1e-6 * shortest);
      EXPECT_FALSE(feasible(robot, p, d.duration * (1 - 1e-6))) << "a smaller T is feasible";
      EXPECT_DOUBLE_EQ(d.duration, d.feasible_min);
    }
  }
}

TEST(TimeScaling, MatchesTheClosedFormWithoutGravity) {
  // Without gravity S(T) = c / T^2, so a T + (1 - a) c / T^2 is least at T = (2 (1 - a) c / a)^(1/3).
  std::mt19937_64 rng(3);
  Robot robot = paper_robot();
  for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = l.max_torque = 1e6;
  Options o;
  for (double a : {0.05, 0.3, 0.9}) {
    o.duration.torque_weight = a;
    const JointPath p = random_path(rng);
    const DurationProfile prof = duration_profile(robot, p, 101);
    double c = 0.0;
    for (int j = 0; j < 101; ++j)
      c += std::hypot(prof.cost_inertial[j * 3], prof.cost_inertial[j * 3 + 1], prof.cost_inertial[j * 3 + 2]);
    c /= 101;
    const double expected = std::cbrt(2 * (1 - a) * c / a);
    const DurationResult d = exact_duration(robot, prof, o);
    ASSERT_TRUE(d.found);
    EXPECT_NEAR(d.duration, std::clamp(expected, d.feasible_min, d.feasible_max), 1e-6 * expected);
    EXPECT_NEAR(d.fitness, 1 / duration_cost(prof, d.duration, a), 1e-12);
  }
}

TEST(TimeScaling, ExactIsNeverWorseThanThePapersGa) {
  std::mt19937_64 rng(4);
  for (const Vec2& g : {Vec2(0, 0), Vec2(0, -9.81)}) {
    Robot robot = paper_robot(g);
    for (Link& l : robot.links) l.max_torque *= 3;
    for (int trial = 0; trial < 4; ++trial) {
      const JointPath p = random_path(rng);
      const DurationProfile prof = duration_profile(robot, p, 101);
      Options o;
      o.seed = static_cast<std::uint64_t>(trial + 1);
      const DurationResult exact = exact_duration(robot, prof, o);
      const DurationResult ga = ga_duration(robot, prof, o);
      ASSERT_TRUE(exact.found);
      EXPECT_TRUE(feasible(robot, p, exact.duration, 0.0));
      if (ga.found) {
        EXPECT_TRUE(feasible(robot, p, ga.duration, 0.0)) << "the GA returned an infeasible T";
        EXPECT_GE(exact.fitness, ga.fitness * (1 - 1e-12));
      }
    }
  }
}

TEST(TimeScaling, TorqueCanSetTheShortestDuration) {
  // A heavy arm in a vertical plane whose torque limits sit just above the static load.
  std::mt19937_64 rng(5);
  Robot robot = paper_robot(Vec2(0, -9.81));
  for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e3;
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  double static_peak[3] = {0, 0, 0};
  for (std::size_t j = 0; j < prof.check_gravity.size(); ++j)
    static_peak[j % 3] = std::max(static_peak[j % 3], std::abs(prof.check_gravity[j]));
  for (int k = 0; k < 3; ++k) robot.links[k].max_torque = 1.2 * static_peak[k] + 0.5;
  Options o;
  o.duration.torque_weight = 1.0;
  const DurationResult d = exact_duration(robot, prof, o);
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.binding.rfind("torque", 0), 0u) << d.binding;
  EXPECT_NEAR(torque_ratio(robot, prof, d.duration), 1.0, 1e-6);
  EXPECT_TRUE(feasible(robot, p, d.duration, 0.0));
  EXPECT_FALSE(feasible(robot, p, d.duration * (1 - 1e-6)));
}

TEST(TimeScaling, EveryReturnedDurationIsTorqueCertifiedBetweenGridPoints) {
  // The grid alone lets torque through between its points; the cutting planes must not.
  std::mt19937_64 rng(8);
  int points_added = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;  // torque binds
    if (trial % 2)
      for (Link& l : robot.links) l.max_torque *= 3;
    const JointPath p = random_path(rng);
    const DurationProfile prof = duration_profile(robot, p, 101);
    Options o;
    o.duration.torque_weight = 1.0;
    const DurationResult d = exact_duration(robot, prof, o);
    ASSERT_TRUE(d.found);
    EXPECT_TRUE(d.torque_certified);
    points_added += d.torque_points_added;
    for (double t : {d.feasible_min, d.duration, d.feasible_max})
      EXPECT_EQ(certify_torque(robot, p, t, 0.0).verdict, Verdict::proven) << "trial " << trial << " T " << t;
    EXPECT_GT(torque_ratio(robot, prof, d.duration), 1 - 1e-6) << "the torque limit should bind";
  }
  EXPECT_GT(points_added, 0) << "no grid violation was ever found: the test proves nothing";
}

TEST(TimeScaling, NoDurationWhenGravityAloneExceedsATorqueLimit) {
  std::mt19937_64 rng(6);
  Robot robot = paper_robot(Vec2(0, -9.81));
  robot.links[0].max_torque = 1.0;
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  EXPECT_FALSE(exact_duration(robot, prof, Options{}).found);
  EXPECT_FALSE(ga_duration(robot, prof, Options{}).found);
}

TEST(TimeScaling, DurationRangeIsRespected) {
  std::mt19937_64 rng(7);
  const Robot robot = paper_robot();
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  Options o;
  o.duration.torque_weight = 1.0;
  const double shortest = exact_duration(robot, prof, o).duration;
  o.duration.range.min = shortest * 1.5;
  o.duration.range.max = shortest * 2.0;
  const DurationResult d = exact_duration(robot, prof, o);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.duration, o.duration.range.min, 1e-9 * shortest);
  o.duration.range.min = 0.0;
  o.duration.range.max = shortest * 0.9;
  EXPECT_FALSE(exact_duration(robot, prof, o).found);
}

// ---- The exact solver without the dense grid (TorqueChecks::samples_only, what plan() runs) ----

namespace {

// The paper's robot with every mass, length and limit scaled at random; `gravity` or not.
Robot random_robot(std::mt19937_64& rng, bool gravity) {
  std::uniform_real_distribution<double> scale(0.6, 1.6);
  Robot robot = paper_robot(gravity ? Vec2(0, -9.81) : Vec2::Zero());
  for (Link& l : robot.links) {
    l.length *= scale(rng);
    l.mass *= scale(rng);
    l.inertia = l.mass * l.length * l.length / 12;
    l.max_velocity *= scale(rng);
    l.max_acceleration *= scale(rng);
    l.max_jerk *= scale(rng);
    l.max_torque *= (gravity ? 3.0 : 1.0) * scale(rng);  // statically feasible in a vertical plane
  }
  return robot;
}

// Largest |torque_k| per joint over `points` evenly spaced values of r.
std::vector<double> grid_peaks(const Robot& robot, const JointPath& p, double t, int points) {
  std::vector<double> peak(3, 0.0);
  for (int i = 0; i < points; ++i) {
    const std::vector<double> tau = torque_at(robot, p, i / double(points - 1), t);
    for (int k = 0; k < 3; ++k) peak[k] = std::max(peak[k], std::abs(tau[k]));
  }
  return peak;
}

// Every limit at T on a 100,001-point torque grid, kinematic limits exact.
bool feasible_fine(const Robot& robot, const JointPath& p, double t) {
  for (int k = 0; k < 3; ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    if (p.peak(k, 1) / t > l.max_velocity || p.peak(k, 2) / (t * t) > l.max_acceleration ||
        p.peak(k, 3) / (t * t * t) > l.max_jerk)
      return false;
  }
  const std::vector<double> peak = grid_peaks(robot, p, t, 100001);
  for (int k = 0; k < 3; ++k)
    if (peak[k] > robot.links[k].max_torque) return false;
  return true;
}

DurationProfile sparse_profile(const Robot& robot, const JointPath& p) {
  return duration_profile(robot, p, 101, TorqueChecks::samples_only);
}

}  // namespace

TEST(TimeScalingWithoutGrid, ShortestTIsTheBruteForceOptimumOnA100001PointGrid) {
  // a = 1: T* is the least feasible T. Brute force: bisection on T with the fine grid check, in
  // a bracket around T* (the fine check is too slow for all of [1e-3, 100]).
  std::mt19937_64 rng(21);
  int torque_bound = 0;
  for (int trial = 0; trial < 8; ++trial) {
    Robot robot = random_robot(rng, trial % 2 == 1);
    if (trial >= 4)  // torque binds: kinematic limits out of the way
      for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;
    const JointPath p = random_path(rng);
    if (kSanitized && trial % 4 != 0) continue;  // one trial of each kind there (sweep.hpp)
    Options o;
    o.duration.torque_weight = 1.0;
    const DurationResult d = exact_duration(robot, sparse_profile(robot, p), o);
    ASSERT_TRUE(d.found) << trial;
    EXPECT_TRUE(d.torque_certified);
    torque_bound += d.binding.rfind("torque", 0) == 0;
    double lo = d.duration * (1 - 1e-5), hi = d.duration * (1 + 1e-5);
    ASSERT_FALSE(feasible_fine(robot, p, lo)) << trial;
    ASSERT_TRUE(feasible_fine(robot, p, hi)) << trial;
    while (hi - lo > 1e-10 * hi) {  // 18 halvings of the 2e-5 bracket, well inside the tolerance below
      const double mid = 0.5 * (lo + hi);
      (feasible_fine(robot, p, mid) ? hi : lo) = mid;
    }
    // Within the solver's margin (1e-9 on torque, so ~5e-10 on T) and the grid's miss.
    EXPECT_NEAR(d.duration, hi, 2e-9 * hi) << trial << " " << d.binding;
    EXPECT_EQ(certify_torque(robot, p, d.duration, 0.0).verdict, Verdict::proven) << trial;
  }
  EXPECT_GE(torque_bound, kSanitized ? 1 : 4) << "torque should bind in half the trials";
}

// Where torque at a sample sets the shortest T, the local peak beside it is cut in before any
// certificate, so each end of the interval is certified once, not found violated first; the
// interval is the dense grid solver's, to rounding.
TEST(TimeScalingWithoutGrid, ABindingTorquesPeakIsCutBeforeTheCertificate) {
  std::mt19937_64 rng(27);
  int once = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Robot robot = random_robot(rng, trial % 2 == 1);
    for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;  // torque binds
    const JointPath p = random_path(rng);
    const DurationProfile prof = sparse_profile(robot, p);
    const DurationResult d = feasible_durations(robot, prof, Options{});
    ASSERT_TRUE(d.found && d.torque_certified) << trial;
    ASSERT_EQ(d.binding.rfind("torque", 0), 0u) << trial;
    // Once per end (the longest T needs none without gravity), unless a second peak binds too.
    once += d.torque_certificates == (robot.gravity.squaredNorm() > 0 ? 2 : 1) && d.torque_points_added == 1;
    // The dense grid's solver (the 10,001 points, then its own cuts) finds the same interval.
    const DurationResult dense = feasible_durations(robot, duration_profile(robot, p, 101), Options{});
    EXPECT_NEAR(d.feasible_min, dense.feasible_min, 1e-9 * dense.feasible_min) << trial;
  }
  EXPECT_GE(once, 10);
}

TEST(TimeScalingWithoutGrid, TheLeastTAtThePointsIsTheCertifiedOneBeforeItsCuts) {
  // Equal to feasible_durations' least T where the certificate added no torque point, a lower
  // bound where it did (torque peaking between the samples), infinite where none is feasible.
  std::mt19937_64 rng(23);
  int equal = 0, below = 0;
  for (int trial = 0; trial < 24; ++trial) {
    Robot robot = random_robot(rng, trial % 2 == 1);
    if (trial % 4 >= 2)  // torque binds
      for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;
    const JointPath p = random_path(rng);
    const DurationProfile prof = sparse_profile(robot, p);
    const Options o;
    const DurationResult d = feasible_durations(robot, prof, o);
    const double estimate = least_duration_at_points(robot, prof, o);
    if (!d.found) continue;
    if (d.torque_points_added == 0) {
      EXPECT_EQ(estimate, d.feasible_min) << trial;
      ++equal;
    } else {
      EXPECT_LE(estimate, d.feasible_min) << trial;
      below += estimate < d.feasible_min;
    }
  }
  EXPECT_GE(equal, 8);
  EXPECT_GE(below, 1) << "no trial had torque peak between the samples: the bound went untested";
  Robot weak = random_robot(rng, true);
  weak.links[0].max_torque = 1e-3;  // gravity alone exceeds it
  EXPECT_EQ(least_duration_at_points(weak, sparse_profile(weak, random_path(rng)), Options{}),
            std::numeric_limits<double>::infinity());
}

TEST(TimeScalingWithoutGrid, AgreesWithTheDenseGridSolver) {
  // The same solver started from the 10,001-point grid (the paper's mode, and the default before
  // the grid was dropped): the same feasible interval to within the margins, the same optimum.
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 16; ++trial) {
    Robot robot = random_robot(rng, trial % 2 == 1);
    if (trial % 4 >= 2)
      for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;
    const JointPath p = random_path(rng);
    Options o;
    o.duration.torque_weight = std::uniform_real_distribution<double>(0.05, 1.0)(rng);
    const DurationResult sparse = exact_duration(robot, sparse_profile(robot, p), o);
    const DurationResult dense = exact_duration(robot, duration_profile(robot, p, 101), o);
    ASSERT_EQ(sparse.found, dense.found) << trial;
    if (!sparse.found) continue;
    EXPECT_TRUE(sparse.torque_certified);
    EXPECT_NEAR(sparse.feasible_min, dense.feasible_min, 1e-9 * dense.feasible_min) << trial;
    EXPECT_NEAR(sparse.feasible_max, dense.feasible_max, 1e-9 * dense.feasible_max) << trial;
    EXPECT_NEAR(sparse.fitness, dense.fitness, 1e-9 * dense.fitness) << trial;
    EXPECT_NEAR(sparse.duration, dense.duration, 1e-6 * dense.duration) << trial;
  }
}

TEST(TimeScalingWithoutGrid, OptimumOfEq11IsTheDenseSamplingOptimum) {
  // Eq. 11's cost over 100,001 values of T across the feasible interval (and finely around T*):
  // none beats the solver's T*, which is feasible for every r.
  std::mt19937_64 rng(23);
  int interior = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Robot robot = random_robot(rng, trial % 2 == 1);
    const JointPath p = random_path(rng);
    const DurationProfile prof = sparse_profile(robot, p);
    Options o;
    o.duration.torque_weight = trial < 6 ? 0.9 : std::uniform_real_distribution<double>(0.001, 0.05)(rng);
    o.duration.range.max = 20.0;
    const DurationResult d = exact_duration(robot, prof, o);
    ASSERT_TRUE(d.found) << trial;
    ASSERT_GE(d.duration, d.feasible_min);
    ASSERT_LE(d.duration, d.feasible_max);
    const double best = duration_cost(prof, d.duration, o.duration.torque_weight);
    EXPECT_NEAR(d.fitness, 1 / best, 1e-15 / best);
    for (int i = 0; i <= 100000; ++i) {
      const double f = i / 100000.0;
      const double t = d.feasible_min * std::pow(d.feasible_max / d.feasible_min, f);
      const double near = std::clamp(d.duration * (1 + 1e-3 * (2 * f - 1)), d.feasible_min, d.feasible_max);
      EXPECT_GE(duration_cost(prof, t, o.duration.torque_weight), best * (1 - 1e-14)) << trial << " T " << t;
      EXPECT_GE(duration_cost(prof, near, o.duration.torque_weight), best * (1 - 1e-14)) << trial << " T " << near;
    }
    interior += d.duration > d.feasible_min && d.duration < d.feasible_max;
    EXPECT_EQ(certify_torque(robot, p, d.duration, 0.0).verdict, Verdict::proven) << trial;
  }
  EXPECT_GE(interior, 3) << "the optimum should be inside the interval in some trials";
}

// The scan that skips the grid points an interval enclosure rules out finds the maxima of all
// 1001, and the first point that has each, to the bit; at the solved T and at longer ones
// (where gravity dominates), and on far fewer points.
TEST(TimeScalingWithoutGrid, TheGridScanFindsTheWholeGridsMaxima) {
  std::mt19937_64 rng(31);
  long pruned_points = 0, all_points = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Robot robot = random_robot(rng, trial % 2 == 1);
    const JointPath p = random_path(rng);
    const DurationResult d = exact_duration(robot, sparse_profile(robot, p), Options{});
    ASSERT_TRUE(d.found) << trial;
    for (const double t : {d.duration, 3 * d.duration}) {
      const GridMaxima scan = torque_grid_maxima(robot, p, t);
      const GridMaxima all = torque_grid_maxima(robot, p, t, GridScan::every_point);
      EXPECT_EQ(scan.value, all.value) << trial << " T " << t;
      EXPECT_EQ(scan.at, all.at) << trial << " T " << t;
      EXPECT_EQ(all.points, kPeakGrid);
      EXPECT_EQ(all.value, grid_peaks(robot, p, t, kPeakGrid)) << trial;  // the test's own grid
      pruned_points += scan.points, all_points += all.points;
    }
  }
  std::cout << "grid points evaluated: " << pruned_points << " of " << all_points << "\n";
  EXPECT_LT(pruned_points, all_points / 2);
}

TEST(TimeScalingWithoutGrid, TorquePeaksAreThoseOfA100001PointGrid) {
  // The claimed peak: at least the 1001-point grid's (the least result.json allows) and the
  // 100,001-point grid's, and certified: no r has a torque above it by more than 1e-9.
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 8; ++trial) {
    const Robot robot = random_robot(rng, trial % 2 == 1);
    const JointPath p = random_path(rng);
    const DurationProfile prof = sparse_profile(robot, p);
    const DurationResult d = exact_duration(robot, prof, Options{});
    ASSERT_TRUE(d.found) << trial;
    const std::vector<double> claimed = motion_peaks(robot, prof, d.duration).torque;
    const std::vector<double> coarse = grid_peaks(robot, p, d.duration, 1001);
    const std::vector<double> fine = grid_peaks(robot, p, d.duration, 100001);
    ASSERT_EQ(claimed.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(claimed[k], coarse[k]) << trial << " joint " << k;
      // Refined to the local maximum, it is above the fine grid's by what that grid misses.
      EXPECT_GE(claimed[k], fine[k] * (1 - 1e-12)) << trial << " joint " << k;
      EXPECT_LE(claimed[k], fine[k] * (1 + 1e-7)) << trial << " joint " << k;
      // The certificate with the claimed peak as the limit: nothing above it beyond 1e-9.
      Robot capped = robot;
      for (int j = 0; j < 3; ++j) capped.links[j].max_torque = j == k ? claimed[k] * (1 + 1e-9) : 1e9;
      EXPECT_EQ(certify_torque(capped, p, d.duration, 0.0).verdict, Verdict::proven) << trial << " joint " << k;
    }
  }
}
