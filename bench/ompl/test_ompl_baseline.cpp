// OMPL's RRTConnect + simplifier on heptaplan scenes: it finds valid paths, and a seed gives
// the same path whatever ran before it in the process.
#include "ompl_baseline.hpp"

#include "heptaplan/io/scene.hpp"

#include "core/certify/certificate.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace heptaplan;
using namespace heptaplan::bench;

namespace {

Problem scene(const char* name) {
  return load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml").problem;
}

OmplRun run(const Problem& s, std::uint32_t seed) {
  OmplOptions o;
  o.seed = seed;
  return plan_with_ompl(s, o);
}

void expect_valid_path(const Problem& s, const OmplRun& r) {
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.status, kOmplExactSolution);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), s.start);
  EXPECT_EQ(r.path.back(), s.goal);
  for (const auto& q : r.path) {
    EXPECT_FALSE(arm_collides(s.robot, s.world, q));
    for (std::size_t k = 0; k < q.size(); ++k) {
      EXPECT_GE(q[k], s.robot.links[k].joint_min);
      EXPECT_LE(q[k], s.robot.links[k].joint_max);
    }
  }
  EXPECT_TRUE(r.simplified_valid);
  EXPECT_LE(r.length, r.raw_length + 1e-12);  // simplifying never lengthens
  EXPECT_GT(r.validity_checks, 0);
}

}  // namespace

TEST(OmplBaseline, FindsTheStraightLineInFreeSpace) {
  const Problem s = scene("free_space");
  const OmplRun r = run(s, 1);
  expect_valid_path(s, r);
  double straight = 0.0;
  for (std::size_t k = 0; k < s.start.size(); ++k) straight += (s.goal[k] - s.start[k]) * (s.goal[k] - s.start[k]);
  EXPECT_NEAR(r.length, std::sqrt(straight), 1e-9);  // simplified to the straight segment
}

TEST(OmplBaseline, FindsPathsAmongObstacles) {
  for (const char* name : {"paper_case_1", "five_links"}) {
    const Problem s = scene(name);
    expect_valid_path(s, run(s, 3));
  }
}

TEST(OmplBaseline, SameSeedSamePathWhateverRanBefore) {
  const Problem s = scene("paper_case_2");
  const OmplRun first = run(s, 5);
  run(s, 6);
  run(scene("five_links"), 1);
  const OmplRun again = run(s, 5);
  EXPECT_EQ(first.raw, again.raw);
  EXPECT_EQ(first.path, again.path);
  EXPECT_NE(first.raw, run(s, 6).raw);  // and the seed matters
}

TEST(OmplBaseline, RefusesSeedZero) {
  OmplOptions o;
  o.seed = 0;
  EXPECT_THROW(plan_with_ompl(scene("free_space"), o), std::invalid_argument);
}

TEST(OmplBaseline, StatusNamesAreOmpls) {
  const auto names = planner_status_names();
  ASSERT_GT(names.size(), static_cast<std::size_t>(kOmplExactSolution));
  EXPECT_EQ(names[kOmplExactSolution], "Exact solution");
}

TEST(OmplBaseline, DiscreteMotionChecksCanLetAPathClipAnObstacle) {
  // paper_case_3 at OMPL's default resolution (1% of the joint box diagonal, about 0.11 rad):
  // some seed's simplified path passes OMPL's own check, yet heptaplan's continuous
  // certificate proves a collision on one of its segments, and the arm does collide there.
  const Problem s = scene("paper_case_3");
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const OmplRun r = run(s, seed);
    if (!r.solved || !r.simplified_valid) continue;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const JointPath line = straight_path(r.path[i - 1], r.path[i]);
      const Certificate c = certify_path(s.robot, s.world, line);
      if (c.verdict != Verdict::violated) continue;
      std::vector<double> q(s.start.size());
      line.evaluate(c.witness, 0, q);
      EXPECT_TRUE(arm_collides(s.robot, s.world, q)) << "seed " << seed;
      EXPECT_FALSE(arm_collides(s.robot, s.world, r.path[i - 1]));
      EXPECT_FALSE(arm_collides(s.robot, s.world, r.path[i]));
      return;
    }
  }
  FAIL() << "no seed in 1..10 clipped an obstacle";
}
