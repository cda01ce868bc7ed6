// Scene files: every key and default of the contract (docs: /work/shared/spec/formats.md,
// "Scene file"), and every refusal, each checked for the file, line, key and problem.
#include "heptaplan/io/scene.hpp"

#include "heptaplan/kinematics.hpp"
#include "test_texts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace heptaplan {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// One link in block style, so that every key has a line of its own.
constexpr std::string_view kMinimal = R"(robot:
  links:
    - length: 0.3
      mass: 3
      max_velocity: 3
      max_acceleration: 8
      max_jerk: 10
      max_torque: 30
start: {joints: [0.5]}
goal: {joints: [1.5]}
)";

using test_texts::kThreeLinks;  // lines 3-5 links, 7 the obstacle, 8 start, 9 goal

// `text` with its first `from` replaced by `to` (which must be there).
std::string with(std::string_view text, std::string_view from, std::string_view to) {
  std::string out(text);
  const auto at = out.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the scene";
  if (at != std::string::npos) out.replace(at, from.size(), to);
  return out;
}

// Succeeds when parsing fails with "test.yaml:LINE: KEY: ..." whose problem contains `problem`.
::testing::AssertionResult refused(std::string_view text, int line, std::string_view key, std::string_view problem) {
  std::string message;
  try {
    parse_scene(text, "test.yaml");
    return ::testing::AssertionFailure() << "accepted:\n" << text;
  } catch (const SceneError& e) {
    message = e.what();
  }
  const std::string prefix = "test.yaml:" + std::to_string(line) + ": " + std::string(key) + ": ";
  if (message.rfind(prefix, 0) == 0 && message.find(problem, prefix.size()) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message:  " << message << "\nexpected: " << prefix << "... " << problem;
}

std::string exact(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

// A goal given as the pose (tip, absolute angle of link 3) that `theta` reaches.
std::string pose_goal(const Robot& robot, const std::vector<double>& theta, std::string_view elbow) {
  const Vec2 tip = joint_positions(robot, theta).back();
  return "goal: {position: [" + exact(tip.x()) + ", " + exact(tip.y()) +
         "], orientation: " + exact(theta[0] + theta[1] + theta[2]) + ", elbow: " + std::string(elbow) + "}";
}

// --- accepted scenes

TEST(Scene, FullSceneRoundTripsEveryValue) {
  const Scene s = parse_scene(R"(name: full-scene
robot:
  base: [0.1, -0.2]
  gravity: [0.0, -9.81]
  links:
    - length: 0.30
      mass: 3.0
      max_velocity: 3.0
      max_acceleration: 8.0
      max_jerk: 10.0
      max_torque: 30.0
      com: 0.4
      inertia: 0.0225
      joint_limits: [-3.0, 3.0]
      radius: 0.01
    - {length: 0.25, mass: 2.0, max_velocity: 3.5, max_acceleration: 9.0, max_jerk: 11.0, max_torque: 20.0, com: 0.6, inertia: 0.01, joint_limits: [-2.5, 2.5], radius: 0.02}
    - {length: 0.2, mass: 1.0, max_velocity: 4.0, max_acceleration: 10.0, max_jerk: 12.0, max_torque: 10.0, com: 0.5, inertia: 0.005, joint_limits: [-2.0, 2.0], radius: 0.0}
obstacles:
  - polygon: [[-0.6, -0.6], [-0.5, -0.6], [-0.5, -0.5], [-0.6, -0.5]]
  - circle: {center: [0.10, 0.45], radius: 0.05}
start: {joints: [0.3, 1.2, 0.8]}
goal: {joints: [2.1, 0.6, 1.5]}
planner:
  seed: 7
  population: 30
  path_generations: 50
  trajectory_generations: 500
  mutation_rate: 0.2
  selection_rate: 0.4
  coefficient_range: [-50, 60]
  duration_range: [0.5, 20]
  torque_weight: 0.7
  samples: 201
  duration_search: exact
)",
                              "dir/ignored.yaml");
  EXPECT_EQ(s.problem.name, "full-scene");
  EXPECT_EQ(s.problem.robot.base, Vec2(0.1, -0.2));
  EXPECT_EQ(s.problem.robot.gravity, Vec2(0.0, -9.81));
  ASSERT_EQ(s.problem.robot.dof(), 3);
  const Link& a = s.problem.robot.links[0];
  EXPECT_EQ(a.length, 0.30);
  EXPECT_EQ(a.mass, 3.0);
  EXPECT_EQ(a.max_velocity, 3.0);
  EXPECT_EQ(a.max_acceleration, 8.0);
  EXPECT_EQ(a.max_jerk, 10.0);
  EXPECT_EQ(a.max_torque, 30.0);
  EXPECT_EQ(a.com, 0.4);
  EXPECT_EQ(a.inertia, 0.0225);
  EXPECT_EQ(a.joint_min, -3.0);
  EXPECT_EQ(a.joint_max, 3.0);
  EXPECT_EQ(a.radius, 0.01);
  const Link& b = s.problem.robot.links[1];
  EXPECT_EQ(b.length, 0.25);
  EXPECT_EQ(b.mass, 2.0);
  EXPECT_EQ(b.max_velocity, 3.5);
  EXPECT_EQ(b.max_acceleration, 9.0);
  EXPECT_EQ(b.max_jerk, 11.0);
  EXPECT_EQ(b.max_torque, 20.0);
  EXPECT_EQ(b.com, 0.6);
  EXPECT_EQ(b.inertia, 0.01);
  EXPECT_EQ(b.joint_min, -2.5);
  EXPECT_EQ(b.joint_max, 2.5);
  EXPECT_EQ(b.radius, 0.02);
  EXPECT_EQ(s.problem.robot.links[2].length, 0.2);
  EXPECT_EQ(s.problem.robot.links[2].max_torque, 10.0);
  ASSERT_EQ(s.problem.world.polygons.size(), 1u);
  ASSERT_EQ(s.problem.world.polygons[0].vertices.size(), 4u);
  EXPECT_EQ(s.problem.world.polygons[0].vertices[1], Vec2(-0.5, -0.6));
  ASSERT_EQ(s.problem.world.circles.size(), 1u);
  EXPECT_EQ(s.problem.world.circles[0].center, Vec2(0.10, 0.45));
  EXPECT_EQ(s.problem.world.circles[0].radius, 0.05);
  EXPECT_EQ(s.problem.start, (std::vector<double>{0.3, 1.2, 0.8}));
  EXPECT_EQ(s.problem.goal, (std::vector<double>{2.1, 0.6, 1.5}));
  const Options& p = s.options;
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.ga.population, 30);
  EXPECT_EQ(p.path.generations, 50);
  EXPECT_EQ(p.duration.generations, 500);
  EXPECT_EQ(p.ga.mutation_rate, 0.2);
  EXPECT_EQ(p.ga.selection_rate, 0.4);
  EXPECT_EQ(p.path.coefficients.min, -50.0);
  EXPECT_EQ(p.path.coefficients.max, 60.0);
  EXPECT_EQ(p.duration.range.min, 0.5);
  EXPECT_EQ(p.duration.range.max, 20.0);
  EXPECT_EQ(p.duration.torque_weight, 0.7);
  EXPECT_EQ(p.samples, 201);
  EXPECT_EQ(p.duration.search, DurationSearch::exact);
}

