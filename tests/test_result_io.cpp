// result.json and trajectory.csv: exact round trip, the contract's keys, atomic replacement.
#include "heptaplan/io/result.hpp"

#include "core/model/dynamics.hpp"

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
  const Result r = plan(free_space());
  ASSERT_TRUE(r.success());
  const ResultFile back = parse_result(result_json(r), "result.json");
  EXPECT_EQ(back.status, "success");
  ASSERT_EQ(back.coefficients.size(), r.path->joints.size());
  for (std::size_t k = 0; k < back.coefficients.size(); ++k) EXPECT_EQ(back.coefficients[k], r.path->joints[k]);
  EXPECT_EQ(*back.duration, *r.duration);
  EXPECT_EQ(back.peak->torque, r.peak->torque);
}

TEST(ResultIo, HasEveryKeyOfTheContract) {
  const auto j = nlohmann::json::parse(result_json(plan(free_space())));
  for (const char* key : {"scene", "status", "seed", "path", "trajectory", "clearance"}) EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"coefficients", "fitness", "joint_distance", "escape_generation", "history"})
    EXPECT_TRUE(j["path"].contains(key)) << key;
  for (const char* key : {"duration", "fitness", "peak"}) EXPECT_TRUE(j["trajectory"].contains(key)) << key;
  for (const char* key : {"velocity", "acceleration", "jerk", "torque"})
    EXPECT_EQ(j["trajectory"]["peak"][key].size(), 3u) << key;
  EXPECT_EQ(j["path"]["coefficients"][0].size(), 8u);
  EXPECT_FALSE(j["path"]["history"].empty());  // one entry per generation of the search
  for (const char* key : {"optimizer", "evaluations", "restarts", "samples_added", "violation"})
    EXPECT_TRUE(j["path"].contains(key)) << key;
  EXPECT_EQ(j["settings"]["optimizer"], "sade");
  EXPECT_EQ(j["settings"]["min_clearance"], 0.0);
}

TEST(ResultIo, TrajectoryRowsFollowThePathAndTheDynamics) {
  const Scene s = free_space();
  const Result r = plan(s);
  std::istringstream csv(trajectory_csv(s.robot, *r.path, *r.duration, 11));
  std::string line;
  std::getline(csv, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 1u + 5 * 3 + 2);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 11u);
  const double t = *r.duration;
  const std::vector<double>& mid = rows[5];
  EXPECT_NEAR(mid[0], 0.5 * t, 1e-12);
  std::vector<double> q(3), qd(3), qdd(3), tau(3);
  r.path->evaluate(0.5, 0, q);
  r.path->evaluate(0.5, 1, qd);
  r.path->evaluate(0.5, 2, qdd);
  for (int k = 0; k < 3; ++k) qd[k] /= t, qdd[k] /= t * t;
  inverse_dynamics(s.robot, q, qd, qdd, s.robot.gravity, tau);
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
    EXPECT_NEAR(rows.back()[1 + k], s.goal[k], 1e-9);
  }
}

TEST(ResultIo, WriteOutputsReplacesWholeFilesAndDropsAStaleTrajectory) {
  const fs::path dir = fs::temp_directory_path() / ("heptaplan_io_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  Scene s = free_space();
  write_outputs(dir, s, plan(s));
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  // A failed run: result.json says so, and no trajectory of the earlier run is left to mislead.
  s.planner.duration_max = 1e-3;
  const Result failed = plan(s);
  ASSERT_EQ(failed.status, Status::no_feasible_duration);
  write_outputs(dir, s, failed);
  EXPECT_EQ(nlohmann::json::parse(read(dir / "result.json"))["status"], "no_feasible_duration");
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "temporary files left behind";
  fs::remove_all(dir);
}
