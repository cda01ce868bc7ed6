// planner.objective: time end to end: never slower than the length objective on the same seed,
// shorter where the path family leaves room (free space), every success verified, the same seed
// the same result, and the combinations it cannot serve refused.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace heptaplan;

namespace {

const char* const kScenes[] = {"paper_case_1", "paper_case_3", "free_space", "vertical_plane", "five_links"};

Scene bundled(const std::string& name, std::uint64_t seed, Objective objective) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  s.options.seed = seed;
  s.options.objective = objective;
  return s;
}

std::string without_timing(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(to_json(r));
  j.erase("timing");
  return j.dump();
}

class ObjectiveTime : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(ObjectiveTime, NeverSlowerThanLengthAndEverySuccessVerifies) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene length_scene = bundled(GetParam(), seed, Objective::length);
    const Scene time_scene = bundled(GetParam(), seed, Objective::time);
    const Result length = plan(length_scene.problem, length_scene.options);
    const Result time = plan(time_scene.problem, time_scene.options);
    ASSERT_EQ(length.success(), time.success()) << GetParam() << " seed " << seed;
    if (!time.success()) continue;
    // The least feasible T of the polished path, or of the search's own when the polish could
    // not certify a faster one; Eq. 11's optimum is never faster than the least feasible T.
    EXPECT_LE(time.trajectory->duration(), length.trajectory->duration() * (1 + 1e-12)) << "seed " << seed;
    EXPECT_DOUBLE_EQ(time.trajectory->duration(), time.duration.feasible.min);
    const Verification v = verify(time_scene.problem, from_json(to_json(time), time_scene.problem));
    for (const Check& c : v.checks) EXPECT_TRUE(c.passed) << GetParam() << " seed " << seed << ": " << c.name;
  }
}

TEST_P(ObjectiveTime, SameSeedSameResult) {
  const Scene s = bundled(GetParam(), 2, Objective::time);
  EXPECT_EQ(without_timing(plan(s.problem, s.options)), without_timing(plan(s.problem, s.options)));
}

INSTANTIATE_TEST_SUITE_P(Examples, ObjectiveTime, ::testing::ValuesIn(kScenes));

TEST(ObjectiveTime, ReshapesTheFreeSpacePathForAShorterDuration) {
  const Scene length_scene = bundled("free_space", 1, Objective::length);
  const Scene time_scene = bundled("free_space", 1, Objective::time);
  const Result length = plan(length_scene.problem, length_scene.options);
  const Result time = plan(time_scene.problem, time_scene.options);
  ASSERT_TRUE(length.success() && time.success());
  // Measured: 2.73 s for the shortest path, 1.91 s for the polished one.
  EXPECT_LT(time.trajectory->duration(), 0.8 * length.trajectory->duration());
  // The path changed to get there: it is longer in joint space than the shortest one, and the
  // search's final best is that path (genes and fitness agree with the coefficients reported).
  EXPECT_LT(time.path.fitness, length.path.fitness);
  ASSERT_TRUE(time.path.evolved && time.path.path);
  EXPECT_EQ(time.path.evolved->fitness, time.path.fitness);
  const JointPath from_genes =
      JointPath::from_genes(time_scene.problem.start, time_scene.problem.goal, time.path.evolved->genes);
  EXPECT_EQ(from_genes.joints(), time.path.path->joints());
}

// Among obstacles the polished path grazes a corner between its checked points again and again:
// on paper case 3, seeds 2 and 3, the certificate found contact 4 and 5 times before a faster
// path was certified (measured: T 3.57 -> 2.87 s and 3.67 -> 2.61 s). With 4 refinements, as
// until 2026-12-25, neither got faster.
TEST(ObjectiveTime, KeepsRefiningUntilAFasterPathIsCertified) {
  for (std::uint64_t seed : {2, 3}) {
    const Scene length_scene = bundled("paper_case_3", seed, Objective::length);
    const Scene time_scene = bundled("paper_case_3", seed, Objective::time);
    const Result length = plan(length_scene.problem, length_scene.options);
    const Result time = plan(time_scene.problem, time_scene.options);
    ASSERT_TRUE(length.success() && time.success()) << "seed " << seed;
    EXPECT_LT(time.trajectory->duration(), 0.9 * length.trajectory->duration()) << "seed " << seed;
  }
}

TEST(ObjectiveTime, NeedsTheExactDurationSearch) {
  Scene s = bundled("free_space", 1, Objective::time);
  s.options.duration.search = DurationSearch::ga;
  EXPECT_THROW(plan(s.problem, s.options), std::invalid_argument);

  const std::string file = testing::TempDir() + "objective_ga.yaml";
  std::ifstream in(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/free_space.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(file) << text << "planner:\n  objective: time\n  duration_search: ga\n";
  try {
    load_scene(file);
    FAIL() << "objective: time with duration_search: ga was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("planner.objective"), std::string::npos) << e.what();
    const auto line = std::count(text.begin(), text.end(), '\n') + 2;  // planner:, then objective:
    EXPECT_NE(std::string(e.what()).find(file + ":" + std::to_string(line) + ":"), std::string::npos) << e.what();
  }
}