TEST(Scene, DefaultsApplied) {
  const Scene s = parse_scene(kMinimal, "scenes/test.yaml");
  EXPECT_EQ(s.problem.name, "test");  // the file's stem
  EXPECT_EQ(s.problem.robot.base, Vec2::Zero());
  EXPECT_EQ(s.problem.robot.gravity, Vec2::Zero());
  ASSERT_EQ(s.problem.robot.dof(), 1);
  const Link& link = s.problem.robot.links[0];
  EXPECT_EQ(link.com, 0.5);
  EXPECT_DOUBLE_EQ(link.inertia, 3.0 * 0.3 * 0.3 / 12.0);  // a uniform rod
  EXPECT_EQ(link.joint_min, 0.0);
  EXPECT_EQ(link.joint_max, kTwoPi);
  EXPECT_EQ(link.radius, 0.0);
  EXPECT_TRUE(s.problem.world.empty());
  const Options d;
  const Options& p = s.options;
  EXPECT_EQ(p.seed, 1u);
  EXPECT_EQ(p.ga.population, 20);
  EXPECT_EQ(p.path.generations, 100);
  EXPECT_EQ(p.duration.generations, 1000);
  EXPECT_EQ(p.ga.mutation_rate, 0.3);
  EXPECT_EQ(p.ga.selection_rate, 0.5);
  EXPECT_EQ(p.path.coefficients.min, -100.0);
  EXPECT_EQ(p.path.coefficients.max, 100.0);
  EXPECT_EQ(p.duration.range.min, 0.0);
  EXPECT_EQ(p.duration.range.max, 100.0);
  EXPECT_EQ(p.duration.torque_weight, 0.9);
  EXPECT_EQ(p.samples, 101);
  // heptaplan's own keys: the exact duration and the structured path search by default.
  EXPECT_EQ(p.duration.search, DurationSearch::exact);
  EXPECT_EQ(p.path.optimizer, Optimizer::structured);
  EXPECT_EQ(p.path.evaluations, 0);
  EXPECT_EQ(p.path.population, 0);
  EXPECT_EQ(p.path.lanes, 1);
  EXPECT_EQ(p.path.min_clearance, 0.0);
  EXPECT_EQ(p.ga.population, d.ga.population);
}

