// The command line as users and scripts see it: exit codes, files written whole or not at
// all, messages that name the problem.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int status;
  std::string out;  // stdout and stderr together
};

// `environment`: assignments put before the command, e.g. "NAME=value ".
Outcome run(const std::string& args, const std::string& environment = "") {
  const std::string command = environment + std::string(HEPTAPLAN_CLI) + " " + args + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

std::string example(const std::string& name) { return std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name; }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': one folder per test, not a folder in a folder
    // that TearDown would leave behind.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("heptaplan_cli_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

const char* const kRobot = R"(robot:
  links:
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
)";

}  // namespace

TEST_F(Cli, PlanWritesResultAndTrajectoryAndVerifyAgrees) {
  const Outcome plan = run("plan " + example("free_space.yaml") + " -o " + (dir_ / "out").string());
  ASSERT_EQ(plan.status, 0) << plan.out;
  EXPECT_NE(plan.out.find("success"), std::string::npos);
  const auto result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  EXPECT_EQ(result["status"], "success");
  EXPECT_EQ(result["scene"], "free-space");
  EXPECT_TRUE(result["clearance"].is_null());
  const double duration = result["trajectory"]["duration"];

  std::istringstream csv(read(dir_ / "out/trajectory.csv"));
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,theta_1,theta_2,theta_3,velocity_1,", 0), 0u) << line;
  EXPECT_NE(line.find("torque_3,x_ee,y_ee"), std::string::npos);
  int rows = 0;
  while (std::getline(csv, line)) ++rows, last = line;
  EXPECT_EQ(rows, 1001);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), duration, 1e-9);

  std::set<std::string> written;
  for (const auto& entry : fs::directory_iterator(dir_ / "out")) written.insert(entry.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"result.json", "trajectory.csv", "motion.svg", "joints.svg", "search.svg",
                                            "report.html"}));  // and no temporary file left behind

  const Outcome verify = run("verify " + example("free_space.yaml") + " " + (dir_ / "out/result.json").string());
  EXPECT_EQ(verify.status, 0) << verify.out;
  EXPECT_NE(verify.out.find("verified"), std::string::npos);
}

TEST_F(Cli, SeedOptionOverridesTheSceneAndFailureExitsOne) {
  // Seed 1 of paper case 1 never escapes zero fitness in 100 generations of the paper's GA.
  write("paper_ga.yaml", read(example("paper_case_1.yaml")) + "  optimizer: paper-ga\n");
  const Outcome plan = run("plan " + (dir_ / "paper_ga.yaml").string() + " --seed 1 -q -o " + (dir_ / "out").string());
  EXPECT_EQ(plan.status, 1) << plan.out;
  EXPECT_TRUE(plan.out.empty()) << "--quiet printed: " << plan.out;
  const auto result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  EXPECT_EQ(result["status"], "no_collision_free_path");
  EXPECT_EQ(result["seed"], 1);
  EXPECT_TRUE(result["path"]["escape_generation"].is_null());
  EXPECT_EQ(result["path"]["history"].size(), 100u);
  EXPECT_FALSE(fs::exists(dir_ / "out/trajectory.csv"));
  const Outcome verify = run("verify " + example("paper_case_1.yaml") + " " + (dir_ / "out/result.json").string());
  EXPECT_EQ(verify.status, 1);
}

TEST_F(Cli, ThreadsDoNotChangeTheResult) {
  std::string first;
  for (const char* threads : {"1", "2", "4"}) {
    const fs::path out = dir_ / (std::string("t") + threads);
    write("lanes.yaml", read(example("paper_case_1.yaml")) + "  lanes: 3\n  evaluations: 1500\n");
    ASSERT_EQ(run("plan " + (dir_ / "lanes.yaml").string() + " --threads " + threads + " -q -o " + out.string()).status,
              0);
    auto j = nlohmann::json::parse(read(out / "result.json"));
    j.erase("timing");
    if (first.empty()) first = j.dump();
    EXPECT_EQ(j.dump(), first) << threads << " threads";
  }
}

