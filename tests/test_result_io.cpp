// result.json and trajectory.csv: exact round trip, the contract's keys, atomic replacement.
#include "heptaplan/io/result.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"
#include "test_texts.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace heptaplan;
namespace fs = std::filesystem;

namespace {

Scene free_space() { return load_scene(HEPTAPLAN_SOURCE_DIR "/examples/free_space.yaml"); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ResultIo, CoefficientsAndDurationRoundTripExactly) {
  const Scene s = free_space();
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.success());
  const Result back = from_json(to_json(r), s.problem);
  EXPECT_EQ(back.status, Status::success);
  ASSERT_TRUE(back.trajectory && back.path.path);
  ASSERT_EQ(back.trajectory->path().joints().size(), r.trajectory->path().joints().size());
  for (std::size_t k = 0; k < back.trajectory->path().joints().size(); ++k)
    EXPECT_EQ(back.trajectory->path().joints()[k], r.trajectory->path().joints()[k]);
  EXPECT_EQ(back.path.path->joints(), r.path.path->joints());
  EXPECT_EQ(back.trajectory->duration(), r.trajectory->duration());
  EXPECT_EQ(back.duration.peak->torque, r.duration.peak->torque);
  // Everything else too: the result read back writes the same file.
  EXPECT_EQ(to_json(back), to_json(r));
}

TEST(ResultIo, AFailedResultRoundTrips) {
  Scene s = free_space();
  s.options.duration.range.max = 1e-3;
  const Result r = plan(s.problem, s.options);
  ASSERT_EQ(r.status, Status::no_feasible_duration);
  const Result back = from_json(to_json(r), s.problem);
  EXPECT_EQ(back.status, Status::no_feasible_duration);
  EXPECT_FALSE(back.trajectory);
  ASSERT_TRUE(back.path.path);  // a search that found a path keeps it
  EXPECT_EQ(back.path.path->joints(), r.path.path->joints());
  EXPECT_EQ(to_json(back), to_json(r));
}

// Options built in code may hold what no scene file can (the scene caps evaluations at 2^31 - 1):
// result.json must still read back as written.
TEST(ResultIo, SettingsAtTheirExtremesRoundTrip) {
  const Scene s = free_space();
  Result r;
  r.problem = s.problem.name;
  r.options.seed = std::numeric_limits<std::uint64_t>::max();
  r.options.path.evaluations = 1'000'000'000'000;
  r.options.time_limit = 1e300;
  const Result back = from_json(to_json(r), s.problem);
  EXPECT_EQ(back.options.seed, r.options.seed);
  EXPECT_EQ(back.options.path.evaluations, r.options.path.evaluations);
  EXPECT_EQ(to_json(back), to_json(r));
}

TEST(ResultIo, FromJsonRefusesAResultThatDoesNotFitTheProblem) {
  const Scene s = free_space();
  const std::string text = to_json(plan(s.problem, s.options));
  const Scene five = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/five_links.yaml");
  auto message = [&](const std::string& json, const Problem& problem) -> std::string {
    try {
      from_json(json, problem, "some/result.json");
      return "accepted";
    } catch (const ResultError& e) {
      return e.what();
    }
  };
  EXPECT_EQ(message(text, five.problem).rfind("some/result.json: path.coefficients: 3 rows but ", 0), 0u)
      << message(text, five.problem);
  nlohmann::json j = nlohmann::json::parse(text);
  j["trajectory"]["peak"]["jerk"].erase(1);
  EXPECT_EQ(message(j.dump(), s.problem).rfind("some/result.json: trajectory.peak.jerk: 2 values but ", 0), 0u)
      << message(j.dump(), s.problem);
  j = nlohmann::json::parse(text);
  j["path"]["joint_distance"].push_back(1.0);
  EXPECT_EQ(message(j.dump(), s.problem).rfind("some/result.json: path.joint_distance: 4 values but ", 0), 0u)
      << message(j.dump(), s.problem);
  EXPECT_EQ(message(text, s.problem), "accepted");
}

