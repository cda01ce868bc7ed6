// result.json and trajectory.csv, written whole or not at all, and read back.
#pragma once

#include "heptaplan/planner.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace heptaplan {

// A result file that cannot be used. what() names the file and the key.
class ResultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string result_json(const Result& result);
// One row per sample, evenly spaced in time from 0 to T inclusive.
std::string trajectory_csv(const Robot& robot, const JointPath& path, double duration, int rows = 1001);

// Writes `content` to `file` by way of a temporary file in the same folder and a rename.
// `sync` flushes the temporary file to disk first; files that can be redrawn from result.json
// (the figures) skip that and stay atomic.
void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync = true);
// result.json and (on success) trajectory.csv into `folder`, created if missing. Both are
// written to temporary files first; nothing is renamed until both are complete.
void write_outputs(const std::filesystem::path& folder, const Scene& scene, const Result& result);

// What a checker needs of a result.json: status, coefficients, duration and the claims.
struct ResultFile {
  std::string status;
  std::vector<Coefficients> coefficients;
  std::optional<double> duration;
  std::optional<double> path_fitness, trajectory_fitness, clearance;
  std::optional<Peaks> peak;

  // Optional keys, for figures and the report: absent ones stay empty, malformed ones throw.
  std::string scene, duration_search, binding;  // duration_search: "ga" or "exact"
  std::optional<std::uint64_t> seed;
  std::optional<int> escape_generation, duration_escape_generation;
  std::vector<double> path_history, duration_history, joint_distance;
  std::optional<std::pair<double, double>> feasible_duration;
  std::optional<bool> torque_certified;
  std::vector<std::pair<std::string, std::string>> settings;  // key and value as written
  std::optional<double> total_seconds;
};
ResultFile read_result(const std::filesystem::path& file);
ResultFile parse_result(const std::string& text, const std::string& source);

}  // namespace heptaplan
