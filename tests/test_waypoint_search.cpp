// find_waypoints (src/core/pieces/waypoint_search.hpp): OMPL's RRTConnect in the module
// heptaplan_ompl, with heptaplan's certified motion checks. Every returned segment is re-certified
// here from its own straight-line polynomial, and sampled densely.
#include "core/pieces/waypoint_search.hpp"

#include "core/certify/certificate.hpp"
#include "core/model/inflated.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>

namespace heptaplan {
namespace {

constexpr double pi = std::numbers::pi;

// Two links of 0.5 m along +x at q = (0, 0); the goal (pi, 0) points along -x.
Problem two_links(World world) {
  Problem p;
  p.name = "two-links";
  for (int k = 0; k < 2; ++k) {
    Link link;
    link.length = 0.5;
    link.radius = 0.02;
    link.joint_min = k == 0 ? -0.5 : -pi;
    link.joint_max = k == 0 ? pi + 0.5 : pi;
    p.robot.links.push_back(link);
  }
  p.world = std::move(world);
  p.start = {0.0, 0.0};
  p.goal = {pi, 0.0};
  return p;
}

// A disc where the stretched arm points straight up: the straight joint path (through (pi/2, 0))
// hits it, a bent elbow passes it.
Problem blocked_straight() {
  World w;
  w.circles = {Circle{{0.0, 0.85}, 0.1}};
  return two_links(w);
}

// Discs that link 1 meets at pi/2 and at -pi/2 whatever link 2 does: the goal is out of reach.
Problem goal_enclosed() {
  World w;
  w.circles = {Circle{{0.0, 0.3}, 0.05}, Circle{{0.0, -0.3}, 0.05}};
  return two_links(w);
}

Problem paper_case_1() { return load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml").problem; }

// The straight segment a -> b, written here rather than taken from segment_path.
JointPath straight(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<Coefficients> rows;
  for (std::size_t k = 0; k < a.size(); ++k) rows.push_back({a[k], b[k] - a[k]});
  return JointPath::single(rows);
}

bool straight_is_certified(const Problem& p, const std::vector<double>& a, const std::vector<double>& b,
                           double margin) {
  CertificateOptions o;
  o.tolerance = 1e-3;
  return certify_path(inflated(p.robot, margin), p.world, straight(a, b), o).verdict == Verdict::proven;
}

void expect_certified_way(const Problem& p, const WaypointSearch& s, double margin) {
  ASSERT_TRUE(s.found) << s.why;
  ASSERT_GE(s.waypoints.size(), 2u);
  EXPECT_EQ(s.waypoints.front(), p.start);  // exactly
  EXPECT_EQ(s.waypoints.back(), p.goal);
  const Robot grown = inflated(p.robot, margin);
  for (std::size_t i = 0; i + 1 < s.waypoints.size(); ++i) {
    const auto& a = s.waypoints[i];
    const auto& b = s.waypoints[i + 1];
    EXPECT_TRUE(straight_is_certified(p, a, b, margin)) << "segment " << i;
    for (int j = 0; j <= 200; ++j) {  // and sampled: a certificate's mistake would show here
      std::vector<double> q(a.size());
      for (std::size_t k = 0; k < a.size(); ++k) q[k] = a[k] + (b[k] - a[k]) * j / 200.0;
      ASSERT_FALSE(arm_collides(grown, p.world, q)) << "segment " << i << " at " << j;
    }
  }
  for (const auto& q : s.waypoints)
    for (std::size_t k = 0; k < q.size(); ++k) {
      EXPECT_GE(q[k], p.robot.links[k].joint_min);
      EXPECT_LE(q[k], p.robot.links[k].joint_max);
    }
}

TEST(WaypointSearch, TheStraightPathOfTheTestSceneCollides) {
  const Problem p = blocked_straight();
  EXPECT_FALSE(straight_is_certified(p, p.start, p.goal, 0.0));
  EXPECT_TRUE(arm_collides(p.robot, p.world, std::vector<double>{pi / 2, 0.0}));
}

TEST(WaypointSearch, FindsACertifiedWayAroundTheObstacle) {
  const Problem p = blocked_straight();
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.01, 1, 10.0, Deadline());
  expect_certified_way(p, s, 0.01);
  EXPECT_GE(s.waypoints.size(), 3u) << "the straight segment collides, so a via point is needed";
  EXPECT_TRUE(s.why.empty());
}

TEST(WaypointSearch, FindsAWayOnPaperCase1) {
  const Problem p = paper_case_1();
  ASSERT_FALSE(straight_is_certified(p, p.start, p.goal, 0.0)) << "the scene's straight joint path collides";
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 7, 10.0, Deadline());
  expect_certified_way(p, s, 0.0);
}

TEST(WaypointSearch, TheSameSeedGivesTheSameWaypoints) {
  const Problem p = blocked_straight();
  const WaypointSearch first = find_waypoints(p, p.start, p.goal, 0.01, 42, 10.0, Deadline());
  const WaypointSearch second = find_waypoints(p, p.start, p.goal, 0.01, 42, 10.0, Deadline());
  ASSERT_TRUE(first.found) << first.why;
  EXPECT_EQ(first.waypoints, second.waypoints);  // bit for bit
  // Other seeds may give other ways (not required: there are few ways around one disc).
  std::set<std::vector<std::vector<double>>> ways{first.waypoints};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const WaypointSearch other = find_waypoints(p, p.start, p.goal, 0.01, seed, 10.0, Deadline());
    expect_certified_way(p, other, 0.01);
    ways.insert(other.waypoints);
  }
  std::cout << ways.size() << " different ways from 5 seeds\n";
}

