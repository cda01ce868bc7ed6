// Hostile scene text: what the fuzzer found or could find, refused before it can crash, hang
// or exhaust memory, each with the file, line and key; and planner.time_limit.
#include "heptaplan/io/scene.hpp"

#include <gtest/gtest.h>

#include <string>

namespace heptaplan {
namespace {

const std::string kLink = "{length: 0.3, mass: 3, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 30}";
const std::string kScene = "robot:\n  links:\n    - " + kLink + "\nstart: {joints: [0.5]}\ngoal: {joints: [1.5]}\n";

// The SceneError's message, or "accepted".
std::string message(const std::string& text) {
  try {
    parse_scene(text, "test.yaml");
    return "accepted";
  } catch (const SceneError& e) {
    return e.what();
  }
}

TEST(HostileScene, DeepFlowNestingIsRefusedBeforeYamlCpp) {
  const std::string deep = "robot: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(message(deep), "test.yaml:1: scene: nested more than 64 levels deep");
  const std::string fine = "robot: " + std::string(60, '[') + std::string(60, ']') + "\n";
  EXPECT_EQ(message(fine), "test.yaml:1: robot: expected a map, got a list");
}

TEST(HostileScene, DeepBlockNestingIsRefusedNamingTheLine) {
  std::string deep = "robot:\n";
  for (int i = 1; i < 200; ++i) deep += std::string(static_cast<std::size_t>(i), ' ') + "a:\n";
  EXPECT_EQ(message(deep), "test.yaml:65: scene: nested more than 64 levels deep");
  std::string dashes;
  for (int i = 0; i < 100; ++i) dashes += "- ";
  EXPECT_EQ(message(dashes + "x\n"), "test.yaml:1: scene: nested more than 64 levels deep");
}

TEST(HostileScene, BracketsInQuotesAndCommentsDoNotCount) {
  const std::string brackets(200, '[');
  EXPECT_EQ(message("name: '" + brackets + "'\n# " + brackets + "\n" + kScene), "accepted");
  EXPECT_EQ(message("name: \"" + brackets + "\"\n" + kScene), "accepted");
}

TEST(HostileScene, TopLevelCommaThatLoopsYamlCppIsRefused) {
  // yaml-cpp's LoadAll yields empty documents forever on these (found by fuzz_scene).
  EXPECT_EQ(message("--- , \nb\xff 6\n"), "test.yaml:1: scene: not valid YAML: unexpected ','");
  EXPECT_EQ(message("- a\n,\n"), "test.yaml:2: scene: not valid YAML: unexpected ','");
  EXPECT_EQ(message("a: 1\n---\nb: 2\n"), "test.yaml:3: scene: expected one YAML document, found 2");
}

TEST(HostileScene, HugeFileIsRefused) {
  const std::string huge = kScene + "# " + std::string(5u << 20, 'x') + "\n";
  EXPECT_EQ(message(huge), "test.yaml:1: scene: the file is larger than 4 MiB");
}

TEST(HostileScene, PlannerSizesThatWouldExhaustMemoryAreRefused) {
  EXPECT_EQ(message(kScene + "planner: {population: 1e9}\n"),
            "test.yaml:6: planner.population: too large: 1e9 (at most 100000)");
  EXPECT_EQ(message(kScene + "planner: {samples: 2000000000}\n"),
            "test.yaml:6: planner.samples: too large: 2000000000 (at most 1000001)");
}

TEST(HostileScene, PolygonWithTooManyVerticesIsRefused) {
  std::string polygon = "obstacles:\n  - polygon: [";
  for (int i = 0; i < 10001; ++i) polygon.append("[").append(std::to_string(5 + i)).append(", 5], ");
  polygon += "[5, 6]]\n";
  EXPECT_EQ(message(kScene + polygon), "test.yaml:7: obstacles[0].polygon: more than 10000 vertices");
}

TEST(HostileScene, MoreThanAHundredLinksAreRefused) {
  std::string links = "robot:\n  links:\n";
  for (int i = 0; i < 101; ++i) links += "    - " + kLink + "\n";
  EXPECT_EQ(message(links + "start: {joints: [0.5]}\n"), "test.yaml:2: robot.links: more than 100 links");
}

TEST(TimeLimit, DefaultsToTenSecondsAndMustBePositive) {
  EXPECT_EQ(parse_scene(kScene, "test.yaml").options.time_limit, 10.0);
  EXPECT_EQ(parse_scene(kScene + "planner: {time_limit: 0.25}\n", "test.yaml").options.time_limit, 0.25);
  EXPECT_EQ(message(kScene + "planner:\n  time_limit: 0\n"),
            "test.yaml:7: planner.time_limit: must be positive, got 0");
  EXPECT_EQ(message(kScene + "planner:\n  time_limit: .inf\n"),
            "test.yaml:7: planner.time_limit: must be a finite number, got .inf");
  EXPECT_EQ(message(kScene + "planner:\n  time_limits: 1\n"),
            "test.yaml:7: planner.time_limits: unknown key (did you mean 'time_limit'?)");
}

}  // namespace
}  // namespace heptaplan
