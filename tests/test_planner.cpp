// End to end on the bundled scenes in the paper's path search (the default search has its own,
// tests/test_optimizers.cpp): every success passes verify, the exact duration is never worse
// than the paper's GA, and the same seed gives the same result.
#include "core/path/chromosome.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "sweep.hpp"

#include <string>

using namespace heptaplan;

namespace {

const char* const kScenes[] = {"paper_case_1", "paper_case_2",   "paper_case_3",
                               "free_space",   "vertical_plane", "five_links"};

Scene bundled(const std::string& name, std::uint64_t seed, DurationSearch search) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  s.options.seed = seed;
  s.options.duration.search = search;
  s.options.path.optimizer = Optimizer::paper_ga;
  return s;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(to_json(r));
  j.erase("timing");
  return j.dump();
}

class BundledScene : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(BundledScene, EverySuccessVerifiesAndExactNeverLosesToTheGa) {
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= sweep_seeds(20); ++seed) {
    const Scene ga_scene = bundled(GetParam(), seed, DurationSearch::ga);
    const Result ga = plan(ga_scene.problem, ga_scene.options);
    const Scene exact_scene = bundled(GetParam(), seed, DurationSearch::exact);
    const Result exact = plan(exact_scene.problem, exact_scene.options);
    ASSERT_EQ(ga.status == Status::no_collision_free_path, exact.status == Status::no_collision_free_path);
    for (const Result* r : {&ga, &exact}) {
      if (!r->success()) continue;
      const Verification v = verify(exact_scene.problem, from_json(to_json(*r), exact_scene.problem));
      for (const Check& c : v.checks)
        EXPECT_TRUE(c.passed) << GetParam() << " seed " << seed << ": " << c.name << " " << c.detail;
    }
    if (ga.success()) {
      ++successes;
      ASSERT_TRUE(exact.success());
      EXPECT_GE(exact.duration.fitness, ga.duration.fitness * (1 - 1e-12)) << "seed " << seed;
      EXPECT_LE(exact.trajectory->duration(), ga.trajectory->duration() * (1 + 1e-9) + 1e-9) << "seed " << seed;
    }
  }
  if (!kSanitized) {  // sweep.hpp
    EXPECT_GT(successes, 0) << "no seed of 1..20 solves " << GetParam();
  }
}

TEST_P(BundledScene, SameSeedSameResult) {
  const Scene s = bundled(GetParam(), 4, DurationSearch::ga);
  EXPECT_EQ(without_timing(plan(s.problem, s.options)), without_timing(plan(s.problem, s.options)));
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledScene, ::testing::ValuesIn(kScenes));

TEST(PaperCases, TheStraightQuinticPathCollides) {
  for (const char* name : {"paper_case_1", "paper_case_2", "paper_case_3"}) {
    const Scene s = bundled(name, 1, DurationSearch::ga);
    const std::vector<double> quintic(6, 0.0);
    const JointPath path = chromosome::decode(s.problem, quintic);
    EXPECT_EQ(certify_path(s.problem.robot, s.problem.world, path).verdict, Verdict::violated) << name;
  }
}

TEST(PaperCases, ThePapersGaFailsOnSomeSeedsOfCaseOne) {
  // The paper's headline: the death penalty does not always escape in 100 generations.
  int failures = 0, successes = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scene s = bundled("paper_case_1", seed, DurationSearch::exact);
    const Result r = plan(s.problem, s.options);
    (r.success() ? successes : failures)++;
    if (!r.success()) {
      EXPECT_EQ(r.status, Status::no_collision_free_path);
      EXPECT_FALSE(r.path.escape_generation().has_value());
      EXPECT_EQ(r.path.history, std::vector<double>(100, 0.0));
    } else {
      EXPECT_EQ(r.path.history[static_cast<std::size_t>(*r.path.escape_generation() - 1)] > 0, true);
    }
  }
  EXPECT_GT(failures, 0);
  EXPECT_GT(successes, 0);
}

TEST(VerticalPlane, TheTorqueLimitSetsTheShortestDuration) {
  const Scene s = bundled("vertical_plane", 1, DurationSearch::exact);
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success());
  EXPECT_EQ(r.duration.binding.rfind("torque", 0), 0u) << r.duration.binding;
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, r.duration.peak->torque[k] / s.problem.robot.links[k].max_torque);
  EXPECT_GT(worst, 0.99);
  EXPECT_LE(worst, 1.0);
}

TEST(AnyNumberOfLinks, PlansAndVerifiesFromOneToEightLinks) {
  for (int n = 1; n <= 8; ++n) {
    Problem s;
    Options o;
    s.name = "chain";
    s.robot.gravity = n % 2 ? Vec2(0, -9.81) : Vec2::Zero();
    for (int k = 0; k < n; ++k) {
      Link l;
      l.length = 0.6 / n;
      l.mass = 2.0 / n;
      l.inertia = l.mass * l.length * l.length / 12;
      l.max_velocity = 3;
      l.max_acceleration = 8;
      l.max_jerk = 20;
      l.max_torque = 50;
      s.robot.links.push_back(l);
      s.start.push_back(k == 0 ? 4.0 : 0.3);
      s.goal.push_back(k == 0 ? 5.0 : 0.6);
    }
    s.world.circles.push_back({Vec2(0.0, 0.7), 0.05});
    o.duration.search = DurationSearch::exact;
    const Result r = plan(s, o);
    ASSERT_TRUE(r.success()) << n << " links";
    EXPECT_EQ(r.path.path->dof(), n);
    EXPECT_TRUE(verify(s, from_json(to_json(r), s)).passed()) << n << " links";
  }
}
