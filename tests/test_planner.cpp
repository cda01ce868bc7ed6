// End to end on the bundled scenes in the paper's path search (the default search has its own,
// tests/test_optimizers.cpp): every success passes verify, the exact duration is never worse
// than the paper's GA, and the same seed gives the same result.
#include "heptaplan/planner.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/verify.hpp"

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>
#include "sweep.hpp"

#include <string>

using namespace heptaplan;

namespace {

const char* const kScenes[] = {"paper_case_1", "paper_case_2", "paper_case_3", "free_space", "vertical_plane", "five_links"};

Scene bundled(const std::string& name, std::uint64_t seed, DurationSearch search) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  s.planner.seed = seed;
  s.planner.duration_search = search;
  s.planner.optimizer = Optimizer::paper_ga;
  return s;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(result_json(r));
  j.erase("timing");
  return j.dump();
}

class BundledScene : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(BundledScene, EverySuccessVerifiesAndExactNeverLosesToTheGa) {
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= sweep_seeds(20); ++seed) {
    const Result ga = plan(bundled(GetParam(), seed, DurationSearch::ga));
    const Scene exact_scene = bundled(GetParam(), seed, DurationSearch::exact);
    const Result exact = plan(exact_scene);
    ASSERT_EQ(ga.status == Status::no_collision_free_path, exact.status == Status::no_collision_free_path);
    for (const Result* r : {&ga, &exact}) {
      if (!r->success()) continue;
      const Verification v = verify(exact_scene, parse_result(result_json(*r), "result.json"));
      for (const Check& c : v.checks) EXPECT_TRUE(c.passed) << GetParam() << " seed " << seed << ": " << c.name << " " << c.detail;
    }
    if (ga.success()) {
      ++successes;
      ASSERT_TRUE(exact.success());
      EXPECT_GE(exact.trajectory_fitness, ga.trajectory_fitness * (1 - 1e-12)) << "seed " << seed;
      EXPECT_LE(*exact.duration, *ga.duration * (1 + 1e-9) + 1e-9) << "seed " << seed;
    }
  }
  if (!kSanitized) {  // sweep.hpp
    EXPECT_GT(successes, 0) << "no seed of 1..20 solves " << GetParam();
  }
}

TEST_P(BundledScene, SameSeedSameResult) {
  const Scene s = bundled(GetParam(), 4, DurationSearch::ga);
  EXPECT_EQ(without_timing(plan(s)), without_timing(plan(s)));
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledScene, ::testing::ValuesIn(kScenes));

TEST(PaperCases, TheStraightQuinticPathCollides) {
  for (const char* name : {"paper_case_1", "paper_case_2", "paper_case_3"}) {
    const Scene s = bundled(name, 1, DurationSearch::ga);
    const PathFitness fitness(s);
    const std::vector<double> quintic(6, 0.0);
    EXPECT_EQ(certify_path(s.robot, s.world, fitness.path(quintic)).verdict, CertificateVerdict::collision) << name;
  }
}

TEST(PaperCases, ThePapersGaFailsOnSomeSeedsOfCaseOne) {
  // The paper's headline: the death penalty does not always escape in 100 generations.
  int failures = 0, successes = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Result r = plan(bundled("paper_case_1", seed, DurationSearch::exact));
    (r.success() ? successes : failures)++;
    if (!r.success()) {
      EXPECT_EQ(r.status, Status::no_collision_free_path);
      EXPECT_FALSE(r.escape_generation().has_value());
      EXPECT_EQ(r.path_history, std::vector<double>(100, 0.0));
    } else {
      EXPECT_EQ(r.path_history[static_cast<std::size_t>(*r.escape_generation() - 1)] > 0, true);
    }
  }
  EXPECT_GT(failures, 0);
  EXPECT_GT(successes, 0);
}

TEST(VerticalPlane, TheTorqueLimitSetsTheShortestDuration) {
  const Result r = plan(bundled("vertical_plane", 1, DurationSearch::exact));
  ASSERT_TRUE(r.success());
  EXPECT_EQ(r.binding.rfind("torque", 0), 0u) << r.binding;
  double worst = 0.0;
  const Scene s = bundled("vertical_plane", 1, DurationSearch::exact);
  for (int k = 0; k < 3; ++k) worst = std::max(worst, r.peak->torque[k] / s.robot.links[k].max_torque);
  EXPECT_GT(worst, 0.99);
  EXPECT_LE(worst, 1.0);
}

TEST(AnyNumberOfLinks, PlansAndVerifiesFromOneToEightLinks) {
  for (int n = 1; n <= 8; ++n) {
    Scene s;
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
    s.planner.duration_search = DurationSearch::exact;
    const Result r = plan(s);
    ASSERT_TRUE(r.success()) << n << " links";
    EXPECT_EQ(r.path->dof(), n);
    EXPECT_TRUE(verify(s, parse_result(result_json(r), "result.json")).passed()) << n << " links";
  }
}
