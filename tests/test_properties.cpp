// Property tests over random scenes from a seeded generator: 1-7 links, convex and non-convex
// polygons and circles, random limits, joint ranges, capsules and scales, gravity on and off.
// For every scene: plan() returns, every number in the result is finite, every success passes
// verify(), the plan ends within planner.time_limit, and a plan that did not reach the limit
// is reproduced exactly. HEPTAPLAN_PROPERTY_CASES=N runs N scenes instead of the default.
// Then the edge cases: start == goal, no obstacles, an obstacle touching the base, a goal on
// an obstacle's boundary, one link, 100 m and 1 mm arms.
#include "core/model/geometry_queries.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "sweep.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

namespace heptaplan {
namespace {

constexpr double kPi = std::numbers::pi;

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool coin(double p = 0.5) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 engine_;
};

// A random simple polygon: star-shaped about `center` (vertices at increasing angles), so it
// is simple; convex when all radii are equal.
Polygon random_polygon(Random& rng, const Vec2& center, double size, bool convex) {
  Polygon p;
  const int n = rng.integer(3, 9);
  const double turn = rng.uniform(0, 2 * kPi);
  for (int i = 0; i < n; ++i) {
    const double angle = turn + 2 * kPi * (i + rng.uniform(0.1, 0.9)) / n;
    const double radius = convex ? size : size * rng.uniform(0.3, 1.0);
    p.vertices.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return p;
}

std::vector<double> random_joints(Random& rng, const Robot& robot) {
  std::vector<double> theta;
  for (const Link& l : robot.links) theta.push_back(rng.uniform(l.joint_min, l.joint_max));
  return theta;
}

// A random scene with a collision-free start and goal (obstacles dropped if none is found).
Scene random_scene(std::uint64_t seed) {
  Random rng(seed);
  Scene s;
  s.problem.name = "random-" + std::to_string(seed);
  const double scale = rng.coin(0.8) ? 1.0 : std::pow(10.0, rng.uniform(-3, 2));
  const int links = rng.integer(1, 7);
  const bool gravity = rng.coin();
  if (gravity) s.problem.robot.gravity = Vec2(0, -9.81);
  double reach = 0;
  for (int k = 0; k < links; ++k) {
    Link l;
    l.length = scale * rng.uniform(0.1, 0.5);
    l.mass = rng.uniform(0.5, 5);
    l.inertia = l.mass * l.length * l.length / 12 * rng.uniform(0.5, 2);
    l.com = rng.uniform(0, 1);
    l.max_velocity = rng.uniform(1, 5);
    l.max_acceleration = rng.uniform(2, 20);
    l.max_jerk = rng.uniform(5, 50);
    if (rng.coin()) l.joint_min = rng.uniform(-kPi, 0), l.joint_max = l.joint_min + rng.uniform(kPi, 2 * kPi);
    if (rng.coin(0.3)) l.radius = scale * rng.uniform(0, 0.02);
    s.problem.robot.links.push_back(l);
    reach += l.length;
  }
  // Torque limits a random multiple of what holding the arm out straight takes (or of the
  // inertial scale without gravity).
  for (int k = 0; k < links; ++k) {
    double hold = 0;
    for (int j = k; j < links; ++j) hold += s.problem.robot.links[static_cast<std::size_t>(j)].mass * 9.81 * reach;
    s.problem.robot.links[static_cast<std::size_t>(k)].max_torque = hold * rng.uniform(0.3, 4);
  }
  const int obstacles = rng.integer(0, 4);
  for (int i = 0; i < obstacles; ++i) {
    const double angle = rng.uniform(0, 2 * kPi), distance = reach * rng.uniform(0.3, 1.2);
    const Vec2 center = distance * Vec2(std::cos(angle), std::sin(angle));
    const double size = reach * rng.uniform(0.03, 0.15);
    if (rng.coin(0.4))
      s.problem.world.circles.push_back({center, size});
    else
      s.problem.world.polygons.push_back(random_polygon(rng, center, size, rng.coin()));
  }
  for (int attempt = 0;; ++attempt) {
    if (attempt == 200) s.problem.world = World{}, attempt = 0;
    s.problem.start = random_joints(rng, s.problem.robot);
    s.problem.goal = random_joints(rng, s.problem.robot);
    const Problem& p = s.problem;
    if (!arm_collides(p.robot, p.world, p.start) && !arm_collides(p.robot, p.world, p.goal)) break;
  }
  Options& o = s.options;
  o.seed = seed;
  o.ga.population = rng.integer(4, 16);
  o.path.generations = rng.integer(5, 30);
  o.duration.generations = rng.integer(10, 60);
  o.samples = rng.integer(11, 61);
  o.duration.search = rng.coin() ? DurationSearch::ga : DurationSearch::exact;
  o.duration.range.min = 0, o.duration.range.max = rng.coin(0.8) ? 100.0 : rng.uniform(0.5, 10);
  o.time_limit = 2.0;
  return s;
}

// The first number of the result that is not finite, or "".
std::string non_finite(const Result& r) {
  std::string where;
  auto check = [&](double x, const char* what) {
    if (where.empty() && !std::isfinite(x)) where = what;
  };
  auto check_all = [&](const std::vector<double>& xs, const char* what) {
    for (double x : xs) check(x, what);
  };
  check(r.path.fitness, "path fitness");
  check_all(r.path.joint_distance, "joint distance");
  check_all(r.path.history, "path history");
  check_all(r.duration.history, "duration history");
  for (const auto* i : {&r.path.escape, &r.path.evolved, &r.duration.escape, &r.duration.evolved})
    if (*i) check((*i)->fitness, "GA fitness"), check_all((*i)->genes, "GA genes");
  if (r.path.path)
    for (const Coefficients& c : r.path.path->joints())
      for (double x : c) check(x, "coefficient");
  if (r.trajectory) check(r.trajectory->duration(), "duration");
  check(r.duration.fitness, "trajectory fitness");
  if (r.duration.peak)
    for (const auto* v :
         {&r.duration.peak->velocity, &r.duration.peak->acceleration, &r.duration.peak->jerk, &r.duration.peak->torque})
      check_all(*v, "peak");
  check(r.duration.feasible.min, "feasible min");
  if (r.success()) check(r.duration.feasible.max, "feasible max");
  if (r.certificates.clearance) check(*r.certificates.clearance, "clearance");
  return where;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(to_json(r));
  j.erase("timing");
  return j.dump();
}

// Every property of one planned scene; returns whether it succeeded.
bool check_properties(const Scene& s, const std::string& label) {
  Result r;
  EXPECT_NO_THROW(r = plan(s.problem, s.options)) << label;
  EXPECT_EQ(non_finite(r), "") << label;
  if (std::getenv("HEPTAPLAN_PROPERTY_VERBOSE"))
    std::printf("%s: %s in %.3f s (path %.3f s, duration %.3f s, %ld certificate intervals, binding %s)%s\n",
                label.c_str(), to_string(r.status), r.timing.total_seconds, r.timing.path_seconds,
                r.timing.duration_seconds, r.certificates.intervals, r.duration.binding.c_str(),
                r.time_limit_reached ? " (time limit reached)" : "");
  EXPECT_LE(r.timing.total_seconds, s.options.time_limit + 1.0) << label;
  if (r.success()) {
    const Verification v = verify(s.problem, from_json(to_json(r), s.problem, label));
    for (const Check& c : v.checks) EXPECT_TRUE(c.passed) << label << ": " << c.name << " " << c.detail;
  }
  if (!r.time_limit_reached) {
    EXPECT_EQ(without_timing(plan(s.problem, s.options)), without_timing(r)) << label << " is not reproduced";
  }
  return r.success();
}

int property_cases() {
  const char* n = std::getenv("HEPTAPLAN_PROPERTY_CASES");
  return n ? std::atoi(n) : static_cast<int>(sweep_seeds(40));
}

TEST(Properties, RandomScenesNeverCrashNeverNanAndEverySuccessVerifies) {
  const int cases = property_cases();
  int successes = 0;
  for (int i = 1; i <= cases; ++i)
    successes += check_properties(random_scene(static_cast<std::uint64_t>(i)), "scene " + std::to_string(i));
  std::printf("%d random scenes, %d successes\n", cases, successes);
  EXPECT_GT(successes, 0);
}

// Found by a run of 1000 scenes: a torque peak so sharp that the planner's refined peak (the
// true one) lay 1.3e-6 above verify's best grid point, and verify refused the claim.
TEST(Properties, SharpTorquePeakBetweenGridPointsVerifies) {
  EXPECT_TRUE(check_properties(random_scene(990), "scene 990"));
}

// --- time limit

// Both path searches: the paper's GA with endless generations, sade with endless evaluations.
class TimeLimit : public ::testing::TestWithParam<Optimizer> {};

TEST_P(TimeLimit, PlanEndsWithinItAndSaysSo) {
  Scene s = random_scene(3);
  s.options.path.optimizer = GetParam();
  s.options.duration.search = DurationSearch::ga;
  s.options.path.generations = 100'000'000;
  s.options.duration.generations = 100'000'000;
  s.options.path.evaluations = 1'000'000'000'000;
  s.options.time_limit = 0.2;
  const Result r = plan(s.problem, s.options);
  EXPECT_TRUE(r.time_limit_reached);
  EXPECT_LT(r.timing.total_seconds, 0.2 + 0.5);
  EXPECT_EQ(non_finite(r), "");
  const auto json = nlohmann::json::parse(to_json(r));
  EXPECT_EQ(json["time_limit_reached"], true);
  EXPECT_EQ(json["settings"]["time_limit"], 0.2);
  if (r.success()) {
    EXPECT_TRUE(verify(s.problem, from_json(to_json(r), s.problem, "limited")).passed());
  }
}

INSTANTIATE_TEST_SUITE_P(Properties, TimeLimit, ::testing::Values(Optimizer::paper_ga, Optimizer::sade));

// --- edge cases

Link paper_link() {
  Link l;
  l.length = 0.3, l.mass = 3, l.max_velocity = 3, l.max_acceleration = 8, l.max_jerk = 10, l.max_torque = 30;
  l.inertia = l.mass * l.length * l.length / 12;
  return l;
}

Scene three_links() {
  Scene s;
  s.problem.name = "edge";
  for (int k = 0; k < 3; ++k) s.problem.robot.links.push_back(paper_link());
  s.problem.start = {0.3, 1.2, 0.8};
  s.problem.goal = {2.1, 0.6, 1.5};
  s.options.ga.population = 10, s.options.path.generations = 20, s.options.duration.generations = 50;
  return s;
}

TEST(EdgeCase, StartEqualsGoal) {
  Scene s = three_links();
  s.problem.goal = s.problem.start;
  EXPECT_TRUE(check_properties(s, "start == goal"));
  s.problem.world.circles.push_back({Vec2(0.5, 0.5), 0.05});
  EXPECT_TRUE(check_properties(s, "start == goal among obstacles"));
}

TEST(EdgeCase, NoObstaclesAndOneLink) {
  EXPECT_TRUE(check_properties(three_links(), "no obstacles"));
  Scene one = three_links();
  one.problem.robot.links.resize(1);
  one.problem.start = {0.5}, one.problem.goal = {2.5};
  EXPECT_TRUE(check_properties(one, "one link"));
  one.problem.world.polygons.push_back(random_polygon(*std::make_unique<Random>(1), Vec2(0, -0.2), 0.05, false));
  one.problem.robot.gravity = Vec2(0, -9.81);
  EXPECT_TRUE(check_properties(one, "one link, gravity, an obstacle"));
}

TEST(EdgeCase, HundredMetreAndMillimetreArms) {
  for (const double scale : {100.0 / 0.3, 0.001 / 0.3}) {
    Scene s = three_links();
    for (Link& l : s.problem.robot.links) {
      l.length *= scale;
      l.inertia = l.mass * l.length * l.length / 12;
      l.max_torque *= scale * scale;
      l.radius = 0.01 * l.length;
    }
    s.problem.world.circles.push_back({Vec2(-0.5, -0.5) * scale, 0.1 * scale});
    s.problem.world.polygons.push_back(
        random_polygon(*std::make_unique<Random>(2), Vec2(0.6, -0.6) * scale, 0.1 * scale, false));
    s.problem.robot.gravity = Vec2(0, -9.81);
    for (Link& l : s.problem.robot.links) l.max_torque *= 2e3 * std::max(1.0, scale);
    check_properties(s, "scale " + std::to_string(scale));
  }
}

// The contract: an obstacle's boundary is solid, so touching counts as a collision, and a
// scene whose start or goal touches one is refused.
constexpr const char* kOneLink = R"(robot:
  links:
    - {length: 1.0, mass: 1, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 30}
start: {joints: [3.0]}
)";

std::string refusal(const std::string& text) {
  try {
    parse_scene(text, "edge.yaml");
    return "accepted";
  } catch (const SceneError& e) {
    return e.what();
  }
}

TEST(EdgeCase, GoalOnAnObstaclesBoundaryIsRefused) {
  const std::string goal = "goal: {joints: [0.0]}\n";  // the tip at (1, 0)
  EXPECT_EQ(refusal(std::string(kOneLink) + goal + "obstacles:\n  - circle: {center: [1.5, 0.0], radius: 0.5}\n"),
            "edge.yaml:5: goal: the arm collides with an obstacle in this configuration");
  EXPECT_EQ(refusal(std::string(kOneLink) + goal +
                    "obstacles:\n  - polygon: [[1.0, -0.5], [2.0, -0.5], [2.0, 0.5], [1.0, 0.5]]\n"),
            "edge.yaml:5: goal: the arm collides with an obstacle in this configuration");
  EXPECT_EQ(refusal(std::string(kOneLink) + goal +
                    "obstacles:\n  - polygon: [[1.0, 0.0], [2.0, -0.5], [2.0, 0.5]]\n"),  // a vertex at the tip
            "edge.yaml:5: goal: the arm collides with an obstacle in this configuration");
  EXPECT_EQ(refusal(std::string(kOneLink) + goal + "obstacles:\n  - circle: {center: [1.5, 0.0], radius: 0.4999}\n"),
            "accepted");
}

TEST(EdgeCase, ObstacleTouchingTheBaseIsRefused) {
  EXPECT_EQ(refusal(std::string(kOneLink) +
                    "goal: {joints: [1.0]}\nobstacles:\n  - circle: {center: [0.0, -0.5], radius: 0.5}\n"),
            "edge.yaml:4: start: the arm collides with an obstacle in this configuration");
}

}  // namespace
}  // namespace heptaplan
