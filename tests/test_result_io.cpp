// result.json and trajectory.csv: exact round trip, the contract's keys, atomic replacement.
#include "heptaplan/io/result.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"
#include "io/atomic_file.hpp"
#include "io/trajectory_csv.hpp"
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

// The claimed clearance is a certified lower bound within certificate.tolerance (by default
// 1e-4 m or 0.5% of the clearance, whichever is looser; 1e-6 m in the paper's mode). verify refuses a claim above the true minimum, even one
// below every sampled clearance, and one further below it than the stated tolerance.
TEST(ResultIo, TheClearanceClaimIsALowerBoundWithinItsTolerance) {
  const Scene s = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");
  const Result planned = plan(s.problem, s.options);
  ASSERT_TRUE(planned.success());
  ASSERT_TRUE(planned.certificates.clearance);
  EXPECT_EQ(planned.certificates.tolerance, 1e-4);
  const std::string text = to_json(planned);
  EXPECT_EQ(nlohmann::json::parse(text)["certificate"]["tolerance"], 1e-4);
  ASSERT_TRUE(verify(s.problem, from_json(text, s.problem)).passed());
  auto claiming = [&](double shift, double tolerance) {
    nlohmann::json j = nlohmann::json::parse(text);
    j["clearance"] = *planned.certificates.clearance + shift;
    j["certificate"]["tolerance"] = tolerance;
    return verify(s.problem, from_json(j.dump(), s.problem));
  };
  // This path's bound is more than 1e-6 m below the truth: it does not keep a tolerance of 1e-6.
  EXPECT_FALSE(claiming(0.0, 1e-6).passed());
  EXPECT_FALSE(claiming(-3e-4, 1e-4).passed());  // more than the tolerance below the truth
  // The truth is at most the tolerance above the bound: 5e-5 m more than that is above it, a
  // claim that may still be below every sampled clearance but not below verify's certificate.
  EXPECT_FALSE(claiming(planned.certificates.tolerance + 5e-5, 1e-4).passed());

  Options paper = s.options;
  paper.path.optimizer = Optimizer::paper_ga;
  paper.duration.search = DurationSearch::ga;
  bool planned_in_paper_mode = false;  // the paper's GA escapes on about half the seeds
  for (std::uint64_t seed = 1; seed <= 20 && !planned_in_paper_mode; ++seed) {
    paper.seed = seed;
    const Result r = plan(s.problem, paper);
    if (!r.success()) continue;
    planned_in_paper_mode = true;
    EXPECT_EQ(r.certificates.tolerance, 1e-6);
  }
  EXPECT_TRUE(planned_in_paper_mode);
  nlohmann::json j = nlohmann::json::parse(text);
  j["certificate"]["tolerance"] = 0.01;
  EXPECT_THROW(from_json(j.dump(), s.problem), ResultError);
}

// A claim between the true minimum clearance and the smallest sampled one is above the truth:
// verify's certificate refuses it where the samples cannot. One link turns from 0.5 to 2.5 rad
// along the straight quintic; its tip passes 1e-3 m from a disc halfway between two of verify's
// 10,001 samples, where the samples see about 9e-6 m more.
TEST(ResultIo, AClearanceClaimBetweenTheTruthAndTheSamplesIsRefused) {
  Problem p;
  p.name = "grazing";
  Link l;
  l.length = 1.0, l.mass = 1.0;
  l.max_velocity = 100, l.max_acceleration = 1000, l.max_jerk = 1e5, l.max_torque = 1e4;
  p.robot.links = {l};
  p.start = {0.5};
  p.goal = {2.5};
  const Coefficients quintic{0.5, 0, 0, 20, -30, 12, 0, 0};  // 0.5 + 2 (10r^3 - 15r^4 + 6r^5)
  const double between = 0.5 + 0.5e-4, radius = 1e-3, passing = 2e-3;
  double angle = 0;
  for (int i = 7; i >= 0; --i) angle = angle * between + quintic[static_cast<std::size_t>(i)];
  p.world.circles.push_back({(1 + passing) * Vec2(std::cos(angle), std::sin(angle)), radius});
  const Result planned = plan(p, Options{});
  ASSERT_TRUE(planned.success());
  nlohmann::json j = nlohmann::json::parse(to_json(planned));
  j["path"]["coefficients"] = {std::vector<double>(quintic.begin(), quintic.end())};
  const double truth = passing - radius;  // at r = between
  auto check = [](const Verification& v, const std::string& name) {
    for (const Check& c : v.checks)
      if (c.name == name) return c.passed;
    ADD_FAILURE() << "no check " << name;
    return false;
  };
  j["clearance"] = truth - 1e-7;
  const Verification honest = verify(p, from_json(j.dump(), p));
  EXPECT_TRUE(check(honest, "claimed clearance is not above the measured"));
  EXPECT_TRUE(check(honest, "claimed clearance is not above the certified"));
  j["clearance"] = truth + 4e-6;
  const Verification over = verify(p, from_json(j.dump(), p));
  EXPECT_TRUE(check(over, "claimed clearance is not above the measured"));  // the samples miss it
  EXPECT_FALSE(check(over, "claimed clearance is not above the certified"));
  EXPECT_FALSE(over.passed());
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

TEST(ResultIo, TrajectoryCsvInPiecesOfWholeRowsIsTheSameText) {
  const Scene s = free_space();
  const Result r = plan(s.problem, s.options);
  ASSERT_TRUE(r.trajectory);
  std::vector<std::string> pieces;
  trajectory_csv_pieces(*r.trajectory, kTrajectoryRows, [&](std::string_view p) { pieces.emplace_back(p); });
  ASSERT_GT(pieces.size(), 2u) << "the whole text is more than 64 kB";
  std::string all;
  for (const std::string& p : pieces) {
    EXPECT_LT(p.size(), 64u * 1024 + 1024) << "a piece is 64 kB and at most one row more";
    EXPECT_EQ(p.back(), '\n') << "pieces end with whole rows";
    all += p;
  }
  EXPECT_EQ(all, trajectory_csv(*r.trajectory));
}

TEST(ResultIo, AnAtomicFileAppearsWholeOnCommitAndLeavesNothingOtherwise) {
  const fs::path dir = fs::temp_directory_path() / ("heptaplan_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "out.txt";
  const auto entries = [&dir] {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
  };
  write_atomically(file, "old");
  {
    AtomicFile f(file);
    f.write("new ");
    f.sink()("text");
    EXPECT_EQ(read(file), "old") << "nothing shows before the commit";
    f.finish();
    EXPECT_THROW(f.write("late"), std::logic_error);
    EXPECT_EQ(read(file), "old");
    f.commit();
  }
  EXPECT_EQ(read(file), "new text");
  EXPECT_EQ(entries(), 1) << "its temporary is gone";
  {
    AtomicFile abandoned(file);
    abandoned.write("half");
  }
  {
    AtomicFile unfinished(file);
    unfinished.write("half");
    EXPECT_THROW(unfinished.commit(), std::logic_error);
  }
  EXPECT_EQ(read(file), "new text");
  EXPECT_EQ(entries(), 1) << "a file not committed leaves nothing behind";
  EXPECT_THROW(AtomicFile(dir / "no such folder" / "x"), std::runtime_error);
  fs::remove_all(dir);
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
