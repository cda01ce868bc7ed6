// What a failed plan says stood in the way (core/certify/obstruction.hpp): the contacts and
// joint excursions of the closest candidate, checked against geometry computed here, in
// result.json and round trip, and in the CLI's summary.
#include "core/certify/obstruction.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "report/figures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace heptaplan;

namespace {

// Link 1 must sweep from 0.3 to 2.1 rad, and joint 1's range [0, 2 pi] forbids going round the
// other way: it crosses the circle's centre (0.2 m out at 1.2 rad) whatever the path. Link 2
// (from 0.3 m out, turned 0.5 rad further) never comes near it, nor the far polygon. The circle
// is listed first: obstacles[0]. No path exists, so RRTConnect (path: auto, after one
// polynomial) searches for its whole share of the time limit: 1 s keeps that share short.
const char* const kCrossing = R"(name: crossing
robot:
  links:
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - circle: {center: [0.07247155089533471, 0.18640781719344527], radius: 0.04}
  - polygon: [[-0.9, -0.9], [-0.8, -0.9], [-0.8, -0.8]]
start: {joints: [0.3, 0.5]}
goal: {joints: [2.1, 0.5]}
planner: {evaluations: 1, time_limit: 1}
)";
const Vec2 kCentre(0.2 * std::cos(1.2), 0.2 * std::sin(1.2));
constexpr double kRadius = 0.04;

// Distance from c to the segment a b, by projection (written here, not the library's).
double point_segment(const Vec2& c, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((c - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - c).norm();
}

// How deep link 1 (from the base at the origin, 0.3 m) is in the circle at r.
double link1_depth(const JointPath& path, double r, const Vec2& centre, double radius) {
  const double q = path.value(0, r);
  return radius - point_segment(centre, Vec2::Zero(), 0.3 * Vec2(std::cos(q), std::sin(q)));
}

Result planned_crossing() {
  const Scene scene = parse_scene(kCrossing, "crossing");
  return plan(scene.problem, scene.options);
}

}  // namespace

TEST(Obstruction, TheSceneKeepsItsObstaclesListOrder) {
  const Scene scene = parse_scene(kCrossing, "crossing");
  EXPECT_EQ(scene.problem.world.listed(true, 0), 0);
  EXPECT_EQ(scene.problem.world.listed(false, 0), 1);
  World code;  // built in code: polygons first, then circles
  code.polygons.resize(2), code.circles.resize(1);
  EXPECT_EQ(code.listed(true, 0), 2);
  EXPECT_EQ(code.listed(false, 1), 1);
}

// A 1-link arm on the straight quintic: the tip dips 0.03 m into a circle 0.32 m out at 1.0 rad;
// the deepest point is where the link points at its centre.
TEST(Obstruction, DeepestContactMatchesBruteForceGeometry) {
  Problem problem;
  Link link;
  link.length = 0.3;
  problem.robot.links = {link};
  problem.start = {0.3};
  problem.goal = {2.1};
  const Vec2 centre = 0.32 * Vec2(std::cos(1.0), std::sin(1.0));
  problem.world.circles = {Circle{centre, 0.05}};
  const JointPath path = JointPath::from_genes(problem.start, problem.goal, std::vector<double>{3.0, -1.0});
  const Obstruction o = find_obstruction(problem, Options{}, path);
  ASSERT_EQ(o.contacts.size(), 1u);
  const Contact& c = o.contacts[0];
  EXPECT_EQ(c.link, 1);
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_TRUE(c.circle);
  EXPECT_NEAR(c.depth, link1_depth(path, c.r, centre, 0.05), 1e-12);
  double best = -1, at = 0;
  for (int i = 0; i <= 200000; ++i)
    if (const double r = i / 200000.0, d = link1_depth(path, r, centre, 0.05); d > best) best = d, at = r;
  EXPECT_NEAR(c.r, at, 1e-3);
  EXPECT_NEAR(c.depth, best, 1e-9);
  EXPECT_NEAR(c.depth, 0.03, 1e-9);  // the link points at the centre there: 0.05 - (0.32 - 0.3)
  EXPECT_NEAR(path.value(0, c.r), 1.0, 1e-5);
  EXPECT_TRUE(o.excursions.empty());
}