TEST_F(Cli, VerifyCatchesATamperedResult) {
  ASSERT_EQ(run("plan " + example("paper_case_3.yaml") + " -q -o " + (dir_ / "out").string()).status, 0);
  auto result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  result["trajectory"]["duration"] = result["trajectory"]["duration"].get<double>() * 0.8;  // too fast
  write("fast.json", result.dump());
  const Outcome fast = run("verify " + example("paper_case_3.yaml") + " " + (dir_ / "fast.json").string());
  EXPECT_EQ(fast.status, 1);
  EXPECT_NE(fast.out.find("FAIL"), std::string::npos);

  result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  result["path"]["coefficients"][0][6] = result["path"]["coefficients"][0][6].get<double>() + 1.0;  // wrong goal
  write("moved.json", result.dump());
  EXPECT_EQ(run("verify " + example("paper_case_3.yaml") + " " + (dir_ / "moved.json").string()).status, 1);

  result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  result["trajectory"]["fitness"] = result["trajectory"]["fitness"].get<double>() * 1.001;  // a wrong Eq. 11
  write("fitness.json", result.dump());
  const Outcome fitness = run("verify " + example("paper_case_3.yaml") + " " + (dir_ / "fitness.json").string());
  EXPECT_EQ(fitness.status, 1);
  EXPECT_NE(fitness.out.find("FAIL  claimed trajectory fitness"), std::string::npos) << fitness.out;

  result = nlohmann::json::parse(read(dir_ / "out/result.json"));
  result["clearance"] = 0.5;  // an overstated claim
  write("claim.json", result.dump());
  EXPECT_EQ(run("verify " + example("paper_case_3.yaml") + " " + (dir_ / "claim.json").string()).status, 1);
}

TEST_F(Cli, VerifyRefusesMalformedResults) {
  for (const char* text :
       {"", "{", "[]", R"({"status": "success"})", R"({"status": "won"})",
        R"({"status": "success", "path": {"coefficients": [[1, 2]]}, "trajectory": {"duration": 1}})",
        R"({"status": "success", "path": {"coefficients": [[0,0,0,0,0,0,0,0]]}, "trajectory": {"duration": -1}})"}) {
    write("bad.json", text);
    const Outcome r = run("verify " + example("free_space.yaml") + " " + (dir_ / "bad.json").string());
    EXPECT_EQ(r.status, 2) << text << "\n" << r.out;
    EXPECT_NE(r.out.find("bad.json"), std::string::npos) << r.out;
  }
  EXPECT_EQ(run("verify " + example("free_space.yaml") + " " + (dir_ / "missing.json").string()).status, 2);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("fly").status, 2);
  EXPECT_EQ(run("plan").status, 2);
  EXPECT_EQ(run("plan " + example("free_space.yaml") + " --seed minus-one").status, 2);
  EXPECT_EQ(run("--help").status, 0);
}