TEST(ResultIo, HasEveryKeyOfTheContract) {
  const Scene s = free_space();
  const auto j = nlohmann::json::parse(to_json(plan(s.problem, s.options)));
  for (const char* key : {"scene", "status", "seed", "path", "trajectory", "clearance"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"coefficients", "fitness", "joint_distance", "escape_generation", "history"})
    EXPECT_TRUE(j["path"].contains(key)) << key;
  for (const char* key : {"duration", "fitness", "peak"}) EXPECT_TRUE(j["trajectory"].contains(key)) << key;
  for (const char* key : {"velocity", "acceleration", "jerk", "torque"})
    EXPECT_EQ(j["trajectory"]["peak"][key].size(), 3u) << key;
  EXPECT_EQ(j["path"]["coefficients"][0].size(), 8u);
  EXPECT_FALSE(j["path"]["history"].empty());  // one entry per generation of the search
  for (const char* key : {"optimizer", "evaluations", "restarts", "samples_added", "violation"})
    EXPECT_TRUE(j["path"].contains(key)) << key;
  EXPECT_EQ(j["settings"]["optimizer"], "structured");  // the default
  EXPECT_EQ(j["settings"]["min_clearance"], 0.0);
}

// The fitnesses are claims of the contract: a file that omits one reads it as NaN, and the
// claim's check fails (and only that check).
TEST(ResultIo, AClaimTheFileOmitsFailsItsCheck) {
  const Scene s = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_3.yaml");
  const std::string text = to_json(plan(s.problem, s.options));
  ASSERT_TRUE(verify(s.problem, from_json(text, s.problem)).passed());
  for (const auto& [part, check] :
       {std::pair{"path", "claimed path fitness"}, std::pair{"trajectory", "claimed trajectory fitness"}}) {
    nlohmann::json j = nlohmann::json::parse(text);
    j[part].erase("fitness");
    const Result r = from_json(j.dump(), s.problem);
    EXPECT_TRUE(std::isnan(std::string(part) == "path" ? r.path.fitness : r.duration.fitness)) << part;
    const Verification v = verify(s.problem, r);
    EXPECT_FALSE(v.passed()) << part;
    for (const Check& c : v.checks) EXPECT_EQ(c.passed, c.name != check) << part << ": " << c.name;
  }
}

TEST(ResultIo, TrajectoryRowsFollowThePathAndTheDynamics) {
  const Scene s = free_space();
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.trajectory);
  const std::vector<std::vector<double>> rows = test_texts::csv_rows(trajectory_csv(*r.trajectory, 11));
  for (const auto& row : rows) ASSERT_EQ(row.size(), 1u + 5 * 3 + 2);
  ASSERT_EQ(rows.size(), 11u);
  const double t = r.trajectory->duration();
  const JointPath& path = r.trajectory->path();
  const std::vector<double>& mid = rows[5];
  EXPECT_NEAR(mid[0], 0.5 * t, 1e-12);
  std::vector<double> q(3), qd(3), qdd(3), tau(3);
  path.evaluate(0.5, 0, q);
  path.evaluate(0.5, 1, qd);
  path.evaluate(0.5, 2, qdd);
  for (int k = 0; k < 3; ++k) qd[k] /= t, qdd[k] /= t * t;
  inverse_dynamics(s.problem.robot, q, qd, qdd, s.problem.robot.gravity, tau);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(mid[1 + k], q[k]);
    EXPECT_DOUBLE_EQ(mid[4 + k], qd[k]);
    EXPECT_DOUBLE_EQ(mid[7 + k], qdd[k]);
    EXPECT_DOUBLE_EQ(mid[13 + k], tau[k]);
  }
  // At rest at both ends.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(rows.front()[4 + k], 0.0, 1e-12);
    EXPECT_NEAR(rows.back()[4 + k], 0.0, 1e-9);
    EXPECT_NEAR(rows.back()[1 + k], s.problem.goal[k], 1e-9);
  }
}

TEST(ResultIo, WriteOutputsReplacesWholeFilesAndDropsAStaleTrajectory) {
  const fs::path dir = fs::temp_directory_path() / ("heptaplan_io_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  Scene s = free_space();
  write_outputs(dir, plan(s.problem, s.options));
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  // A failed run: result.json says so, and no trajectory of the earlier run is left to mislead.
  s.options.duration.range.max = 1e-3;
  const Result failed = plan(s.problem, s.options);
  ASSERT_EQ(failed.status, Status::no_feasible_duration);
  write_outputs(dir, failed);
  EXPECT_EQ(nlohmann::json::parse(read(dir / "result.json"))["status"], "no_feasible_duration");
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "temporary files left behind";
  fs::remove_all(dir);
}
