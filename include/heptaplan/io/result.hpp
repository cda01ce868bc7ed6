// result.json and trajectory.csv: written whole or not at all, and read back.
#pragma once

#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace heptaplan {

// A result file that cannot be used. what() is "FILE: KEY: problem".
class ResultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// result.json's text; a piecewise path as path.pieces, the one-piece path as path.coefficients.
std::string to_json(const Result& result);
// A Result from result.json's text, for `problem` (its trajectory's robot); `source` names the
// text in messages. Keys beyond those a checker needs are optional. Throws ResultError when the
// text is malformed or does not fit the problem (another number of joints, say), and for
// path.pieces that path_defect refuses or that come with path.coefficients.
Result from_json(std::string_view text, const Problem& problem, const std::string& source = "result.json");
Result read_result(const std::filesystem::path& file, const Problem& problem);

// One row per sample, evenly spaced in time from 0 to T inclusive; write_outputs writes
// kTrajectoryRows of them.
inline constexpr int kTrajectoryRows = 1001;
std::string trajectory_csv(const Trajectory& trajectory, int rows = kTrajectoryRows);

// result.json and (on success) trajectory.csv into `folder`, created if missing. Both are
// written to temporary files first; nothing is renamed until both are complete.
void write_outputs(const std::filesystem::path& folder, const Result& result);

// The settings of `options` as result.json writes them: key and value text, in key order.
std::vector<std::pair<std::string, std::string>> settings_text(const Options& options);

}  // namespace heptaplan