TEST(Obstruction, JointExcursionIsTheExactOvershoot) {
  Problem problem;
  Link link;
  link.length = 0.3;
  link.joint_max = 2.5;
  problem.robot.links = {link};
  problem.start = {0.3};
  problem.goal = {2.1};
  const JointPath path = JointPath::from_genes(problem.start, problem.goal, std::vector<double>{-100.0, 0.0});
  const double hi = path.range(0).second;
  ASSERT_GT(hi, 2.5 + 1e-3);
  const Obstruction o = find_obstruction(problem, Options{}, path);
  ASSERT_EQ(o.excursions.size(), 1u);
  EXPECT_EQ(o.excursions[0].joint, 1);
  EXPECT_TRUE(o.excursions[0].above);
  EXPECT_NEAR(o.excursions[0].excess, hi - 2.5, 1e-10);
  EXPECT_NEAR(path.value(0, o.excursions[0].r), hi, 1e-10);
  const std::vector<std::string> advice = obstruction_advice(Options{}, o, false);
  EXPECT_NE(advice.front().find("joint_limits"), std::string::npos) << advice.front();
}

TEST(Obstruction, AFailedPlanNamesTheLinkAndObstacleItCrosses) {
  const Result r = planned_crossing();
  ASSERT_EQ(r.status, Status::no_collision_free_path);
  ASSERT_TRUE(r.path.obstruction);
  const Obstruction& o = *r.path.obstruction;
  ASSERT_TRUE(o.closest);
  ASSERT_FALSE(o.contacts.empty());
  const Contact& c = o.contacts.front();
  EXPECT_EQ(c.link, 1);
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_TRUE(c.circle);
  for (const Contact& other : o.contacts) EXPECT_EQ(other.link, 1) << "link 2 never reaches the circle";
  EXPECT_NEAR(c.depth, link1_depth(*o.closest, c.r, kCentre, kRadius), 1e-12);
  // Every crossing of 1.2 rad is as deep (the radius): r must be near one of the deepest points.
  double best = -1;
  std::vector<double> depth(200001);
  for (std::size_t i = 0; i < depth.size(); ++i)
    best = std::max(best, depth[i] = link1_depth(*o.closest, i / 200000.0, kCentre, kRadius));
  // At least as deep as every point of the fine grid, which misses the crossing by up to 2.5e-6 in r.
  EXPECT_GE(c.depth, best - 1e-12);
  EXPECT_NEAR(c.depth, best, 1e-5);
  EXPECT_NEAR(c.depth, kRadius, 1e-9);
  bool near = false;
  for (std::size_t i = 0; i < depth.size(); ++i)
    near = near || (depth[i] > best - 1e-5 && std::abs(i / 200000.0 - c.r) < 1e-3);
  EXPECT_TRUE(near) << c.r;
  ASSERT_FALSE(o.advice.empty());
  EXPECT_NE(o.advice.front().find("link 1 enters obstacles[0] (circle) by 40.0 mm"), std::string::npos)
      << o.advice.front();
  EXPECT_NE(o.advice.front().find("planner.path: pieces"), std::string::npos);
  EXPECT_NE(o.advice.back().find("planner.evaluations"), std::string::npos);
}

TEST(Obstruction, ResultJsonCarriesItAndReadsItBack) {
  const Scene scene = parse_scene(kCrossing, "crossing");
  const Result r = plan(scene.problem, scene.options);
  ASSERT_TRUE(r.path.obstruction);
  const nlohmann::json j = nlohmann::json::parse(to_json(r));
  ASSERT_TRUE(j.contains("obstruction"));
  const nlohmann::json& first = j["obstruction"]["contacts"][0];
  EXPECT_EQ(first["link"], 1);
  EXPECT_EQ(first["obstacle"], 0);
  EXPECT_EQ(first["kind"], "circle");
  EXPECT_EQ(j["obstruction"]["closest"]["coefficients"].size(), 2u);

  const Result back = from_json(to_json(r), scene.problem);
  ASSERT_TRUE(back.path.obstruction);
  const Obstruction &a = *r.path.obstruction, &b = *back.path.obstruction;
  ASSERT_EQ(b.contacts.size(), a.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(b.contacts[i].link, a.contacts[i].link);
    EXPECT_EQ(b.contacts[i].obstacle, a.contacts[i].obstacle);
    EXPECT_EQ(b.contacts[i].circle, a.contacts[i].circle);
    EXPECT_EQ(b.contacts[i].depth, a.contacts[i].depth);
    EXPECT_EQ(b.contacts[i].r, a.contacts[i].r);
  }
  EXPECT_EQ(b.excursions.size(), a.excursions.size());
  EXPECT_EQ(b.advice, a.advice);
  ASSERT_TRUE(b.closest);
  EXPECT_EQ(b.closest->joints(), a.closest->joints());
  EXPECT_EQ(to_json(back), to_json(r)) << "written again, the same bytes";

  nlohmann::json bad = j;
  bad["obstruction"]["contacts"][0]["obstacle"] = 7;
  EXPECT_THROW(
      {
        try {
          from_json(bad.dump(), scene.problem, "bad.json");
        } catch (const ResultError& e) {
          EXPECT_NE(std::string(e.what()).find("obstruction.contacts[0].obstacle"), std::string::npos) << e.what();
          throw;
        }
      },
      ResultError);
}