TEST_F(Cli, StudyWritesATableAndACsv) {
  const fs::path scene = write("paper_ga.yaml", read(example("paper_case_1.yaml")) + "  optimizer: paper-ga\n");
  const Outcome r = run("study " + scene.string() + " --runs 4 --seed 7 -o " + (dir_ / "study").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("success 3/4"), std::string::npos) << r.out;  // seed 8 fails in the paper's mode
  std::istringstream csv(read(dir_ / "study/study.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);
}

// Bad input: exit status 2, a message naming the problem, and nothing written.
struct BadScene {
  const char* name;
  std::string text;  // "" with `missing_file` means the file does not exist
  const char* expected;
};

class CliBadScene : public Cli, public ::testing::WithParamInterface<BadScene> {};

TEST_P(CliBadScene, ExitsTwoNamesTheProblemAndWritesNothing) {
  const BadScene& bad = GetParam();
  const fs::path file = bad.text == "<missing>" ? dir_ / "no_such_scene.yaml" : write("scene.yaml", bad.text);
  const fs::path out = dir_ / "out";
  const Outcome r = run("plan " + file.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(bad.expected), std::string::npos) << "message: " << r.out;
  EXPECT_NE(r.out.find(file.filename().string()), std::string::npos) << "message does not name the file: " << r.out;
  EXPECT_FALSE(fs::exists(out)) << "output written for bad input";
}

const std::string kJoints = "start: {joints: [0.3, 1.2, 0.8]}\ngoal: {joints: [2.1, 0.6, 1.5]}\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadScene,
    ::testing::Values(
        BadScene{"MissingKey",
                 "robot:\n  links:\n    - {length: 0.3, mass: 3.0, max_velocity: 3, max_acceleration: 8, max_jerk: "
                 "10}\nstart: {joints: [0.3]}\ngoal: {joints: [2.1]}\n",
                 "max_torque"},
        BadScene{"WrongType",
                 std::string(kRobot) + "start: {joints: [0.3, one, 0.8]}\ngoal: {joints: [2.1, 0.6, 1.5]}\n",
                 "start.joints[1]"},
        BadScene{"NotANumber",
                 std::string(kRobot) + "start: {joints: [0.3, .nan, 0.8]}\ngoal: {joints: [2.1, 0.6, 1.5]}\n",
                 "start.joints[1]"},
        BadScene{"Infinite",
                 std::string(kRobot) + kJoints + "obstacles:\n  - circle: {center: [.inf, 0.5], radius: 0.1}\n",
                 "obstacles[0].circle.center[0]"},
        BadScene{"NegativeMass",
                 "robot:\n  links:\n    - {length: 0.3, mass: -3.0, max_velocity: 3, max_acceleration: 8, max_jerk: "
                 "10, max_torque: 30}\nstart: {joints: [0.3]}\ngoal: {joints: [2.1]}\n",
                 "robot.links[0].mass"},
        BadScene{"NegativeLimit",
                 "robot:\n  links:\n    - {length: 0.3, mass: 3.0, max_velocity: -3, max_acceleration: 8, max_jerk: "
                 "10, max_torque: 30}\nstart: {joints: [0.3]}\ngoal: {joints: [2.1]}\n",
                 "robot.links[0].max_velocity"},
        BadScene{"SelfIntersectingPolygon",
                 std::string(kRobot) + kJoints +
                     "obstacles:\n  - polygon: [[0.5, 0.5], [0.6, 0.6], [0.6, 0.5], [0.5, 0.6]]\n",
                 "obstacles[0].polygon"},
        BadScene{"DegeneratePolygon",
                 std::string(kRobot) + kJoints + "obstacles:\n  - polygon: [[0.5, 0.5], [0.6, 0.6], [0.7, 0.7]]\n",
                 "obstacles[0].polygon"},
        BadScene{"StartInCollision",
                 std::string(kRobot) + kJoints + "obstacles:\n  - circle: {center: [0.2866, 0.0887], radius: 0.02}\n",
                 "start"},
        BadScene{"GoalOutsideJointLimits",
                 std::string(kRobot) + "start: {joints: [0.3, 1.2, 0.8]}\ngoal: {joints: [2.1, 0.6, 7.0]}\n", "goal"},
        BadScene{"UnreachablePose",
                 std::string(kRobot) +
                     "start: {joints: [0.3, 1.2, 0.8]}\ngoal: {position: [1.5, 0.0], orientation: 0.0, elbow: up}\n",
                 "goal"},
        BadScene{"UnknownKey", std::string(kRobot) + kJoints + "planner: {popluation: 20}\n", "popluation"},
        BadScene{"EmptyFile", "", "empty"}, BadScene{"NotYaml", "robot: [links: {\n  - ::: ]\n", "scene.yaml:"},
        BadScene{"MissingFile", "<missing>", "cannot read"}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

// `heptaplan report`: the figures of a saved result, drawn by the same code as `plan`'s.
TEST_F(Cli, ReportRedrawsExactlyWhatPlanDrew) {
  const std::string scene = example("paper_case_1.yaml");
  ASSERT_EQ(run("plan " + scene + " -q -o " + (dir_ / "plan").string()).status, 0);
  const Outcome r =
      run("report " + scene + " " + (dir_ / "plan/result.json").string() + " -o " + (dir_ / "again").string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name : {"motion.svg", "joints.svg", "search.svg", "report.html"}) {
    EXPECT_FALSE(read(dir_ / "plan" / name).empty()) << name;
    EXPECT_EQ(read(dir_ / "plan" / name), read(dir_ / "again" / name)) << name;
  }
  const Outcome png = run("report " + scene + " " + (dir_ / "plan/result.json").string() + " --png");
  ASSERT_EQ(png.status, 0) << png.out;
  for (const char* name : {"motion.png", "joints.png", "search.png"})  // next to the result by default
    EXPECT_EQ(read(dir_ / "plan" / name).substr(0, 8), "\x89PNG\r\n\x1a\n") << name;
}

TEST_F(Cli, StudyWritesItsFigure) {
  ASSERT_EQ(run("study " + example("paper_case_1.yaml") + " --runs 3 --seed 6 -o " + (dir_ / "study").string()).status,
            0);
  EXPECT_NE(read(dir_ / "study/study.svg").find("class=\"run\""), std::string::npos);
}

TEST_F(Cli, ReportRefusesMalformedResultsAndWritesNothing) {
  const std::string scene = example("paper_case_1.yaml");
  ASSERT_EQ(run("plan " + scene + " -q -o " + (dir_ / "plan").string()).status, 0);
  const auto good = nlohmann::json::parse(read(dir_ / "plan/result.json"));
  struct Bad {
    std::function<void(nlohmann::json&)> spoil;
    const char* key;  // what the message must name
  };
  const std::vector<Bad> cases = {
      {[](auto& j) { j["status"] = "won"; }, "status"},
      {[](auto& j) { j.erase("status"); }, "status"},
      {[](auto& j) { j["path"]["coefficients"][1].erase(0); }, "path.coefficients[1]"},
      {[](auto& j) { j["path"]["coefficients"].erase(2); }, "path.coefficients"},  // 2 rows for 3 joints
      {[](auto& j) { j["trajectory"]["duration"] = -2; }, "trajectory.duration"},
      {[](auto& j) { j["trajectory"]["peak"]["torque"] = {1.0}; }, "trajectory.peak.torque"},
      {[](auto& j) { j["path"]["history"][0] = nullptr; }, "path.history[0]"},
      {[](auto& j) { j["path"]["escape"]["generation"] = 1.5; }, "path.escape.generation"},
      // escape_generation is read only where the file has no path.escape (which names it too).
      {[](auto& j) { j["path"].erase("escape"), j["path"]["escape_generation"] = 1.5; }, "path.escape_generation"},
      {[](auto& j) { j["trajectory"]["history"] = "flat"; }, "trajectory.history"},
  };
  for (const Bad& bad : cases) {
    nlohmann::json j = good;
    bad.spoil(j);
    fs::remove_all(dir_ / "bad");
    fs::create_directories(dir_ / "bad");
    const fs::path file = dir_ / "bad/result.json";
    std::ofstream(file) << j.dump();
    const Outcome r = run("report " + scene + " " + file.string());  // would write next to it
    EXPECT_EQ(r.status, 2) << bad.key << "\n" << r.out;
    EXPECT_NE(r.out.find(file.string() + ": " + bad.key + ": "), std::string::npos) << r.out;
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(dir_ / "bad")) left.push_back(entry.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"result.json"}) << bad.key;
    const Outcome elsewhere = run("report " + scene + " " + file.string() + " -o " + (dir_ / "fresh").string());
    EXPECT_EQ(elsewhere.status, 2);
    EXPECT_FALSE(fs::exists(dir_ / "fresh")) << bad.key;
  }
  for (const char* text : {"", "{", "[1, 2]"}) {
    std::ofstream(dir_ / "bad/result.json") << text;
    const Outcome r =
        run("report " + scene + " " + (dir_ / "bad/result.json").string() + " -o " + (dir_ / "fresh").string());
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_NE(r.out.find("bad/result.json"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "fresh"));
  }
  EXPECT_EQ(run("report " + scene + " " + (dir_ / "none.json").string()).status, 2);
  EXPECT_EQ(run("report " + scene).status, 2);  // usage
}

// pagmo runs in the module heptaplan_pagmo, loaded only when a pagmo optimizer is selected.
TEST_F(Cli, TheCliDoesNotLinkPagmo) {
  // What ldd does: the dynamic loader lists the libraries the program needs, and stops.
  const Outcome libraries = run("--help", "LD_TRACE_LOADED_OBJECTS=1 ");
  ASSERT_EQ(libraries.status, 0) << libraries.out;
  EXPECT_NE(libraries.out.find("libc.so"), std::string::npos) << libraries.out;  // the listing is there
  EXPECT_EQ(libraries.out.find("pagmo"), std::string::npos) << libraries.out;
  EXPECT_EQ(libraries.out.find("boost_serialization"), std::string::npos) << libraries.out;
  // Nor cairo: PNGs are drawn in the module heptaplan_png, loaded by `report --png` only.
  EXPECT_EQ(libraries.out.find("cairo"), std::string::npos) << libraries.out;
  EXPECT_EQ(libraries.out.find("fontconfig"), std::string::npos) << libraries.out;
}

TEST_F(Cli, PngsWithoutTheirModuleFailNamingWhereItLookedAndWriteNothing) {
  const std::string scene = example("paper_case_1.yaml");
  ASSERT_EQ(run("plan " + scene + " -q -o " + (dir_ / "plan").string()).status, 0);
  const std::string result = (dir_ / "plan" / "result.json").string();
  const fs::path missing = dir_ / "nowhere" / "heptaplan_png.so";
  const Outcome report = run("report " + scene + " " + result + " -o " + (dir_ / "figures").string() + " --png",
                             "HEPTAPLAN_PNG_MODULE=" + missing.string() + " ");
  EXPECT_EQ(report.status, 2) << report.out;
  EXPECT_NE(report.out.find(missing.string() + " ($HEPTAPLAN_PNG_MODULE): no such file"), std::string::npos)
      << report.out;
  EXPECT_FALSE(fs::exists(dir_ / "figures")) << "nothing is written, not even the SVGs";
  // With the module found, the same command draws them.
  EXPECT_EQ(run("report " + scene + " " + result + " -o " + (dir_ / "figures").string() + " --png").status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "figures" / "joints.png"));
}