TEST(Scene, EmptyPlannerAndObstacleMapsTakeDefaults) {
  const Scene s = parse_scene(std::string(kMinimal) + "planner: {}\nobstacles: []\n", "x.yaml");
  EXPECT_EQ(s.options.ga.population, 20);
  EXPECT_TRUE(s.problem.world.empty());
}

TEST(Scene, JsonFormAccepted) {
  const Scene s = parse_scene(R"({
  "name": "from-json",
  "robot": {
    "gravity": [0, -9.81],
    "links": [{"length": 0.3, "mass": 3, "max_velocity": 3, "max_acceleration": 8,
               "max_jerk": 10, "max_torque": 30, "joint_limits": [-3.14, 3.14]}]
  },
  "obstacles": [{"circle": {"center": [0.5, 0.5], "radius": 0.1}}],
  "start": {"joints": [0.0]},
  "goal": {"joints": [-1.0]},
  "planner": {"seed": 3, "duration_search": "exact"}
})",
                              "scene.json");
  EXPECT_EQ(s.problem.name, "from-json");
  EXPECT_EQ(s.problem.robot.gravity, Vec2(0, -9.81));
  EXPECT_EQ(s.problem.robot.links[0].joint_min, -3.14);
  EXPECT_EQ(s.problem.world.circles.size(), 1u);
  EXPECT_EQ(s.problem.goal, std::vector<double>{-1.0});
  EXPECT_EQ(s.options.seed, 3u);
  EXPECT_EQ(s.options.duration.search, DurationSearch::exact);
}

TEST(Scene, NumbersInAnyStandardNotation) {
  std::string text = with(kMinimal, "length: 0.3", "length: 3e-1");
  text = with(text, "mass: 3", "mass: 3.0E+0");
  text = with(text, "max_velocity: 3", "max_velocity: +3");
  text = with(text, "max_acceleration: 8", "max_acceleration: .8e1");
  text = with(text, "max_jerk: 10", "max_jerk: 10.");
  text = with(text, "max_torque: 30", "max_torque: 0.03e3");
  const Link link = parse_scene(text, "t.yaml").problem.robot.links[0];
  EXPECT_EQ(link.length, 0.3);
  EXPECT_EQ(link.mass, 3.0);
  EXPECT_EQ(link.max_velocity, 3.0);
  EXPECT_EQ(link.max_acceleration, 8.0);
  EXPECT_EQ(link.max_jerk, 10.0);
  EXPECT_EQ(link.max_torque, 30.0);
  EXPECT_EQ(parse_scene(std::string(kMinimal) + "planner: {population: 1e2}", "t.yaml").options.ga.population, 100);
}

TEST(Scene, LargeSeedReadExactly) {
  const Scene s = parse_scene(std::string(kMinimal) + "planner: {seed: 18446744073709551615}", "t.yaml");
  EXPECT_EQ(s.options.seed, 18446744073709551615u);
}

