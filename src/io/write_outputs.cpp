// result.json and trajectory.csv into a folder, both or neither.
#include "heptaplan/io/result.hpp"

#include "io/atomic_file.hpp"

namespace heptaplan {

void write_outputs(const std::filesystem::path& folder, const Result& result) {
  std::filesystem::create_directories(folder);
  const auto json_file = folder / "result.json", csv_file = folder / "trajectory.csv";
  const auto json_tmp = write_temporary(json_file, to_json(result));
  std::filesystem::path csv_tmp;
  if (result.trajectory) {
    try {
      csv_tmp = write_temporary(csv_file, trajectory_csv(*result.trajectory));
    } catch (...) {
      std::filesystem::remove(json_tmp);
      throw;
    }
  }
  if (!csv_tmp.empty())
    std::filesystem::rename(csv_tmp, csv_file);
  else
    std::filesystem::remove(csv_file);  // a trajectory of an earlier run would mislead
  std::filesystem::rename(json_tmp, json_file);
}

}  // namespace heptaplan
