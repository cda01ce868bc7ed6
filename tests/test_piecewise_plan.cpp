// planner.path and via points: the scene keys and their refusals, auto planning exactly as
// single where one polynomial succeeds, pieces (OMPL's waypoints made a C3 chain) where it does
// not, certified, verified and reproducible, and a path through the user's via points.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"
#include "sweep.hpp"
#include "test_texts.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <utility>

using namespace heptaplan;

namespace {

using test_texts::kThreeLinks;

std::string with_via(std::string_view via, std::string_view planner = "") {
  std::string text(kThreeLinks);
  text.insert(text.find("goal:"), std::string(via));
  return text + std::string(planner);
}

std::string refusal(const std::string& text) {
  try {
    parse_scene(text, "test.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

// result.json without what may differ between equal plans: timings, and the path family key.
std::string canonical(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(to_json(r));
  j.erase("timing");
  j["settings"].erase("path");
  return j.dump();
}

Scene bundled(const std::string& name) { return load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/" + name); }

}  // namespace

TEST(Via, ParsedInOrderAndRefusedWithFileLineAndKey) {
  const Scene s =
      parse_scene(with_via("via:\n  - {joints: [1.0, 1.0, 1.0]}\n  - {joints: [1.5, 0.8, 1.2]}\n"), "t.yaml");
  ASSERT_EQ(s.problem.via.size(), 2u);
  EXPECT_EQ(s.problem.via[1], (std::vector<double>{1.5, 0.8, 1.2}));
  // Line 9 holds the first via point.
  EXPECT_NE(refusal(with_via("via:\n  - {joints: [1.0, 1.0]}\n")).find("test.yaml:10: via[0].joints: expected 3"),
            std::string::npos)
      << refusal(with_via("via:\n  - {joints: [1.0, 1.0]}\n"));
  EXPECT_NE(refusal(with_via("via:\n  - {joints: [1.0, 7.0, 1.0]}\n")).find("outside the joint limits"),
            std::string::npos);
  // The circle at (0, 0.6) sits on link 1 at theta_1 = pi / 2.
  EXPECT_NE(refusal(with_via("via:\n  - {joints: [1.5707963, 0.0, 0.0]}\n")).find("via[0]: the arm collides"),
            std::string::npos)
      << refusal(with_via("via:\n  - {joints: [1.5707963, 0.0, 0.0]}\n"));
  EXPECT_NE(refusal(with_via("via: {joints: [1, 1, 1]}\n")).find("via: expected a list"), std::string::npos);
  const std::string single = refusal(with_via("via:\n  - {joints: [1.0, 1.0, 1.0]}\n", "planner: {path: single}\n"));
  EXPECT_NE(single.find("planner.path: 'single' cannot pass through"), std::string::npos) << single;
  const std::string paper =
      refusal(with_via("via:\n  - {joints: [1.0, 1.0, 1.0]}\n", "planner: {optimizer: paper-ga}\n"));
  EXPECT_NE(paper.find("planner.optimizer: paper-ga plans one polynomial"), std::string::npos) << paper;
  // Asked for explicitly, pieces pass through them whatever the optimizer (it plans no pieces).
  EXPECT_EQ(
      refusal(with_via("via:\n  - {joints: [1.0, 1.0, 1.0]}\n", "planner: {optimizer: paper-ga, path: pieces}\n")),
      "accepted");
  EXPECT_NE(refusal(std::string(kThreeLinks) + "planner: {path: spline}\n").find("planner.path: must be one of"),
            std::string::npos);
}

TEST(PathFamily, AutoIsSingleWhereOnePolynomialSucceeds) {
  for (const char* name : {"examples/paper_case_1.yaml", "examples/five_links.yaml"})
    for (std::uint64_t seed : {1u, 2u}) {
      Scene s = bundled(name);
      s.options.seed = seed;
      s.options.path.family = PathFamily::automatic;
      const Result automatic = plan(s.problem, s.options);
      s.options.path.family = PathFamily::single;
      const Result single = plan(s.problem, s.options);
      ASSERT_TRUE(single.success()) << name;
      EXPECT_EQ(automatic.path.family, PathFamily::single);
      EXPECT_EQ(canonical(automatic), canonical(single)) << name << " seed " << seed;
    }
}

TEST(PathFamily, PiecesWhereOnePolynomialFailsCertifiedVerifiedAndReproducible) {
  Scene s = bundled("tests/scenes/winding.yaml");  // its straight quintic collides; structured finds no path
  s.options.path.family = PathFamily::single;
  ASSERT_FALSE(plan(s.problem, s.options).success());
  s.options.path.family = PathFamily::automatic;
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success()) << to_json(r);
  EXPECT_EQ(r.path.family, PathFamily::pieces);
  ASSERT_TRUE(r.path.path && r.path.path->piecewise());
  EXPECT_EQ(path_defect(*r.path.path, s.problem.robot.dof()), "");
  EXPECT_GT(r.path.single_evaluations, 0);
  const Verification v = verify(s.problem, r);
  for (const Check& c : v.checks) EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
  EXPECT_EQ(canonical(plan(s.problem, s.options)), canonical(r));  // same seed, same bits
  // Read back from result.json, it verifies the same.
  const Result back = from_json(to_json(r), s.problem);
  EXPECT_TRUE(verify(s.problem, back).passed());
}

// With a second thread auto searches for pieces beside the single polynomial (plan.cpp,
// PiecesBeside), from 5 ms into the first try: taken on winding, where one polynomial fails;
// begun and then cancelled on paper case 2, where it succeeds after ~10 ms. The same bits either
// way as on one thread.
TEST(PathFamily, TheSameResultWithAndWithoutASecondThread) {
  const std::pair<const char*, PathFamily> cases[] = {{"tests/scenes/winding.yaml", PathFamily::pieces},
                                                      {"examples/paper_case_2.yaml", PathFamily::single}};
  for (const auto& [name, family] : cases) {
    Scene s = bundled(name);
    s.options.path.family = PathFamily::automatic;
    std::string first;
    for (std::size_t threads : {1u, 2u, 1u, 2u}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      const Result r = plan(s.problem, s.options);
      ASSERT_TRUE(r.success()) << name;
      EXPECT_EQ(r.path.family, family) << name;
      if (first.empty()) first = canonical(r);
      EXPECT_EQ(canonical(r), first) << name << ", " << threads << " threads";
    }
  }
}

TEST(PathFamily, AutoGivesOnePolynomialHalfTheTimeLimitThenPieces) {
  Scene s = bundled("tests/scenes/winding.yaml");
  s.options.path.evaluations = 1000000;  // one polynomial searches until its time is up (67,000 evaluations in 2 s)
  s.options.time_limit = kSanitized ? 8.0 : 2.0;  // half for it, half left for the pieces (~0.05 s)
  s.options.path.family = PathFamily::automatic;
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success()) << to_json(r);
  EXPECT_EQ(r.path.family, PathFamily::pieces);
  EXPECT_TRUE(r.path.single_cut_short);
  EXPECT_FALSE(r.time_limit_reached);  // only the first try's half was used up
  EXPECT_GT(r.timing.total_seconds, 0.5 * s.options.time_limit);
  EXPECT_EQ(nlohmann::json::parse(to_json(r))["path"].value("single_cut_short", false), true);
  EXPECT_TRUE(from_json(to_json(r), s.problem).path.single_cut_short);
  // Without the cut nothing is said.
  s.options.path.evaluations = 0;
  s.options.time_limit = 60;
  const Result full = plan(s.problem, s.options);
  ASSERT_TRUE(full.success());
  EXPECT_FALSE(full.path.single_cut_short);
  EXPECT_FALSE(nlohmann::json::parse(to_json(full))["path"].contains("single_cut_short"));
}

TEST(PathFamily, ThroughTheUsersViaPointsAtKnots) {
  Scene s = bundled("examples/paper_case_1.yaml");
  // A configuration on the way that one polynomial takes, off the straight line: free, and reachable.
  const Result first = plan(s.problem, s.options);
  ASSERT_TRUE(first.success());
  std::vector<double> via(3);
  first.path.path->evaluate(0.4, 0, via);
  s.problem.via = {via};
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success()) << to_json(r);
  ASSERT_TRUE(r.path.path->piecewise());
  bool passed = false;
  for (double knot : r.path.path->knots()) {
    bool here = true;
    for (int k = 0; k < 3; ++k) here = here && std::abs(r.path.path->value(k, knot) - s.problem.via[0][k]) < 1e-12;
    passed = passed || here;
  }
  EXPECT_TRUE(passed);
  EXPECT_TRUE(verify(s.problem, r).passed());
  s.options.path.family = PathFamily::single;
  EXPECT_THROW(plan(s.problem, s.options), std::invalid_argument);
}

// plan() refuses a bad via point of a Problem made in code (no scene file to name), saying which.
TEST(PathFamily, PlanNamesTheViaPointItRefuses) {
  Scene s = parse_scene(std::string(kThreeLinks), "t.yaml");  // its via points above: free, and colliding
  const auto refusal = [&](std::vector<std::vector<double>> via) {
    s.problem.via = std::move(via);
    try {
      (void)plan(s.problem, s.options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::vector<double> free = {1.0, 1.0, 1.0};
  EXPECT_EQ(refusal({free, {1.0, 1.0}}), "plan: via point 1 needs one angle per link");
  EXPECT_EQ(refusal({free, free, {1.0, 7.0, 1.0}}), "plan: via point 2: joint 1 is outside the joint limits");
  EXPECT_EQ(refusal({{1.5707963, 0.0, 0.0}}), "plan: via point 0: the arm collides with an obstacle there");
}