TEST(Scene, PoseSolvedByInverseKinematics) {
  const Robot robot = parse_scene(kThreeLinks, "t.yaml").problem.robot;
  const std::vector<double> theta = {0.3, 1.2, 0.8};  // sin(theta_2) > 0: elbow down
  const Scene down =
      parse_scene(with(kThreeLinks, "goal: {joints: [2.1, 0.6, 1.5]}", pose_goal(robot, theta, "down")), "t.yaml");
  ASSERT_EQ(down.problem.goal.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(down.problem.goal[k], theta[k], 1e-9);

  const Scene up =
      parse_scene(with(kThreeLinks, "goal: {joints: [2.1, 0.6, 1.5]}", pose_goal(robot, theta, "up")), "t.yaml");
  ASSERT_EQ(up.problem.goal.size(), 3u);
  EXPECT_LT(std::sin(up.problem.goal[1]), 0.0);
  const Vec2 tip = joint_positions(robot, theta).back();
  EXPECT_NEAR((joint_positions(robot, up.problem.goal).back() - tip).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(up.problem.goal[0] + up.problem.goal[1] + up.problem.goal[2] - 2.3, kTwoPi), 0.0, 1e-9);
}

TEST(Scene, LoadSceneReadsAFileAndNamesItByItsStem) {
  const auto file = std::filesystem::temp_directory_path() / "heptaplan-test-scene-load.yaml";
  std::ofstream(file) << kMinimal;
  const Scene s = load_scene(file);
  std::filesystem::remove(file);
  EXPECT_EQ(s.problem.name, "heptaplan-test-scene-load");
  EXPECT_EQ(s.problem.goal, std::vector<double>{1.5});
}

// --- refusals: the document

TEST(SceneRefused, EmptyFile) {
  EXPECT_TRUE(refused("", 1, "scene", "empty"));
  EXPECT_TRUE(refused("# only a comment\n\n", 1, "scene", "empty"));
}

TEST(SceneRefused, NotYamlGivesTheParserLine) {
  EXPECT_TRUE(refused("robot:\n  links: [1, 2\nstart: x\n", 3, "scene", "not valid YAML"));
  EXPECT_TRUE(refused("robot: {a: 1\n", 2, "scene", "not valid YAML"));
}

TEST(SceneRefused, DocumentNotAMap) {
  EXPECT_TRUE(refused("just some words\n", 1, "scene", "expected a map, got 'just some words'"));
  EXPECT_TRUE(refused("- 1\n- 2\n", 1, "scene", "expected a map, got a list"));
}

TEST(SceneRefused, SeveralDocuments) {
  EXPECT_TRUE(refused(std::string(kMinimal) + "---\nname: other\n", 12, "scene", "one YAML document"));
}

TEST(SceneRefused, MissingFile) {
  try {
    load_scene("/nonexistent/heptaplan/none.yaml");
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/heptaplan/none.yaml: cannot read", 0), 0u) << e.what();
  }
}

// --- refusals: keys

TEST(SceneRefused, MissingRequiredKey) {
  EXPECT_TRUE(refused(with(kMinimal, "      mass: 3\n", ""), 3, "robot.links[0].mass", "missing"));
  EXPECT_TRUE(refused(with(kMinimal, "goal: {joints: [1.5]}\n", ""), 1, "goal", "missing"));
  EXPECT_TRUE(refused("start: {joints: [0]}\ngoal: {joints: [1]}\n", 1, "robot", "missing"));
  EXPECT_TRUE(refused(with(kMinimal, "robot:\n  links:", "robot:\n  lonks:"), 2, "robot.lonks",
                      "unknown key (did you mean 'links'?)"));
}

TEST(SceneRefused, UnknownKeyAtEveryLevel) {
  EXPECT_TRUE(refused("robt: 1\n" + std::string(kMinimal), 1, "robt", "did you mean 'robot'?"));
  EXPECT_TRUE(refused(with(kMinimal, "mass: 3", "mas: 3"), 4, "robot.links[0].mas", "did you mean 'mass'?"));
  EXPECT_TRUE(refused(with(kMinimal, "  links:", "  colour: red\n  links:"), 2, "robot.colour",
                      "expected one of: base, gravity, links"));
  EXPECT_TRUE(refused(with(kMinimal, "{joints: [0.5]}", "{joints: [0.5], speed: 1}"), 9, "start.speed", "unknown key"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "planner: {populaton: 10}\n", 11, "planner.populaton",
                      "did you mean 'population'?"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles:\n  - circle: {center: [1, 1], radius: 0.1, rad: 2}\n", 12,
                      "obstacles[0].circle.rad", "unknown key"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles:\n  - box: [1, 1]\n", 12, "obstacles[0].box",
                      "expected one of: polygon, circle"));
}

TEST(SceneRefused, DuplicateKeys) {
  EXPECT_TRUE(refused(with(kMinimal, "      mass: 3\n", "      mass: 3\n      mass: 4\n"), 5, "robot.links[0].mass",
                      "duplicate key (first given on line 4)"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "goal: {joints: [2.0]}\n", 11, "goal", "duplicate key"));
  EXPECT_TRUE(refused(R"({"robot": {"links": []}, "robot": {}})", 1, "robot", "duplicate key"));
}

// --- refusals: types and numbers

TEST(SceneRefused, StringWhereNumberExpected) {
  EXPECT_TRUE(
      refused(with(kMinimal, "mass: 3", "mass: heavy"), 4, "robot.links[0].mass", "expected a number, got 'heavy'"));
  EXPECT_TRUE(refused(with(kMinimal, "mass: 3", "mass: \"3\""), 4, "robot.links[0].mass",
                      "expected a number, got the string \"3\""));
}

TEST(SceneRefused, NumberWithTrailingText) {
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: 1.0abc"), 3, "robot.links[0].length",
                      "expected a number, got '1.0abc'"));
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: 0.3 m"), 3, "robot.links[0].length", "expected a number"));
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: 0x10"), 3, "robot.links[0].length", "expected a number"));
}

TEST(SceneRefused, EmptyValueWhereNumberExpected) {
  EXPECT_TRUE(
      refused(with(kMinimal, "length: 0.3", "length:"), 3, "robot.links[0].length", "expected a number, got nothing"));
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: \"\""), 3, "robot.links[0].length", "expected a number"));
}

TEST(SceneRefused, BooleanAsNumber) {
  EXPECT_TRUE(refused(with(kMinimal, "max_jerk: 10", "max_jerk: true"), 7, "robot.links[0].max_jerk",
                      "expected a number, got the boolean true"));
}

TEST(SceneRefused, MapWhereListExpected) {
  EXPECT_TRUE(refused(with(kMinimal, "start: {joints: [0.5]}", "start: {joints: {a: 0.5}}"), 9, "start.joints",
                      "expected a list of joint angles, got a map"));
  EXPECT_TRUE(refused("robot:\n  links: {length: 1}\n", 2, "robot.links", "expected a list of links, got a map"));
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: [0.3]"), 3, "robot.links[0].length",
                      "expected a number, got a list"));
  EXPECT_TRUE(refused("robot: [1, 2]\n", 1, "robot", "expected a map, got a list"));
}

