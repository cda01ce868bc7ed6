// Piecewise paths in result.json (formats.md, "Piecewise paths" and `pieces`): written as
// `pieces` and read back bit for bit; every malformed piece refused with a message naming its
// key, by the reader and by the CLI (exit 2); and the independent checker
// (tools/check_result.py) accepts a piecewise result and its trajectory.csv, and rejects one
// with a broken knot or a gap.
#include "heptaplan/io/result.hpp"

#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "piecewise_fixture.hpp"
#include "test_texts.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

using namespace heptaplan;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const Scene& scene(const char* name) {
  static std::map<std::string, Scene> scenes;
  auto it = scenes.find(name);
  if (it == scenes.end())
    it = scenes.emplace(name, load_scene(std::string(HEPTAPLAN_SOURCE_DIR "/examples/") + name + ".yaml")).first;
  return it->second;
}

// Paper case 1's plan, cut at r = 0.37 and 0.8.
const Result& piecewise_result() {
  static const Result r = [] {
    const Scene& s = scene("paper_case_1");
    return test_paths::cut_result(plan(s.problem, s.options), {0.37, 0.8});
  }();
  return r;
}

std::string message(const std::string& text, const Problem& problem) {
  try {
    from_json(text, problem, "some/result.json");
    return "accepted";
  } catch (const ResultError& e) {
    return e.what();
  }
}

void expect_same_pieces(const JointPath& a, const JointPath& b) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t p = 0; p < a.pieces.size(); ++p) {
    EXPECT_EQ(a.pieces[p].begin, b.pieces[p].begin);
    EXPECT_EQ(a.pieces[p].end, b.pieces[p].end);
    EXPECT_EQ(a.pieces[p].joints, b.pieces[p].joints);
  }
}