TEST(Obstruction, ASuccessHasNone) {
  const Scene scene = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/free_space.yaml");
  const Result r = plan(scene.problem, scene.options);
  ASSERT_TRUE(r.success());
  EXPECT_FALSE(r.path.obstruction);
  EXPECT_FALSE(nlohmann::json::parse(to_json(r)).contains("obstruction"));
}

TEST(Obstruction, TheCliSaysWhatStoodInTheWayAndExitsOne) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("heptaplan_obstruction_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "crossing.yaml") << kCrossing;
  const std::string command = std::string(HEPTAPLAN_CLI) + " plan " + (dir / "crossing.yaml").string() + " -o " +
                              (dir / "out").string() + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int raw = pclose(pipe);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1) << out;
  EXPECT_NE(out.find("  obstruction link 1 enters obstacles[0] (circle) by 40.0 mm at r = "), std::string::npos) << out;
  EXPECT_NE(out.find("  try       link 1 enters"), std::string::npos) << out;
  EXPECT_NE(out.find("  try       raise planner.evaluations"), std::string::npos) << out;
}

// The motion figure draws the closest candidate at its deepest contact: link 1 through the
// circle's centre, so the contact's ring sits on the centre; report.html lists it and the advice,
// and a result read back from result.json draws the same bytes.
TEST(Obstruction, TheReportDrawsAndListsIt) {
  const Scene scene = parse_scene(kCrossing, "crossing");
  Result r = plan(scene.problem, scene.options);
  r.timing = {};
  const std::string svg = to_svg(motion_figure(scene.problem, r));
  EXPECT_NE(svg.find("obstruction-arm"), std::string::npos);
  EXPECT_NE(svg.find("obstruction-obstacle"), std::string::npos);
  const auto centre_of = [&](const std::string& role) {
    const std::size_t at = svg.find("class=\"" + role + "\"");
    EXPECT_NE(at, std::string::npos) << role;
    const std::size_t start = svg.rfind('<', at), end = svg.find('>', at);
    const std::string tag = svg.substr(start, end - start);
    const auto number = [&](const char* name) {
      const std::size_t p = tag.find(std::string(" ") + name + "=\"");
      EXPECT_NE(p, std::string::npos) << tag;
      return std::stod(tag.substr(p + std::strlen(name) + 3));
    };
    return std::pair{number("cx"), number("cy")};
  };
  const auto [cx, cy] = centre_of("obstruction-contact");
  const auto [ox, oy] = centre_of("obstruction-obstacle");
  EXPECT_NEAR(cx, ox, 1.5);
  EXPECT_NEAR(cy, oy, 1.5);
  const std::string page = report_html(scene.problem, r);
  EXPECT_NE(page.find("<ul class=\"obstruction\""), std::string::npos);
  EXPECT_NE(page.find("<li>link 1 enters obstacles[0] (circle) by 40.0 mm"), std::string::npos);
  EXPECT_NE(page.find("<li>Try: raise planner.evaluations"), std::string::npos);

  const Result back = from_json(to_json(r), scene.problem);
  EXPECT_EQ(to_svg(motion_figure(scene.problem, back)), svg);
  EXPECT_EQ(report_html(scene.problem, back), page);
}

// Every search keeps a closest candidate when it fails: the pagmo lanes their best-ranked
// champion, the paper's GA its best (or the last candidate its certificate refused).
TEST(Obstruction, EverySearchKeepsAClosestCandidate) {
  for (const Optimizer optimizer : {Optimizer::paper_ga, Optimizer::sade, Optimizer::cmaes}) {
    Scene scene = parse_scene(kCrossing, "crossing");
    scene.options.path.optimizer = optimizer;
    scene.options.path.evaluations = 200;
    scene.options.path.generations = 5;
    const Result r = plan(scene.problem, scene.options);
    ASSERT_EQ(r.status, Status::no_collision_free_path) << to_string(optimizer);
    ASSERT_TRUE(r.path.obstruction) << to_string(optimizer);
    const Obstruction& o = *r.path.obstruction;
    ASSERT_TRUE(o.closest) << to_string(optimizer);
    EXPECT_FALSE(o.contacts.empty() && o.excursions.empty()) << to_string(optimizer);
    for (const Contact& c : o.contacts) {
      EXPECT_EQ(c.obstacle, 0) << to_string(optimizer) << ": only the circle is in reach";
      if (c.link == 1) {
        EXPECT_NEAR(c.depth, link1_depth(*o.closest, c.r, kCentre, kRadius), 1e-12) << to_string(optimizer);
      }
    }
    EXPECT_FALSE(o.advice.empty());
  }
}