TEST(SceneRefused, NonFiniteNumber) {
  for (const char* bad : {".nan", ".NaN", ".inf", "-.inf", "+.inf", "nan", "inf", "-infinity", "1e999"}) {
    EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", std::string("max_torque: ") + bad), 8,
                        "robot.links[0].max_torque", bad))
        << bad;
  }
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: .nan"), 8, "robot.links[0].max_torque",
                      "must be a finite number"));
  EXPECT_TRUE(
      refused(with(kMinimal, "max_torque: 30", "max_torque: 1e999"), 8, "robot.links[0].max_torque", "out of range"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles: [{circle: {center: [.inf, 0], radius: 1}}]\n", 11,
                      "obstacles[0].circle.center[0]", "must be a finite number"));
}

// --- refusals: values out of range

TEST(SceneRefused, NonPositiveLength) {
  EXPECT_TRUE(refused(with(kMinimal, "length: 0.3", "length: 0"), 3, "robot.links[0].length", "must be positive"));
  EXPECT_TRUE(
      refused(with(kMinimal, "length: 0.3", "length: -0.3"), 3, "robot.links[0].length", "must be positive, got -0.3"));
}

TEST(SceneRefused, NonPositiveMass) {
  EXPECT_TRUE(refused(with(kMinimal, "mass: 3", "mass: 0.0"), 4, "robot.links[0].mass", "must be positive"));
  EXPECT_TRUE(refused(with(kMinimal, "mass: 3", "mass: -1"), 4, "robot.links[0].mass", "must be positive"));
  EXPECT_TRUE(refused(with(kThreeLinks, "mass: 2,", "mass: -2,"), 4, "robot.links[1].mass", "must be positive"));
}

TEST(SceneRefused, NonPositiveLimits) {
  EXPECT_TRUE(refused(with(kMinimal, "max_velocity: 3", "max_velocity: 0"), 5, "robot.links[0].max_velocity",
                      "must be positive"));
  EXPECT_TRUE(refused(with(kMinimal, "max_acceleration: 8", "max_acceleration: -8"), 6,
                      "robot.links[0].max_acceleration", "must be positive"));
  EXPECT_TRUE(refused(with(kMinimal, "max_jerk: 10", "max_jerk: 0"), 7, "robot.links[0].max_jerk", "must be positive"));
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: -1e-3"), 8, "robot.links[0].max_torque",
                      "must be positive"));
}

TEST(SceneRefused, NegativeRadiusOrInertia) {
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: 30\n      radius: -0.01"), 9,
                      "robot.links[0].radius", "must be >= 0"));
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: 30\n      inertia: -1"), 9,
                      "robot.links[0].inertia", "must be >= 0"));
}

TEST(SceneRefused, ComOutsideUnitInterval) {
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: 30\n      com: 1.5"), 9, "robot.links[0].com",
                      "must be in [0, 1], got 1.5"));
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: 30\n      com: -0.1"), 9, "robot.links[0].com",
                      "must be in [0, 1]"));
}

TEST(SceneRefused, BadJointLimits) {
  const auto limits = [](std::string_view value) {
    return with(kMinimal, "max_torque: 30", "max_torque: 30\n      joint_limits: " + std::string(value));
  };
  EXPECT_TRUE(refused(limits("[1, 1]"), 9, "robot.links[0].joint_limits", "lower end must be below"));
  EXPECT_TRUE(refused(limits("[2, 1]"), 9, "robot.links[0].joint_limits", "lower end must be below"));
  EXPECT_TRUE(refused(limits("[0, .inf]"), 9, "robot.links[0].joint_limits[1]", "finite"));
  EXPECT_TRUE(refused(limits("[0, 1, 2]"), 9, "robot.links[0].joint_limits", "expected a range [lo, hi]"));
  EXPECT_TRUE(refused(limits("1"), 9, "robot.links[0].joint_limits", "expected a range [lo, hi]"));
}

TEST(SceneRefused, BadBaseOrGravity) {
  EXPECT_TRUE(
      refused(with(kMinimal, "  links:", "  base: [0, 0, 0]\n  links:"), 2, "robot.base", "expected a point [x, y]"));
  EXPECT_TRUE(refused(with(kMinimal, "  links:", "  gravity: {x: 0}\n  links:"), 2, "robot.gravity",
                      "expected a point [x, y], got a map"));
}

TEST(SceneRefused, NoLinks) {
  EXPECT_TRUE(
      refused("robot:\n  links: []\nstart: {joints: []}\ngoal: {joints: []}\n", 2, "robot.links", "at least one link"));
}

// --- refusals: obstacles

