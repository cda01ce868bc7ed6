// study.csv kept whole across interruptions, and read back to resume a study. Beside it,
// study.scene.yaml keeps the scene text the study was started with, so that a resumed study
// is known to continue the same experiment.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace heptaplan {

// A study folder that cannot be continued (or overwritten without --force). Bad input.
class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudyProgress {
  std::string csv;                   // study.csv as written so far: the header and one row per run
  std::vector<std::uint64_t> seeds;  // of the runs finished, in order
  int successes = 0;
};

// The finished runs of the study in `folder`, checked against the scene file and number of
// joints of the study to continue. Throws StudyError when study.csv or study.scene.yaml is
// missing, malformed or belongs to another scene file (or other settings in it).
StudyProgress read_study_progress(const std::filesystem::path& folder, const std::filesystem::path& scene_file,
                                  int dof);

// A copy of the scene file, saved beside study.csv (atomically) when a study starts.
void save_study_scene(const std::filesystem::path& folder, const std::filesystem::path& scene_file);

}  // namespace heptaplan
