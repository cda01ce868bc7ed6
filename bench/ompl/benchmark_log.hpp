// OMPL's benchmark log format (the EBNF in OMPL's docs, "The benchmark logfile format", as
// written by ompl::tools::Benchmark::saveResultsToStream and read by ompl_benchmark_statistics,
// whose .db Planner Arena loads). Plain data in, text out; no OMPL needed.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace heptaplan::bench {

struct LogPlanner {
  std::string name;
  std::vector<std::pair<std::string, std::string>> common;  // "name = value" settings
  // Each "name TYPE", TYPE one of REAL, INTEGER, BOOLEAN, ENUM (the database column type).
  std::vector<std::string> properties;
  // One value per property and run: a number, "inf", "nan" or "" (missing; all three become
  // NULL in the database).
  std::vector<std::vector<std::string>> runs;
};

struct LogExperiment {
  std::string library = "heptaplan", version;  // the "LIBRARY version X" line
  std::string name;
  // Each {"name TYPE", value}: experiment properties (columns of the experiments table).
  std::vector<std::pair<std::string, std::string>> properties;
  std::string host, date;      // date: ISO 8601, e.g. 2026-12-13T20:40:00
  std::string setup, cpuinfo;  // free text, any number of lines
  unsigned long seed = 0;
  double time_limit = 0.0;    // s per run
  double memory_limit = 0.0;  // MB per run
  int runs_per_planner = 0;
  double total_time = 0.0;  // s spent to collect the data
  // Each {name, value 0 description, value 1 description, ...}.
  std::vector<std::vector<std::string>> enums;
  std::vector<LogPlanner> planners;
};

// Throws std::invalid_argument for what the format cannot carry: a name with a line break, a
// value with ';', ',' or whitespace, a run of the wrong length, or a multi-line text with a
// line that starts "|>>>".
void write_benchmark_log(std::ostream& out, const LogExperiment& experiment);

// A REAL value as the format wants it: shortest round-trip decimal, "inf", "-inf" or "nan".
std::string log_real(double value);
inline std::string log_bool(bool value) { return value ? "1" : "0"; }

}  // namespace heptaplan::bench
