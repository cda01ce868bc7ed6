// Nothing lost: `heptaplan study` stopped by SIGINT or SIGTERM leaves a whole study.csv of
// the runs finished so far (and no temporary file), exits 130 or 143, and --resume continues
// it to exactly what an uninterrupted study writes; an existing study.csv is not overwritten
// without --force.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/free_space.yaml";

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The row without its last three fields (the timings, the only part that differs between runs).
std::string without_timing(const std::string& row) {
  std::size_t end = row.size();
  for (int i = 0; i < 3; ++i) end = row.rfind(',', end - 1);
  return row.substr(0, end);
}

// Starts the CLI with `args`, its output discarded; returns the child's pid.
pid_t start(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(HEPTAPLAN_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(HEPTAPLAN_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run(const std::vector<std::string>& args) { return wait_for(start(args)); }

// Waits until study.csv holds at least `rows` runs, then sends `signal` and returns the exit status.
int interrupt_after(pid_t pid, const fs::path& csv, std::size_t rows, int signal) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines(read(csv)).size() < rows + 1 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, signal);
  return wait_for(pid);
}

// Every line complete, the header first, seeds 1, 2, ... in order, as many fields as the header.
void expect_whole(const fs::path& dir) {
  const std::string text = read(dir / "study.csv");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut short";
  const auto rows = lines(text);
  ASSERT_GE(rows.size(), 1u);
  EXPECT_EQ(rows[0].rfind("seed,status,", 0), 0u);
  const auto fields = std::count(rows[0].begin(), rows[0].end(), ',');
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].rfind(std::to_string(i) + ",", 0), 0u) << rows[i];
    EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), fields) << rows[i];
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_TRUE(entry.path().filename() == "study.csv" || entry.path().filename() == "study.scene.yaml" ||
                entry.path().filename() == "study.svg")
        << "left behind: " << entry.path();
}

class StudyInterrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heptaplan_study_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StudyInterrupt, SigintAndSigtermLeaveAWholeCsvAndResumeMatchesAnUninterruptedStudy) {
  const fs::path out = dir_ / "out", csv = out / "study.csv";
  // SIGINT mid-study: exit 130, every finished run kept.
  EXPECT_EQ(interrupt_after(start({"study", kScene, "--runs", "100000", "-o", out.string()}), csv, 2, SIGINT), 130);
  expect_whole(out);
  const std::string after_sigint = read(csv);
  const std::size_t first = lines(after_sigint).size() - 1;
  ASSERT_GE(first, 2u);

  // Resumed, then SIGTERM: exit 143, the earlier rows untouched.
  EXPECT_EQ(interrupt_after(start({"study", kScene, "--runs", "100000", "-o", out.string(), "--resume"}), csv,
                            first + 1, SIGTERM),
            143);
  expect_whole(out);
  const std::string after_sigterm = read(csv);
  EXPECT_EQ(after_sigterm.compare(0, after_sigint.size(), after_sigint), 0);
  const std::size_t second = lines(after_sigterm).size() - 1;
  ASSERT_GT(second, first);

  // Resumed to completion: the same rows as one uninterrupted study, timings apart.
  const std::string total = std::to_string(second + 2);
  EXPECT_EQ(run({"study", kScene, "--runs", total, "-o", out.string(), "--resume"}), 0);
  expect_whole(out);
  EXPECT_EQ(run({"study", kScene, "--runs", total, "-o", (dir_ / "whole").string()}), 0);
  const auto resumed = lines(read(csv)), whole = lines(read(dir_ / "whole/study.csv"));
  ASSERT_EQ(resumed.size(), whole.size());
  ASSERT_EQ(resumed.size(), second + 3);
  for (std::size_t i = 1; i < whole.size(); ++i) EXPECT_EQ(without_timing(resumed[i]), without_timing(whole[i]));

  // Resuming a finished study runs nothing more.
  EXPECT_EQ(run({"study", kScene, "--runs", total, "-o", out.string(), "--resume"}), 0);
  EXPECT_EQ(lines(read(csv)).size(), second + 3);
}

TEST_F(StudyInterrupt, ExistingCsvIsKeptWithoutForceAndAnotherSceneIsNotResumed) {
  const fs::path out = dir_ / "out", csv = out / "study.csv";
  ASSERT_EQ(run({"study", kScene, "--runs", "2", "-o", out.string()}), 0);
  const std::string before = read(csv);
  EXPECT_EQ(run({"study", kScene, "--runs", "2", "-o", out.string()}), 2);
  EXPECT_EQ(read(csv), before);
  const std::string other = std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/five_links.yaml";
  EXPECT_EQ(run({"study", other, "--runs", "3", "-o", out.string(), "--resume"}), 2);
  EXPECT_EQ(run({"study", kScene, "--runs", "3", "--seed", "5", "-o", out.string(), "--resume"}), 2);
  EXPECT_EQ(read(csv), before);
  EXPECT_EQ(run({"study", kScene, "--runs", "1", "--seed", "9", "-o", out.string(), "--force"}), 0);
  const auto rows = lines(read(csv));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].rfind("9,", 0), 0u);
}

}  // namespace