TEST(SceneRefused, NonPositiveCircleRadius) {
  const std::string base(kMinimal);
  EXPECT_TRUE(refused(base + "obstacles:\n  - circle: {center: [1, 1], radius: 0}\n", 12, "obstacles[0].circle.radius",
                      "must be positive"));
  EXPECT_TRUE(refused(base + "obstacles:\n  - circle: {center: [1, 1], radius: -0.1}\n", 12,
                      "obstacles[0].circle.radius", "must be positive"));
  EXPECT_TRUE(
      refused(base + "obstacles:\n  - circle: {center: [1, 1]}\n", 12, "obstacles[0].circle.radius", "missing"));
}

TEST(SceneRefused, SelfIntersectingPolygon) {
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles:\n  - circle: {center: [1, 1], radius: 0.1}\n"
                                              "  - polygon: [[1, 1], [2, 2], [2, 1], [1, 2]]\n",
                      13, "obstacles[1].polygon", "not a simple polygon"));
}

TEST(SceneRefused, DegeneratePolygon) {
  const std::string base = std::string(kMinimal) + "obstacles:\n  - polygon: ";
  EXPECT_TRUE(refused(base + "[[1, 1], [2, 2], [3, 3]]\n", 12, "obstacles[0].polygon", "not a simple polygon"));
  EXPECT_TRUE(refused(base + "[[1, 1], [2, 2]]\n", 12, "obstacles[0].polygon", "not a simple polygon"));
  EXPECT_TRUE(refused(base + "[[1, 1], [1, 1], [1, 1], [1, 1]]\n", 12, "obstacles[0].polygon", "not a simple polygon"));
  EXPECT_TRUE(refused(base + "[]\n", 12, "obstacles[0].polygon", "not a simple polygon"));
}

TEST(SceneRefused, PolygonPointNotXY) {
  const std::string base = std::string(kMinimal) + "obstacles:\n  - polygon:\n";
  EXPECT_TRUE(refused(base + "      - [1, 1]\n      - [2, 1]\n      - [2, 2, 0]\n      - [1, 2]\n", 15,
                      "obstacles[0].polygon[2]", "expected a point [x, y], got 3 values"));
  EXPECT_TRUE(refused(base + "      - [1, 1]\n      - 2\n      - [2, 2]\n", 14, "obstacles[0].polygon[1]",
                      "expected a point [x, y], got '2'"));
  EXPECT_TRUE(refused(base + "      - [1, 1]\n      - [2, x]\n      - [2, 2]\n", 14, "obstacles[0].polygon[1][1]",
                      "expected a number, got 'x'"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles:\n  - polygon: {a: 1}\n", 12, "obstacles[0].polygon",
                      "expected a list of points"));
}

TEST(SceneRefused, ObstacleNeitherOrBoth) {
  EXPECT_TRUE(
      refused(std::string(kMinimal) + "obstacles:\n  - {}\n", 12, "obstacles[0]", "expected a polygon or a circle"));
  EXPECT_TRUE(
      refused(std::string(kMinimal) +
                  "obstacles:\n  - polygon: [[1, 1], [2, 1], [2, 2]]\n    circle: {center: [1, 1], radius: 1}\n",
              13, "obstacles[0].circle", "not both"));
  EXPECT_TRUE(refused(std::string(kMinimal) + "obstacles: {circle: 1}\n", 11, "obstacles",
                      "expected a list of obstacles, got a map"));
}

// --- refusals: start and goal

TEST(SceneRefused, WrongNumberOfJoints) {
  EXPECT_TRUE(refused(with(kMinimal, "[0.5]", "[0.5, 1.0]"), 9, "start.joints", "expected 1 joint angles"));
  EXPECT_TRUE(refused(with(kThreeLinks, "[2.1, 0.6, 1.5]", "[2.1, 0.6]"), 9, "goal.joints",
                      "expected 3 joint angles (one per link), got 2"));
}

TEST(SceneRefused, StartOutsideJointLimits) {
  EXPECT_TRUE(refused(with(kMinimal, "[0.5]", "[-0.5]"), 9, "start.joints[0]", "outside the joint limits"));
  EXPECT_TRUE(refused(with(kThreeLinks, "[0.3, 1.2, 0.8]", "[0.3, 7.0, 0.8]"), 8, "start.joints[1]",
                      "7 is outside the joint limits [0, 6.283185307179586]"));
}

TEST(SceneRefused, GoalOutsideJointLimits) {
  EXPECT_TRUE(refused(with(kMinimal, "max_torque: 30", "max_torque: 30\n      joint_limits: [0, 1]"), 11,
                      "goal.joints[0]", "1.5 is outside the joint limits [0, 1]"));
}

TEST(SceneRefused, StartInCollision) {
  // Link 1 lies along +x at theta = 0, through the disc at (0.15, 0).
  EXPECT_TRUE(refused(with(kMinimal, "[0.5]", "[0.0]") + "obstacles: [{circle: {center: [0.15, 0], radius: 0.05}}]\n",
                      9, "start", "collides"));
}