// RRTConnect's steps are at most its range, so its raw path has at least 1 + |goal - start| /
// range states; OMPL's default range is a fifth of the joint box's diagonal.
TEST(WaypointSearch, ARangeShareShortensRrtConnectsSteps) {
  const Problem p = paper_case_1();
  double diagonal = 0.0, move = 0.0;
  for (std::size_t k = 0; k < p.start.size(); ++k) {
    const Link& link = p.robot.links[k];
    diagonal += (link.joint_max - link.joint_min) * (link.joint_max - link.joint_min);
    move += (p.goal[k] - p.start[k]) * (p.goal[k] - p.start[k]);
  }
  const double range = 0.2 * std::sqrt(diagonal), distance = std::sqrt(move);
  const WaypointSearch plain = find_waypoints(p, p.start, p.goal, 0.0, 7, 10.0, Deadline());
  const WaypointSearch full = find_waypoints(p, p.start, p.goal, 0.0, 7, 10.0, Deadline(), 0, 1.0);
  EXPECT_EQ(full.waypoints, plain.waypoints) << "share 1 is OMPL's default range";
  for (const double share : {1.0, 0.2, 0.05}) {
    const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 7, 10.0, Deadline(), 0, share);
    expect_certified_way(p, s, 0.0);
    EXPECT_GE(static_cast<double>(s.raw_states), 1 + distance / (share * range)) << "share " << share;
  }
  const WaypointSearch shortest = find_waypoints(p, p.start, p.goal, 0.0, 7, 10.0, Deadline(), 0, 0.05);
  EXPECT_GT(shortest.raw_states, 3 * plain.raw_states) << "a twentieth of the range takes many more steps";
}

// valid_checks counts the motion checks that found the motion valid: all of them in free space,
// fewer where the goal is walled in (every way to it is blocked).
TEST(WaypointSearch, CountsTheMotionsRrtConnectFoundValid) {
  const Problem free = two_links(World{});
  const WaypointSearch open = find_waypoints(free, free.start, free.goal, 0.0, 1, 10.0, Deadline());
  ASSERT_TRUE(open.found) << open.why;
  EXPECT_GT(open.valid_checks, 0);
  EXPECT_EQ(open.valid_checks, open.motion_checks) << "nothing to hit";
  const Problem walled = goal_enclosed();
  const WaypointSearch closed = find_waypoints(walled, walled.start, walled.goal, 0.0, 1, 1e6, Deadline(), 300);
  ASSERT_FALSE(closed.found);
  EXPECT_GT(closed.valid_checks, 0) << "the start's side is open";
  EXPECT_LT(closed.valid_checks, closed.motion_checks);
}

TEST(WaypointSearch, AnEnclosedGoalIsNotFoundWithinTheTimeLimit) {
  const Problem p = goal_enclosed();
  ASSERT_FALSE(arm_collides(p.robot, p.world, p.start));
  ASSERT_FALSE(arm_collides(p.robot, p.world, p.goal));
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 0.3, Deadline());
  EXPECT_FALSE(s.found);
  EXPECT_TRUE(s.waypoints.empty());
  EXPECT_NE(s.why.find("no path found in the time or motion checks given it"), std::string::npos) << s.why;
  EXPECT_LT(s.seconds, 30.0) << "the time limit (0.3 s) is kept, give or take one certificate";
}

TEST(WaypointSearch, ABoundOnMotionChecksStopsTheSearchAlikeOnEveryRun) {
  const Problem p = goal_enclosed();
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 1e6, Deadline(), 300);
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.why.find("no path found in the time or motion checks given it"), std::string::npos) << s.why;
  // RRTConnect looks at its bound once per iteration; an iteration makes a few checks.
  EXPECT_GE(s.motion_checks, 300);
  EXPECT_LT(s.motion_checks, 400);
  EXPECT_EQ(find_waypoints(p, p.start, p.goal, 0.0, 1, 1e6, Deadline(), 300).motion_checks, s.motion_checks);
}