int system_status(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class PiecesOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heptaplan_pieces_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST(ResultPieces, ThePathIsWrittenAsPiecesEachInItsOwnU) {
  const Result& r = piecewise_result();
  ASSERT_TRUE(r.path.path->piecewise());
  const json j = json::parse(to_json(r));
  EXPECT_FALSE(j["path"].contains("coefficients"));  // exactly one of the two keys
  ASSERT_EQ(j["path"]["pieces"].size(), 3u);
  EXPECT_EQ(j["path"]["pieces"][0]["r"], json({0.0, 0.37}));
  EXPECT_EQ(j["path"]["pieces"][1]["r"], json({0.37, 0.8}));
  EXPECT_EQ(j["path"]["pieces"][2]["r"], json({0.8, 1.0}));
  // Row k of piece p, evaluated at u, is joint k at r = begin + u (end - begin).
  const JointPath& path = *r.path.path;
  for (std::size_t p = 0; p < 3; ++p) {
    const json& piece = j["path"]["pieces"][p];
    ASSERT_EQ(piece["coefficients"].size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const std::vector<double> c = piece["coefficients"][k];
      ASSERT_EQ(c.size(), 8u);
      const double u = 0.3, r0 = piece["r"][0], r1 = piece["r"][1];
      double theta = 0.0;
      for (int i = 7; i >= 0; --i) theta = theta * u + c[static_cast<std::size_t>(i)];
      EXPECT_NEAR(theta, path.value(k, r0 + u * (r1 - r0)), 1e-12);
    }
  }
}

TEST(ResultPieces, APiecewiseResultRoundTripsExactly) {
  const Scene& s = scene("paper_case_1");
  const Result& r = piecewise_result();
  const Result back = from_json(to_json(r), s.problem);
  ASSERT_TRUE(back.path.path && back.trajectory);
  expect_same_pieces(*back.path.path, *r.path.path);
  expect_same_pieces(back.trajectory->path(), r.trajectory->path());
  EXPECT_EQ(to_json(back), to_json(r));
}

TEST(ResultPieces, AOnePieceResultKeepsItsCoefficients) {
  const Scene& s = scene("free_space");
  const json j = json::parse(to_json(plan(s.problem, s.options)));
  EXPECT_TRUE(j["path"].contains("coefficients"));
  EXPECT_FALSE(j["path"].contains("pieces"));
}

TEST(ResultPieces, MalformedPiecesAreRefusedNamingTheKey) {
  const Scene& s = scene("paper_case_1");
  const json good = json::parse(to_json(piecewise_result()));
  ASSERT_EQ(message(good.dump(), s.problem), "accepted");
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& j) { j["path"]["coefficients"] = j["path"]["pieces"][0]["coefficients"]; }, "path.pieces: given"},
      {[](json& j) { j["path"].erase("pieces"); }, "path.coefficients: missing"},
      {[](json& j) { j["path"]["pieces"] = json::array(); }, "path.pieces: expected a list"},
      {[](json& j) { j["path"]["pieces"] = 3; }, "path.pieces: expected a list"},
      {[](json& j) { j["path"]["pieces"][1] = 3; }, "path.pieces[1]: expected"},
      {[](json& j) { j["path"]["pieces"][1].erase("r"); }, "path.pieces[1].r: missing"},
      {[](json& j) { j["path"]["pieces"][1]["r"] = {0.37}; }, "path.pieces[1].r: expected [begin, end]"},
      {[](json& j) { j["path"]["pieces"][1]["r"][1] = "0.8"; }, "path.pieces[1].r[1]: expected a number"},
      {[](json& j) { j["path"]["pieces"][2].erase("coefficients"); }, "path.pieces[2].coefficients: missing"},
      {[](json& j) { j["path"]["pieces"][0]["coefficients"].erase(1); }, "path.pieces[0].coefficients: 2 rows but"},
      {[](json& j) { j["path"]["pieces"][1]["coefficients"][2].erase(0); },
       "path.pieces[1].coefficients[2]: expected 8"},
      {[](json& j) { j["path"]["pieces"][1]["coefficients"][2][5] = nullptr; },
       "path.pieces[1].coefficients[2][5]: expected a number"},
      {[](json& j) { j["path"]["pieces"][1]["r"][0] = 0.37 + 1e-9; }, "path.pieces: piece 1 begins at"},  // gap
      {[](json& j) { j["path"]["pieces"][1]["r"][0] = 0.3; }, "path.pieces: piece 1 begins at"},          // overlap
      {[](json& j) { std::swap(j["path"]["pieces"][1], j["path"]["pieces"][2]); }, "path.pieces: piece 1 begins at"},
      {[](json& j) { j["path"]["pieces"][2]["r"][1] = 0.99; }, "path.pieces: the last piece ends"},
      {[](json& j) { j["path"]["pieces"][0]["r"][0] = 0.01; }, "path.pieces: piece 0 begins at"},
      {[](json& j) { j["path"]["pieces"][1]["r"][1] = 0.37, j["path"]["pieces"][2]["r"][0] = 0.37; },
       "path.pieces: piece 1 has no length"},
      {[](json& j) {
         j["path"]["pieces"][1]["coefficients"][0][0] =
             j["path"]["pieces"][1]["coefficients"][0][0].get<double>() + 1e-6;
       },
       "path.pieces: at the knot r = 0.37, joint 1's angle"},
      {[](json& j) {
         j["path"]["pieces"][2]["coefficients"][2][3] =
             j["path"]["pieces"][2]["coefficients"][2][3].get<double>() + 1e-3;
       },
       "path.pieces: at the knot r = 0.8, joint 3's derivative 3"},
  };
  for (const auto& [spoil, prefix] : cases) {
    json j = good;
    spoil(j);
    const std::string m = message(j.dump(), s.problem);
    EXPECT_EQ(m.rfind("some/result.json: " + prefix, 0), 0u) << m;
  }
  // Another arm: the row count is checked per piece.
  const std::string m = message(good.dump(), scene("five_links").problem);
  EXPECT_EQ(m.rfind("some/result.json: path.pieces[0].coefficients: 3 rows but the scene's arm has 5", 0), 0u) << m;
}

// A failed search without a path writes "coefficients": null, and that still reads.
TEST(ResultPieces, AResultWithoutAPathNeedsNeitherKey) {
  const Scene& s = scene("paper_case_1");
  json j = json::parse(to_json(piecewise_result()));
  j["status"] = "no_collision_free_path";
  j["path"].erase("pieces");
  j["path"]["coefficients"] = nullptr;
  EXPECT_EQ(message(j.dump(), s.problem), "accepted");
}

