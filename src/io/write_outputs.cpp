// result.json and trajectory.csv into a folder, both or neither.
#include "heptaplan/io/result.hpp"

#include "io/atomic_file.hpp"
#include "io/trajectory_csv.hpp"

#include <optional>

namespace heptaplan {

void write_outputs(const std::filesystem::path& folder, const Result& result) {
  std::filesystem::create_directories(folder);
  const auto csv_file = folder / "trajectory.csv";
  AtomicFile json(folder / "result.json");
  json.write(to_json(result));
  json.finish();
  std::optional<AtomicFile> csv;
  if (result.trajectory) {
    csv.emplace(csv_file);
    trajectory_csv_pieces(*result.trajectory, kTrajectoryRows, csv->sink());
    csv->finish();
    csv->commit();
  } else {
    std::filesystem::remove(csv_file);  // a trajectory of an earlier run would mislead
  }
  json.commit();
}

}  // namespace heptaplan
