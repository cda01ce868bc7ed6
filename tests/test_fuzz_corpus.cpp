// Replays the fuzzers' seed corpora and every input they ever found a problem with
// (tests/fuzz/corpus, tests/fuzz/regressions) through the same code the fuzz targets run, in
// the normal build: each must load or be refused with the documented error, never crash.
#include "fuzz/targets.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace heptaplan {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& kind) {
  std::vector<fs::path> out;
  for (const char* set : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(HEPTAPLAN_SOURCE_DIR) / "tests/fuzz" / set / kind;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FuzzCorpus, EverySceneInputLoadsOrIsRefusedWithASceneError) {
  const auto files = inputs("scene");
  ASSERT_GE(files.size(), 10u);
  int loaded = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(loaded += fuzz::scene_input(read(file)));
  }
  EXPECT_GE(loaded, 6) << "the bundled scenes in the corpus must load";
}

TEST(FuzzCorpus, EveryResultInputIsReadOrRefusedWithAResultErrorAndVerifies) {
  const auto files = inputs("result");
  ASSERT_GE(files.size(), 5u);
  int verified = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(verified += fuzz::result_input(read(file), fuzz::result_problem()));
  }
  EXPECT_GE(verified, 1) << "paper case 1's own result must verify against paper case 1";
}

// The CLI's exit status for `args`, its messages in `messages`.
int cli(const std::string& args, const fs::path& messages) {
  const int raw = std::system((std::string(HEPTAPLAN_CLI) + " " + args + " > " + messages.string() + " 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Every regression scene exits 2 with a message naming the file and writes nothing; every
// regression result exits 2 the same way, or 1 (read, but not verified).
TEST(FuzzCorpus, CliRefusesEveryRegressionInputWithExitTwoAndAMessage) {
  const fs::path dir = fs::temp_directory_path() / ("heptaplan_regressions_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path messages = dir / "messages.txt";
  const std::string scene = std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/paper_case_1.yaml";
  for (const char* kind : {"scene", "result"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(HEPTAPLAN_SOURCE_DIR) / "tests/fuzz/regressions" / kind)) {
      const std::string file = entry.path().string();
      const std::string args = std::string(kind) == "scene" ? "plan " + file + " -q -o " + (dir / "out").string()
                                                            : "verify " + scene + " " + file;
      const int status = cli(args, messages);
      if (std::string(kind) == "result" && status == 1) continue;  // readable, and not verified
      EXPECT_EQ(status, 2) << args;
      EXPECT_EQ(read(messages).rfind("heptaplan: " + file + ":", 0), 0u) << read(messages);
      EXPECT_FALSE(fs::exists(dir / "out")) << "plan wrote output for " << file;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace heptaplan