TEST_F(PiecesOnDisk, TheCliRefusesAMalformedPieceWithExitTwoAndItsKey) {
  json j = json::parse(to_json(piecewise_result()));
  j["path"]["pieces"][1]["r"][0] = 0.36;
  const fs::path file = dir_ / "result.json", messages = dir_ / "messages.txt";
  std::ofstream(file) << j.dump();
  const std::string scene_file = HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml";
  for (const char* command : {"verify", "report"}) {
    const int status = system_status(std::string(HEPTAPLAN_CLI) + " " + command + " " + scene_file + " " +
                                     file.string() + " > " + messages.string() + " 2>&1");
    EXPECT_EQ(status, 2) << command;
    EXPECT_EQ(read(messages).rfind("heptaplan: " + file.string() + ": path.pieces: piece 1 begins at r = 0.36", 0), 0u)
        << read(messages);
  }
}

#ifdef HEPTAPLAN_CHECKER_PYTHON
// The checker written from the contract alone evaluates the pieces (and trajectory.csv) itself.
TEST_F(PiecesOnDisk, TheIndependentCheckerAcceptsPiecesAndRejectsBrokenOnes) {
  const std::string scene_file = HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml";
  auto check = [&](const fs::path& target) {
    return system_status(std::string(HEPTAPLAN_CHECKER_PYTHON) + " " + HEPTAPLAN_SOURCE_DIR +
                         "/tools/check_result.py " + scene_file + " " + target.string() + " > " +
                         (dir_ / "check.txt").string() + " 2>&1");
  };
  write_outputs(dir_ / "good", piecewise_result());
  EXPECT_EQ(check(dir_ / "good"), 0) << read(dir_ / "check.txt");
  EXPECT_NE(read(dir_ / "check.txt").find("PASS knot continuity"), std::string::npos) << read(dir_ / "check.txt");

  const json good = json::parse(read(dir_ / "good/result.json"));
  fs::create_directories(dir_ / "bad");
  json j = good;  // a jump in joint 2's acceleration at r = 0.37: not C3
  j["path"]["pieces"][1]["coefficients"][1][2] = j["path"]["pieces"][1]["coefficients"][1][2].get<double>() + 1e-4;
  std::ofstream(dir_ / "bad/result.json") << j.dump();
  EXPECT_EQ(check(dir_ / "bad/result.json"), 1) << read(dir_ / "check.txt");
  EXPECT_NE(read(dir_ / "check.txt").find("FAIL knot continuity"), std::string::npos) << read(dir_ / "check.txt");

  j = good;  // a gap: not a tiling, unreadable
  j["path"]["pieces"][2]["r"][0] = 0.8 + 1e-9;
  std::ofstream(dir_ / "bad/result.json") << j.dump();
  EXPECT_EQ(check(dir_ / "bad/result.json"), 2) << read(dir_ / "check.txt");

  j = good;  // both keys
  j["path"]["coefficients"] = j["path"]["pieces"][0]["coefficients"];
  std::ofstream(dir_ / "bad/result.json") << j.dump();
  EXPECT_EQ(check(dir_ / "bad/result.json"), 2) << read(dir_ / "check.txt");

  j = good;  // too short: the velocity limits fail, measured on the pieces
  j["trajectory"]["duration"] = j["trajectory"]["duration"].get<double>() * 0.5;
  std::ofstream(dir_ / "bad/result.json") << j.dump();
  EXPECT_EQ(check(dir_ / "bad/result.json"), 1) << read(dir_ / "check.txt");
}
#endif