TEST(WaypointSearch, AnExpiredDeadlineStopsTheSearch) {
  const Problem p = goal_enclosed();
  const Deadline deadline(0.0);
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 1e6, deadline);
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.why.find("deadline"), std::string::npos) << s.why;
}

TEST(WaypointSearch, AnInvalidStartOrGoalIsReportedAtOnce) {
  for (const bool start : {true, false}) {
    Problem p = blocked_straight();
    (start ? p.start : p.goal) = {pi / 2, 0.0};  // the arm in the disc
    // OMPL would wait out its whole time for a valid goal state.
    const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 30.0, Deadline());
    EXPECT_FALSE(s.found);
    EXPECT_NE(s.why.find(start ? "start is not valid" : "goal is not valid"), std::string::npos) << s.why;
    EXPECT_EQ(s.motion_checks, 0);
    EXPECT_LT(s.seconds, 10.0);
  }
}

TEST(WaypointSearch, AMarginThatTheStartCannotKeepMakesItInvalid) {
  const Problem p = blocked_straight();
  // At the start the arm lies along +x, 0.85 - 0.1 - 0.02 = 0.73 m below the disc's edge at best.
  const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.8, 1, 5.0, Deadline());
  EXPECT_FALSE(s.found);
  EXPECT_NE(s.why.find("start is not valid"), std::string::npos) << s.why;
}

// In a child process re-run from the start (threadsafe death tests), so that no module is loaded yet.
TEST(WaypointSearchDeathTest, AMissingModuleIsReportedNotThrown) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string missing = "/nonexistent/heptaplan_ompl.so";
  EXPECT_EXIT(
      {
        setenv("HEPTAPLAN_OMPL_MODULE", missing.c_str(), 1);
        const Problem p = blocked_straight();
        const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 1.0, Deadline());
        std::cerr << "found " << s.found << ": " << s.why << std::endl;
        std::exit(s.found ? 1 : 3);
      },
      testing::ExitedWithCode(3),
      "found 0: .*OMPL module.*/nonexistent/heptaplan_ompl.so \\(\\$HEPTAPLAN_OMPL_MODULE\\): no such file");
}

// The waypoints in hexadecimal floating point: equal text, equal bits.
std::string bits(const std::vector<std::vector<double>>& waypoints) {
  std::ostringstream out;
  out << std::hexfloat;
  for (const auto& q : waypoints)
    for (double x : q) out << x << ' ';
  return out.str();
}

// OMPL's seeds are global to the process: a search must give the same waypoints as the first
// search of a fresh process (the child re-runs this test from the start), whatever ran before it.
TEST(WaypointSearchDeathTest, TheSameSeedGivesTheSameWaypointsInAnotherProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Problem p = paper_case_1();
  if (!std::getenv("HEPTAPLAN_TEST_WAYPOINTS")) {  // the parent: other seeds first, then seed 3
    for (std::uint64_t seed : {5, 6}) find_waypoints(p, p.start, p.goal, 0.0, seed, 10.0, Deadline());
    const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 3, 10.0, Deadline());
    ASSERT_TRUE(s.found) << s.why;
    setenv("HEPTAPLAN_TEST_WAYPOINTS", bits(s.waypoints).c_str(), 1);
  }
  EXPECT_EXIT(
      {
        const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 3, 10.0, Deadline());
        const bool same = bits(s.waypoints) == std::getenv("HEPTAPLAN_TEST_WAYPOINTS");
        std::cerr << (same ? "same" : "different: " + bits(s.waypoints)) << std::endl;
        std::exit(3);
      },
      testing::ExitedWithCode(3), "same");
  unsetenv("HEPTAPLAN_TEST_WAYPOINTS");
}

// The first line of /proc/self/maps that names `library`, or empty.
std::string mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find(library) != std::string::npos) return line;
  return {};
}

// OMPL costs nothing until a search: neither the module nor libompl is mapped before the first.
TEST(WaypointSearchDeathTest, OmplIsMappedOnlyOnceASearchRuns) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const bool before = !mapped("libompl").empty() || !mapped("heptaplan_ompl").empty();
        const Problem p = blocked_straight();
        const WaypointSearch s = find_waypoints(p, p.start, p.goal, 0.0, 1, 5.0, Deadline());
        std::cerr << "before " << before << " found " << s.found << " after " << !mapped("libompl").empty()
                  << std::endl;
        std::exit(3);
      },
      testing::ExitedWithCode(3), "before 0 found 1 after 1");
}

}  // namespace
}  // namespace heptaplan
