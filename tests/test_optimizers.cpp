// The feasibility-rule optimizers end to end on the bundled scenes: every success verifies,
// the default is at least as short as the paper's mode, threads change nothing, and
// min_clearance is kept and checked.
#include "core/math/statistics.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>
#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

using namespace heptaplan;

namespace {

const char* const kScenes[] = {"paper_case_1", "paper_case_2",   "paper_case_3",
                               "free_space",   "vertical_plane", "five_links"};

Scene bundled(const std::string& name, std::uint64_t seed, Optimizer optimizer) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  s.options.seed = seed;
  s.options.path.optimizer = optimizer;
  return s;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(to_json(r));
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
    const Result r = plan(s.problem, s.options);
    if (!r.success()) continue;
    ++successes;
    EXPECT_EQ(r.path.violation, 0.0);
    const Verification v = verify(s.problem, from_json(to_json(r), s.problem));
    for (const Check& c : v.checks)
      EXPECT_TRUE(c.passed) << scene << " seed " << seed << ": " << c.name << " " << c.detail;
  }
  EXPECT_GT(successes, 0) << scene;
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, EveryOptimizer,
    ::testing::Combine(::testing::Values(Optimizer::sade, Optimizer::de, Optimizer::cmaes, Optimizer::pso),
                       ::testing::ValuesIn(kScenes)),
    [](const auto& info) { return std::string(to_string(std::get<0>(info.param))) + "_" + std::get<1>(info.param); });

TEST(DefaultOptimizer, SolvesEveryPaperCaseAndIsAtLeastAsShortAsThePapersMode) {
  // 40 seeds: the paper mode's median is over its successes only (its lucky runs), and over
  // 20 seeds of case 1 the two medians lie within 1% of each other.
  if (kSanitized) GTEST_SKIP() << "a statistical claim: the normal build checks it";
  for (const char* scene : {"paper_case_1", "paper_case_2", "paper_case_3"}) {
    std::vector<double> paper, ours;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      Scene s = bundled(scene, seed, Optimizer::paper_ga);
      const Result p = plan(s.problem, s.options);
      if (p.success()) paper.push_back(p.path.fitness);
      s.options.path.optimizer = Options{}.path.optimizer;
      const Result r = plan(s.problem, s.options);
      EXPECT_TRUE(r.success()) << scene << " seed " << seed;
      if (r.success()) ours.push_back(r.path.fitness);
    }
    ASSERT_FALSE(paper.empty()) << scene;
    using statistics::median;
    EXPECT_GE(median(ours), median(paper)) << scene << ": median fitness over the successes";
    std::printf("%s: median fitness %.5f (default, %zu/40) vs %.5f (paper mode, %zu/40)\n", scene, median(ours),
                ours.size(), median(paper), paper.size());
  }
}

TEST(DefaultOptimizer, TheSameResultOnAnyNumberOfThreads) {
  Scene s = bundled("five_links", 3, Optimizer::sade);
  s.options.path.lanes = 4;
  s.options.path.evaluations = 2000;
  std::string first;
  for (std::size_t threads : {1u, 2u, 4u}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const std::string r = without_timing(plan(s.problem, s.options));
    if (first.empty()) first = r;
    EXPECT_EQ(r, first) << threads << " threads";
  }
}

TEST(MinClearance, IsKeptCertifiedAndVerified) {
  Scene s = bundled("paper_case_3", 1, Optimizer::sade);
  s.options.path.min_clearance = 0.01;
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success());
  ASSERT_TRUE(r.certificates.clearance);
  EXPECT_GE(*r.certificates.clearance, 0.01);
  EXPECT_TRUE(verify(s.problem, from_json(to_json(r), s.problem)).passed());
  // verify checks the margin the result's settings claim: a result whose file claims a larger
  // margin than its path keeps fails verification.
  nlohmann::json stricter = nlohmann::json::parse(to_json(r));
  stricter["settings"]["min_clearance"] = *r.certificates.clearance + 0.01;
  const Result overclaimed = from_json(stricter.dump(), s.problem);
  ASSERT_EQ(overclaimed.options.path.min_clearance, *r.certificates.clearance + 0.01);
  EXPECT_FALSE(verify(s.problem, overclaimed).passed());
}

TEST(DefaultOptimizer, AnUnsolvableSceneFailsWithItsLeastViolation) {
  // One link turning from 0 to 2 rad within [0, 2 pi] must sweep past the disc at 1 rad.
  Problem s;
  s.name = "blocked";
  Link l;
  l.length = 1.0;
  l.mass = 1.0;
  l.max_velocity = l.max_acceleration = l.max_jerk = l.max_torque = 10.0;
  s.robot.links.push_back(l);
  s.world.circles.push_back({Vec2(0.5 * std::cos(1.0), 0.5 * std::sin(1.0)), 0.05});
  s.start = {0.0};
  s.goal = {2.0};
  Options o;
  o.path.evaluations = 1000;
  o.path.family = PathFamily::single;  // the structured search's own spending (auto would try pieces next)
  const Result r = plan(s, o);
  EXPECT_EQ(r.status, Status::no_collision_free_path);
  ASSERT_TRUE(r.path.violation);
  EXPECT_GT(*r.path.violation, 0.0);
  // Without a certified path the lane spends eight budgets, plus at most one population.
  EXPECT_GE(r.path.evaluations, 8000);
  EXPECT_LT(r.path.evaluations, 8100);
}
