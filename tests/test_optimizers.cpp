// The feasibility-rule optimizers end to end on the bundled scenes: every success verifies,
// the default is at least as short as the paper's mode, threads change nothing, and
// min_clearance is kept and checked.
#include "heptaplan/planner.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/study.hpp"  // median
#include "heptaplan/verify.hpp"

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>
#include "sweep.hpp"
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>
#include <tuple>

using namespace heptaplan;

namespace {

const char* const kScenes[] = {"paper_case_1", "paper_case_2", "paper_case_3", "free_space", "vertical_plane", "five_links"};

Scene bundled(const std::string& name, std::uint64_t seed, Optimizer optimizer) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  s.planner.seed = seed;
  s.planner.optimizer = optimizer;
  return s;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(result_json(r));
  j.erase("timing");
  return j.dump();
}

class EveryOptimizer : public ::testing::TestWithParam<std::tuple<Optimizer, const char*>> {};

}  // namespace

TEST_P(EveryOptimizer, EverySuccessOfSeedsOneToTwentyVerifies) {
  const auto [optimizer, scene] = GetParam();
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= sweep_seeds(20); ++seed) {
    const Scene s = bundled(scene, seed, optimizer);
    const Result r = plan(s);
    if (!r.success()) continue;
    ++successes;
    EXPECT_EQ(r.path_violation, 0.0);
    const Verification v = verify(s, parse_result(result_json(r), "result.json"));
    for (const Check& c : v.checks) EXPECT_TRUE(c.passed) << scene << " seed " << seed << ": " << c.name << " " << c.detail;
  }
  EXPECT_GT(successes, 0) << scene;
}

INSTANTIATE_TEST_SUITE_P(Bundled, EveryOptimizer,
                         ::testing::Combine(::testing::Values(Optimizer::sade, Optimizer::de, Optimizer::cmaes, Optimizer::pso),
                                            ::testing::ValuesIn(kScenes)),
                         [](const auto& info) {
                           return std::string(to_string(std::get<0>(info.param))) + "_" + std::get<1>(info.param);
                         });

TEST(DefaultOptimizer, SolvesEveryPaperCaseAndIsAtLeastAsShortAsThePapersMode) {
  // 40 seeds: the paper mode's median is over its successes only (its lucky runs), and over
  // 20 seeds of case 1 the two medians lie within 1% of each other.
  if (kSanitized) GTEST_SKIP() << "a statistical claim: the normal build checks it";
  for (const char* scene : {"paper_case_1", "paper_case_2", "paper_case_3"}) {
    std::vector<double> paper, ours;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const Result p = plan(bundled(scene, seed, Optimizer::paper_ga));
      if (p.success()) paper.push_back(p.path_fitness);
      Scene s = bundled(scene, seed, Optimizer::paper_ga);
      s.planner.optimizer = PlannerOptions{}.optimizer;
      const Result r = plan(s);
      EXPECT_TRUE(r.success()) << scene << " seed " << seed;
      if (r.success()) ours.push_back(r.path_fitness);
    }
    ASSERT_FALSE(paper.empty()) << scene;
    EXPECT_GE(median(ours), median(paper)) << scene << ": median fitness over the successes";
    std::printf("%s: median fitness %.5f (default, %zu/40) vs %.5f (paper mode, %zu/40)\n", scene, median(ours),
                ours.size(), median(paper), paper.size());
  }
}

TEST(DefaultOptimizer, TheSameResultOnAnyNumberOfThreads) {
  Scene s = bundled("five_links", 3, Optimizer::sade);
  s.planner.lanes = 4;
  s.planner.evaluations = 2000;
  std::string first;
  for (std::size_t threads : {1u, 2u, 4u}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const std::string r = without_timing(plan(s));
    if (first.empty()) first = r;
    EXPECT_EQ(r, first) << threads << " threads";
  }
}

TEST(MinClearance, IsKeptCertifiedAndVerified) {
  Scene s = bundled("paper_case_3", 1, Optimizer::sade);
  s.planner.min_clearance = 0.01;
  const Result r = plan(s);
  ASSERT_TRUE(r.success());
  ASSERT_TRUE(r.clearance);
  EXPECT_GE(*r.clearance, 0.01);
  EXPECT_TRUE(verify(s, parse_result(result_json(r), "result.json")).passed());
  // The same result checked against a larger margin than it keeps fails verification.
  Scene stricter = s;
  stricter.planner.min_clearance = *r.clearance + 0.01;
  EXPECT_FALSE(verify(stricter, parse_result(result_json(r), "result.json")).passed());
}

TEST(DefaultOptimizer, AnUnsolvableSceneFailsWithItsLeastViolation) {
  // One link turning from 0 to 2 rad within [0, 2 pi] must sweep past the disc at 1 rad.
  Scene s;
  s.name = "blocked";
  Link l;
  l.length = 1.0;
  l.mass = 1.0;
  l.max_velocity = l.max_acceleration = l.max_jerk = l.max_torque = 10.0;
  s.robot.links.push_back(l);
  s.world.circles.push_back({Vec2(0.5 * std::cos(1.0), 0.5 * std::sin(1.0)), 0.05});
  s.start = {0.0};
  s.goal = {2.0};
  s.planner.evaluations = 1000;
  const Result r = plan(s);
  EXPECT_EQ(r.status, Status::no_collision_free_path);
  ASSERT_TRUE(r.path_violation);
  EXPECT_GT(*r.path_violation, 0.0);
  // Without a certified path the lane spends eight budgets, plus at most one population.
  EXPECT_GE(r.path_evaluations, 8000);
  EXPECT_LT(r.path_evaluations, 8100);
}