TEST(SceneRefused, GoalInCollision) {
  // The goal's link 1 (angle 1.5) passes through (0.15 cos 1.5, 0.15 sin 1.5).
  const std::string obstacle = "obstacles: [{polygon: [[0.0, 0.14], [0.02, 0.14], [0.02, 0.16], [0.0, 0.16]]}]\n";
  EXPECT_TRUE(refused(std::string(kMinimal) + obstacle, 10, "goal", "collides"));
}

TEST(SceneRefused, UnreachablePose) {
  EXPECT_TRUE(refused(
      with(kThreeLinks, "goal: {joints: [2.1, 0.6, 1.5]}", "goal: {position: [2.0, 0.0], orientation: 0.0, elbow: up}"),
      9, "goal", "pose is out of reach"));
}

TEST(SceneRefused, PoseReachableOnlyOutsideJointLimits) {
  const Robot robot = parse_scene(kThreeLinks, "t.yaml").problem.robot;
  std::string text = with(kThreeLinks, "max_torque: 30}", "max_torque: 30, joint_limits: [0, 0.1]}");
  text = with(text, "start: {joints: [0.3,", "start: {joints: [0.05,");
  text = with(text, "goal: {joints: [2.1, 0.6, 1.5]}", pose_goal(robot, {0.3, 1.2, 0.8}, "down"));
  EXPECT_TRUE(refused(text, 9, "goal", "outside the joint limits"));
}

TEST(SceneRefused, PoseNeedsThreeLinks) {
  EXPECT_TRUE(
      refused(with(kMinimal, "start: {joints: [0.5]}", "start: {position: [0.3, 0], orientation: 0, elbow: up}"), 9,
              "start.position", "a pose needs exactly 3 links, this robot has 1"));
}

TEST(SceneRefused, PoseNeedsElbowAndOrientation) {
  const std::string_view goal = "goal: {joints: [2.1, 0.6, 1.5]}";
  EXPECT_TRUE(
      refused(with(kThreeLinks, goal, "goal: {position: [0.3, 0.3], orientation: 0}"), 9, "goal.elbow", "missing"));
  EXPECT_TRUE(
      refused(with(kThreeLinks, goal, "goal: {position: [0.3, 0.3], elbow: up}"), 9, "goal.orientation", "missing"));
  EXPECT_TRUE(refused(with(kThreeLinks, goal, "goal: {position: [0.3, 0.3], orientation: 0, elbow: left}"), 9,
                      "goal.elbow", "must be one of up | down, got 'left'"));
  EXPECT_TRUE(refused(with(kThreeLinks, goal, "goal: {orientation: 0, elbow: up}"), 9, "goal.position", "missing"));
}

TEST(SceneRefused, JointsAndPoseTogether) {
  EXPECT_TRUE(
      refused(with(kThreeLinks, "goal: {joints: [2.1, 0.6, 1.5]}", "goal: {joints: [2.1, 0.6, 1.5], elbow: up}"), 9,
              "goal.elbow", "give joints or a pose, not both"));
}

TEST(SceneRefused, NeitherJointsNorPose) {
  EXPECT_TRUE(refused(with(kMinimal, "goal: {joints: [1.5]}", "goal: {}"), 10, "goal", "expected joints"));
  EXPECT_TRUE(
      refused(with(kMinimal, "goal: {joints: [1.5]}", "goal: [1.5]"), 10, "goal", "expected a map, got a list"));
}

// --- refusals: planner

::testing::AssertionResult planner_refused(std::string_view setting, std::string_view key, std::string_view problem) {
  return refused(std::string(kMinimal) + "planner:\n  " + std::string(setting) + "\n", 12,
                 "planner." + std::string(key), problem);
}

TEST(SceneRefused, PopulationTooSmallOrNotInteger) {
  EXPECT_TRUE(planner_refused("population: 1", "population", "must be an integer >= 2, got 1"));
  EXPECT_TRUE(planner_refused("population: 2.5", "population", "expected an integer, got 2.5"));
  EXPECT_TRUE(planner_refused("population: 1e12", "population", "too large"));
}

TEST(SceneRefused, GenerationsBelowOne) {
  EXPECT_TRUE(planner_refused("path_generations: 0", "path_generations", "must be an integer >= 1"));
  EXPECT_TRUE(planner_refused("trajectory_generations: -5", "trajectory_generations", "must be an integer >= 1"));
  EXPECT_TRUE(planner_refused("trajectory_generations: 10.5", "trajectory_generations", "expected an integer"));
}

TEST(SceneRefused, MutationRateOutsideUnitInterval) {
  EXPECT_TRUE(planner_refused("mutation_rate: 1.01", "mutation_rate", "must be in [0, 1]"));
  EXPECT_TRUE(planner_refused("mutation_rate: -0.1", "mutation_rate", "must be in [0, 1]"));
}

