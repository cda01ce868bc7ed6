// The paper's mode (paper-ga path search + the paper's duration GA) pinned to the results it
// gave before the feasibility-rule optimizers were added: every number that defines or
// describes the motion must stay bit-identical. Regenerate (only on purpose) with
// HEPTAPLAN_WRITE_GOLDEN=1 build/tests/test_paper_golden.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace heptaplan;
using nlohmann::json;

namespace {

const std::string kGolden = std::string(HEPTAPLAN_SOURCE_DIR) + "/tests/golden/paper_mode.json";

struct Case {
  const char* scene;
  std::uint64_t seed;
  DurationSearch duration = DurationSearch::ga;
};
// Successes and failures of the death penalty, 3 and 5 links, with and without gravity
// (vertical_plane's file asks for the exact duration).
const Case kCases[] = {{"paper_case_1", 1}, {"paper_case_1", 7}, {"paper_case_2", 2},
                       {"paper_case_3", 3}, {"free_space", 1},   {"vertical_plane", 2, DurationSearch::exact},
                       {"five_links", 1}};

Scene paper_mode(const Case& c) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + c.scene + ".yaml");
  s.options.seed = c.seed;
  s.options.path.optimizer = Optimizer::paper_ga;
  s.options.duration.search = c.duration;
  return s;
}

// What the paper's mode decides: the motion, its claims and both searches' records (the duration
// GA's 1000-entry history is left out for size; its escape and evolved individuals pin it).
json pinned(const Result& r) {
  json j = json::parse(to_json(r));
  json out = {{"status", j["status"]}, {"clearance", j["clearance"]}};
  for (const char* key : {"intervals", "tolerance"}) out["certificate"][key] = j["certificate"][key];
  for (const char* key : {"coefficients", "fitness", "joint_distance", "escape_generation", "history", "escape",
                          "evolved", "evaluations", "rejected_by_certificate"})
    out["path"][key] = j["path"][key];
  for (const char* key : {"duration", "fitness", "peak", "feasible_duration", "binding", "escape", "evolved"})
    if (j["trajectory"].contains(key)) out["trajectory"][key] = j["trajectory"][key];
  return out;
}

std::string key(const Case& c) { return std::string(c.scene) + "/" + std::to_string(c.seed); }

json pinned(const Case& c) {
  const Scene s = paper_mode(c);
  return pinned(plan(s.problem, s.options));
}

}  // namespace

TEST(PaperModeGolden, BitIdenticalToThePinnedResults) {
  if (std::getenv("HEPTAPLAN_WRITE_GOLDEN")) {
    json all;
    for (const Case& c : kCases) all[key(c)] = pinned(c);
    std::ofstream(kGolden) << all.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << kGolden;
  }
  std::ifstream in(kGolden);
  ASSERT_TRUE(in) << kGolden;
  const json golden = json::parse(in);
  for (const Case& c : kCases) {
    ASSERT_TRUE(golden.contains(key(c))) << key(c);
    EXPECT_EQ(pinned(c), golden[key(c)]) << key(c);
  }
}
