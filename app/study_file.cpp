#include "study_file.hpp"

#include "io/atomic_file.hpp"

#include "heptaplan/io/result.hpp"
#include "heptaplan/study.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace heptaplan {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSceneCopy = "study.scene.yaml";

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StudyError(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

StudyProgress read_study_progress(const fs::path& folder, const fs::path& scene_file, int dof) {
  const fs::path csv_file = folder / "study.csv";
  StudyProgress progress;
  progress.csv = read_text(csv_file);
  if (read_text(folder / kSceneCopy) != read_text(scene_file))
    throw StudyError((folder / kSceneCopy).string() +
                     ": the study was started with another scene (or other planner settings); "
                     "use --force to start over");
  const std::string header = study_csv_header(dof);
  if (progress.csv.compare(0, header.size(), header) != 0)
    throw StudyError(csv_file.string() + ":1: not the header of a study of a " + std::to_string(dof) + "-link arm");
  const auto fields = std::count(header.begin(), header.end(), ',');
  std::istringstream rows(progress.csv.substr(header.size()));
  std::string row;
  for (int line = 2; std::getline(rows, row); ++line) {
    auto bad = [&](const std::string& why) {
      return StudyError(csv_file.string() + ":" + std::to_string(line) + ": " + why);
    };
    std::uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(row.data(), row.data() + row.size(), seed);
    if (ec != std::errc() || end == row.data() + row.size() || *end != ',') throw bad("expected a seed first");
    if (!progress.seeds.empty() && seed != progress.seeds.back() + 1)
      throw bad("seed " + std::to_string(seed) + " does not follow seed " + std::to_string(progress.seeds.back()));
    if (std::count(row.begin(), row.end(), ',') != fields)
      throw bad("expected " + std::to_string(fields + 1) + " fields");
    const std::size_t from = static_cast<std::size_t>(end - row.data()) + 1;
    const std::string status = row.substr(from, row.find(',', from) - from);
    if (status != "success" && status != "no_collision_free_path" && status != "no_feasible_duration")
      throw bad("unknown status '" + status + "'");
    progress.seeds.push_back(seed);
    progress.successes += status == "success";
  }
  if (!progress.csv.empty() && progress.csv.back() != '\n')
    throw StudyError(csv_file.string() + ": the last row is incomplete");
  return progress;
}

void save_study_scene(const fs::path& folder, const fs::path& scene_file) {
  write_atomically(folder / kSceneCopy, read_text(scene_file));
}

}  // namespace heptaplan