TEST(SceneRefused, SelectionRateKeepsTooFewOrTooMany) {
  EXPECT_TRUE(planner_refused("selection_rate: 1.5", "selection_rate", "must be in [0, 1]"));
  EXPECT_TRUE(planner_refused("selection_rate: 0.01", "selection_rate", "must keep at least 1"));
  EXPECT_TRUE(planner_refused("selection_rate: 1", "selection_rate", "at most population - 1"));
  EXPECT_TRUE(planner_refused("{population: 4, selection_rate: 0.9}", "selection_rate", "keeps 3.6 of 4"));
  EXPECT_NO_THROW(parse_scene(std::string(kMinimal) + "planner: {population: 2, selection_rate: 0.5}", "t.yaml"));
}

TEST(SceneRefused, CoefficientRangeReversed) {
  EXPECT_TRUE(planner_refused("coefficient_range: [100, -100]", "coefficient_range", "lower end must be below"));
  EXPECT_TRUE(planner_refused("coefficient_range: [5, 5]", "coefficient_range", "lower end must be below"));
}

TEST(SceneRefused, DurationRangeNegativeOrReversed) {
  EXPECT_TRUE(planner_refused("duration_range: [-1, 10]", "duration_range", "lower end must be >= 0"));
  EXPECT_TRUE(planner_refused("duration_range: [10, 1]", "duration_range", "lower end must be below"));
}

TEST(SceneRefused, TorqueWeightOutsideUnitInterval) {
  EXPECT_TRUE(planner_refused("torque_weight: 2", "torque_weight", "must be in [0, 1]"));
}

TEST(SceneRefused, TooFewSamples) {
  EXPECT_TRUE(planner_refused("samples: 2", "samples", "must be an integer >= 3"));
  EXPECT_TRUE(planner_refused("samples: 50.5", "samples", "expected an integer"));
}

TEST(SceneRefused, SeedNotANonNegativeInteger) {
  EXPECT_TRUE(planner_refused("seed: -1", "seed", "must be a non-negative integer"));
  EXPECT_TRUE(planner_refused("seed: 1.5", "seed", "must be a non-negative integer"));
  EXPECT_TRUE(planner_refused("seed: abc", "seed", "expected a number"));
}

TEST(SceneRefused, UnknownDurationSearch) {
  EXPECT_TRUE(planner_refused("duration_search: fast", "duration_search", "must be one of ga | exact, got 'fast'"));
}

TEST(SceneRefused, PlannerNotAMap) {
  EXPECT_TRUE(refused(std::string(kMinimal) + "planner: [1, 2]\n", 11, "planner", "expected a map, got a list"));
}

TEST(SceneRefused, EmptyName) {
  EXPECT_TRUE(refused("name: \"\"\n" + std::string(kMinimal), 1, "name", "must not be empty"));
  EXPECT_TRUE(refused("name: [a]\n" + std::string(kMinimal), 1, "name", "expected text, got a list"));
}

TEST(SceneRefused, BadOptimizerSettings) {
  EXPECT_TRUE(planner_refused("optimizer: ga", "optimizer",
                              "must be one of structured | cmaes | sade | de | pso | paper-ga, got 'ga'"));
  EXPECT_TRUE(planner_refused("evaluations: 0", "evaluations", "must be an integer >= 1, got 0"));
  EXPECT_TRUE(planner_refused("optimizer_population: 6", "optimizer_population", "must be an integer >= 7, got 6"));
  EXPECT_TRUE(planner_refused("lanes: 0", "lanes", "must be an integer >= 1, got 0"));
  EXPECT_TRUE(planner_refused("min_clearance: -0.01", "min_clearance", "must be >= 0, got -0.01"));
}

TEST(Scene, OptimizerSettingsRead) {
  const Scene s = parse_scene(std::string(kMinimal) +
                                  "planner: {optimizer: paper-ga, evaluations: 500, optimizer_population: 12, "
                                  "lanes: 3, min_clearance: 0.02}\n",
                              "x.yaml");
  EXPECT_EQ(s.options.path.optimizer, Optimizer::paper_ga);
  EXPECT_EQ(s.options.path.evaluations, 500);
  EXPECT_EQ(s.options.path.population, 12);
  EXPECT_EQ(s.options.path.lanes, 3);
  EXPECT_EQ(s.options.path.min_clearance, 0.02);
  for (Optimizer k : {Optimizer::structured, Optimizer::cmaes, Optimizer::sade, Optimizer::de, Optimizer::pso})
    EXPECT_EQ(parse_scene(std::string(kMinimal) + "planner: {optimizer: " + to_string(k) + "}\n", "x.yaml")
                  .options.path.optimizer,
              k);
}

}  // namespace
}  // namespace heptaplan