TEST_F(Cli, APagmoOptimizerWithoutItsModuleFailsNamingWhereItLooked) {
  const fs::path scene = write("sade.yaml", read(example("paper_case_1.yaml")) + "  optimizer: sade\n");
  const fs::path missing = dir_ / "nowhere" / "heptaplan_pagmo.so";
  const Outcome plan = run("plan " + scene.string() + " -o " + (dir_ / "out").string(),
                           "HEPTAPLAN_PAGMO_MODULE=" + missing.string() + " ");
  EXPECT_EQ(plan.status, 2) << plan.out;
  EXPECT_NE(plan.out.find("planner.optimizer sade"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find(missing.string() + " ($HEPTAPLAN_PAGMO_MODULE): no such file"), std::string::npos)
      << plan.out;
  EXPECT_NE(plan.out.find("HEPTAPLAN_PAGMO_MODULE"), std::string::npos) << plan.out;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing is written";

  // A file that loads but is not the module is refused as well.
  const Outcome other =
      run("plan " + scene.string() + " -o " + (dir_ / "out").string(), "HEPTAPLAN_PAGMO_MODULE=libm.so.6 ");
  EXPECT_EQ(other.status, 2) << other.out;
  EXPECT_NE(other.out.find("libm.so.6 ($HEPTAPLAN_PAGMO_MODULE): no heptaplan_pagmo_entry in it"), std::string::npos)
      << other.out;
}

TEST_F(Cli, ThePaperGaNeedsNoModule) {
  const fs::path scene = write("paper_ga.yaml", read(example("paper_case_1.yaml")) + "  optimizer: paper-ga\n");
  const Outcome plan = run("plan " + scene.string() + " -q -o " + (dir_ / "out").string(),
                           "HEPTAPLAN_PAGMO_MODULE=" + (dir_ / "nowhere.so").string() + " ");
  EXPECT_EQ(plan.status, 0) << plan.out;
  EXPECT_TRUE(fs::exists(dir_ / "out/result.json"));
}