// Whatever is put in place of any part of `pieces`, reading ends in a Result or a ResultError.
TEST(ResultPieces, AnyMalformedPieceIsAResultErrorNeverACrash) {
  const Scene& s = scene("paper_case_1");
  const json good = json::parse(to_json(piecewise_result()));
  const std::vector<json> values = {nullptr,
                                    "x",
                                    -1,
                                    0,
                                    1e308,
                                    -1e308,
                                    0.5,
                                    true,
                                    json::array(),
                                    json::object(),
                                    json::array({0.0}),
                                    json::array({json::array()}),
                                    json::array({0.0, 1.0, 2.0})};
  std::mt19937_64 rng(3);
  int refused = 0, read = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    json j = good;
    json* at = &j["path"]["pieces"];
    // Walk down a random route into the pieces, then replace or remove what is there.
    for (int depth = static_cast<int>(rng() % 4); depth > 0 && (at->is_array() || at->is_object()) && !at->empty();
         --depth) {
      auto it = at->begin();
      std::advance(it, static_cast<long>(rng() % at->size()));
      at = &*it;
    }
    if (rng() % 4 == 0 && at != &j["path"]["pieces"])
      *at = nullptr;
    else
      *at = values[rng() % values.size()];
    try {
      from_json(j.dump(), s.problem);
      ++read;
    } catch (const ResultError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 2500);  // nearly every change breaks the tiling, a knot or a shape
  EXPECT_EQ(refused + read, 3000);
}

// trajectory.csv samples the Trajectory: at a knot (a row at r = 0.37 exactly, which the piece
// that begins there evaluates) every column equals the limit from the piece that ends there.
// The knot's jerk is changed so that the two pieces are not one polynomial cut in two.
TEST(ResultPieces, TrajectoryCsvIsContinuousAcrossAKnot) {
  const Result& planned = piecewise_result();
  const Trajectory& one = *planned.trajectory;
  const JointPath path = test_paths::cut_path(one.path(), {0.37, 0.8}, 2.0);
  ASSERT_EQ(path_defect(path, 3), "");
  const Trajectory trajectory(one.robot(), path, one.duration());
  const std::vector<std::vector<double>> rows = test_texts::csv_rows(trajectory_csv(trajectory, 101));
  ASSERT_EQ(rows.size(), 101u);
  const std::vector<double>& at = rows[37];  // r = 37 / 100 == 0.37
  const double t = trajectory.duration();
  ASSERT_EQ(at[0], 0.37 * t);
  // The left piece's own polynomial at its end, u = 1, through the chain rule.
  const PathPiece& left = path.pieces[0];
  const double length = left.end - left.begin;
  std::vector<double> q(3), qd(3), qdd(3), jerk(3);
  for (int k = 0; k < 3; ++k) {
    const Coefficients& c = left.joints[static_cast<std::size_t>(k)];
    double v[4] = {0, 0, 0, 0};
    for (int i = 0; i < 8; ++i) {
      v[0] += c[static_cast<std::size_t>(i)];
      v[1] += i * c[static_cast<std::size_t>(i)];
      v[2] += i * (i - 1) * c[static_cast<std::size_t>(i)];
      v[3] += i * (i - 1) * (i - 2) * c[static_cast<std::size_t>(i)];
    }
    q[k] = v[0];
    qd[k] = v[1] / length / t;
    qdd[k] = v[2] / (length * length) / (t * t);
    jerk[k] = v[3] / (length * length * length) / (t * t * t);
  }
  State s;
  const Trajectory left_only(one.robot(), JointPath::single(left.joints), t * length);  // u = t / (T L)
  left_only.dynamics_at(1.0, s);  // the left piece alone, at its end: its torque
  const std::vector<double>& tau = s.torque;
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(near(at[1 + k], q[k])) << k << ": " << at[1 + k] << " vs " << q[k];
    EXPECT_TRUE(near(at[4 + k], qd[k])) << k << ": " << at[4 + k] << " vs " << qd[k];
    EXPECT_TRUE(near(at[7 + k], qdd[k])) << k << ": " << at[7 + k] << " vs " << qdd[k];
    EXPECT_TRUE(near(at[10 + k], jerk[k])) << k << ": " << at[10 + k] << " vs " << jerk[k];
    EXPECT_TRUE(near(at[13 + k], tau[k])) << k << ": " << at[13 + k] << " vs " << tau[k];
  }
  // And the knot's jerk is the changed one: this is not the plan's motion.
  EXPECT_FALSE(near(at[10], one.state(0.37 * t).jerk[0]));
}
