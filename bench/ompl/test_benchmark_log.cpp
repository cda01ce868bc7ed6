// The .log writer against a reader written from OMPL's documented grammar ("The benchmark
// logfile format", doc/markdown/benchmark.md in OMPL), not from the writer.
#include "benchmark_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

using namespace heptaplan::bench;

namespace {

// ---- a reader that follows the EBNF line by line ----

struct Reader {
  std::istringstream in;
  std::string peeked;
  bool has_peek = false;

  std::string line() {
    if (has_peek) return has_peek = false, peeked;
    std::string l;
    if (!std::getline(in, l)) throw std::runtime_error("unexpected end of log");
    return l;
  }
  const std::string& peek() {
    if (!has_peek) peeked = line(), has_peek = true;
    return peeked;
  }
  static bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  // "<int> <suffix>": the int.
  long count(const std::string& suffix) {
    const std::string l = line();
    if (!ends_with(l, " " + suffix)) throw std::runtime_error("expected '" + suffix + "', got '" + l + "'");
    return std::stol(l.substr(0, l.size() - suffix.size() - 1));
  }
  std::string prefixed(const std::string& prefix) {
    const std::string l = line();
    if (l.rfind(prefix, 0) != 0) throw std::runtime_error("expected '" + prefix + "', got '" + l + "'");
    return l.substr(prefix.size());
  }
  std::string multi_line() {
    if (line() != "<<<|") throw std::runtime_error("expected <<<|");
    std::string text;
    for (std::string l = line(); l != "|>>>"; l = line()) text += l + "\n";
    return text;
  }
};

LogExperiment parse(const std::string& text) {
  Reader r{std::istringstream(text), {}, false};
  LogExperiment e;
  // version ::= library_name " version " version_number EOL
  const std::string v = r.line();
  const std::size_t at = v.find(" version ");
  if (at == std::string::npos) throw std::runtime_error("no version line");
  e.library = v.substr(0, at);
  e.version = v.substr(at + 9);
  e.name = r.prefixed("Experiment ");
  if (Reader::ends_with(r.peek(), " experiment properties")) {
    const long n = r.count("experiment properties");
    for (long i = 0; i < n; ++i) {  // exp_property ::= name property_type "=" num EOL
      const std::string l = r.line();
      const std::size_t eq = l.find(" = ");
      e.properties.push_back({l.substr(0, eq), l.substr(eq + 3)});
    }
  }
  e.host = r.prefixed("Running on ");
  e.date = r.prefixed("Starting at ");
  e.setup = r.multi_line();
  if (r.peek() == "<<<|") e.cpuinfo = r.multi_line();
  e.seed = static_cast<unsigned long>(r.count("is the random seed"));
  auto real = [&](const std::string& suffix) {
    const std::string l = r.line();
    if (!Reader::ends_with(l, " " + suffix)) throw std::runtime_error("expected " + suffix);
    return std::stod(l.substr(0, l.size() - suffix.size() - 1));
  };
  e.time_limit = real("seconds per run");
  e.memory_limit = real("MB per run");
  if (Reader::ends_with(r.peek(), " runs per planner"))
    e.runs_per_planner = static_cast<int>(r.count("runs per planner"));
  e.total_time = real("seconds spent to collect the data");
  if (Reader::ends_with(r.peek(), " enum type") || Reader::ends_with(r.peek(), " enum types")) {
    const std::string l = r.line();
    const long n = std::stol(l.substr(0, l.find(' ')));
    for (long i = 0; i < n; ++i) {  // enum ::= enum_name "|" enum_values EOL
      std::vector<std::string> en;
      std::istringstream parts(r.line());
      for (std::string part; std::getline(parts, part, '|');) en.push_back(part);
      e.enums.push_back(en);
    }
  }
  const long planners = r.count("planners");
  for (long p = 0; p < planners; ++p) {
    LogPlanner planner;
    planner.name = r.line();
    const long common = r.count("common properties");
    for (long i = 0; i < common; ++i) {  // planner_property ::= property_name " = " property_value EOL
      const std::string l = r.line();
      const std::size_t eq = l.find(" = ");
      planner.common.push_back({l.substr(0, eq), l.substr(eq + 3)});
    }
    const long properties = r.count("properties for each run");
    for (long i = 0; i < properties; ++i) planner.properties.push_back(r.line());
    const long runs = r.count("runs");
    for (long i = 0; i < runs; ++i) {  // run_measurement ::= data "; " | data "; " run_measurement
      std::string l = r.line();
      std::vector<std::string> values;
      for (std::size_t begin = 0; begin < l.size();) {
        const std::size_t end = l.find("; ", begin);
        if (end == std::string::npos) throw std::runtime_error("a run value not ended by '; '");
        values.push_back(l.substr(begin, end - begin));
        begin = end + 2;
      }
      planner.runs.push_back(values);
    }
    if (r.line() != ".") throw std::runtime_error("planner data not ended by '.'");
    e.planners.push_back(planner);
  }
  std::string rest;
  if (std::getline(r.in, rest)) throw std::runtime_error("text after the last planner");
  return e;
}

LogExperiment sample() {
  LogExperiment e;
  e.version = "0.1.0";
  e.name = "paper case 1";
  e.properties = {{"dof INTEGER", "3"}, {"obstacles INTEGER", "5"}};
  e.host = "vm";
  e.date = "2026-12-13T20:40:00";
  e.setup = "line one\nline two, with = and ; inside\n";
  e.cpuinfo = "AMD EPYC\n";
  e.seed = 1;
  e.time_limit = 1.5;
  e.memory_limit = 0.0;
  e.runs_per_planner = 2;
  e.total_time = 0.25;
  e.enums = {{"status", "Unknown status", "Exact solution"}};
  LogPlanner a{
      "heptaplan", {{"population", "20"}}, {"time REAL", "solved BOOLEAN", "status ENUM", "peak jerk ratio REAL"}, {}};
  a.runs = {{log_real(0.1), log_bool(true), "1", log_real(0.99)}, {log_real(0.3), log_bool(false), "0", ""}};
  LogPlanner b{"geometric_RRTConnect", {}, {"time REAL", "segments INTEGER"}, {{log_real(1e-3), "4"}, {"nan", "7"}}};
  LogPlanner c{"trapezoid", {}, {"peak jerk ratio REAL"}, {{log_real(std::numeric_limits<double>::infinity())}}};
  e.planners = {a, b, c};
  return e;
}

std::string written(const LogExperiment& e) {
  std::ostringstream out;
  write_benchmark_log(out, e);
  return out.str();
}

}  // namespace

TEST(BenchmarkLog, RoundTripsThroughAReaderOfTheDocumentedGrammar) {
  const LogExperiment e = sample();
  const LogExperiment back = parse(written(e));
  EXPECT_EQ(back.library, "heptaplan");
  EXPECT_EQ(back.version, e.version);
  EXPECT_EQ(back.name, e.name);
  EXPECT_EQ(back.properties, e.properties);
  EXPECT_EQ(back.host, e.host);
  EXPECT_EQ(back.date, e.date);
  EXPECT_EQ(back.setup, e.setup);
  EXPECT_EQ(back.cpuinfo, e.cpuinfo);
  EXPECT_EQ(back.seed, e.seed);
  EXPECT_EQ(back.time_limit, e.time_limit);
  EXPECT_EQ(back.memory_limit, e.memory_limit);
  EXPECT_EQ(back.runs_per_planner, e.runs_per_planner);
  EXPECT_EQ(back.total_time, e.total_time);
  EXPECT_EQ(back.enums, e.enums);
  ASSERT_EQ(back.planners.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.planners[i].name, e.planners[i].name);
    EXPECT_EQ(back.planners[i].common, e.planners[i].common);
    EXPECT_EQ(back.planners[i].properties, e.planners[i].properties);
    EXPECT_EQ(back.planners[i].runs, e.planners[i].runs);
  }
  EXPECT_EQ(back.planners[2].runs[0][0], "inf");
}

TEST(BenchmarkLog, LinesAreExactlyAsTheGrammarSpells) {
  const std::string text = written(sample());
  for (const char* line : {"heptaplan version 0.1.0\n",
                           "Experiment paper case 1\n",
                           "2 experiment properties\n",
                           "dof INTEGER = 3\n",
                           "Running on vm\n",
                           "Starting at 2026-12-13T20:40:00\n",
                           "1 is the random seed\n",
                           "1.5 seconds per run\n",
                           "0 MB per run\n",
                           "2 runs per planner\n",
                           "0.25 seconds spent to collect the data\n",
                           "1 enum type\n",
                           "status|Unknown status|Exact solution\n",
                           "3 planners\n",
                           "1 common properties\n",
                           "population = 20\n",
                           "4 properties for each run\n",
                           "2 runs\n",
                           "0.1; 1; 1; 0.99; \n",
                           "0.3; 0; 0; ; \n",
                           "nan; 7; \n"})
    EXPECT_NE(text.find(line), std::string::npos) << line;
  EXPECT_EQ(text.substr(text.size() - 2), ".\n");
}

TEST(BenchmarkLog, RealsRoundTripExactly) {
  for (const double x : {0.1, 1.0 / 3.0, 1e-300, 12345.678, -2.5}) EXPECT_EQ(std::stod(log_real(x)), x);
  EXPECT_EQ(log_real(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(log_real(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(log_real(std::nan("")), "nan");
}

TEST(BenchmarkLog, RefusesWhatTheFormatCannotCarry) {
  auto refuses = [](auto change) {
    LogExperiment e = sample();
    change(e);
    std::ostringstream out;
    EXPECT_THROW(write_benchmark_log(out, e), std::invalid_argument);
  };
  refuses([](LogExperiment& e) { e.planners[0].runs[0].pop_back(); });   // wrong length
  refuses([](LogExperiment& e) { e.planners[0].runs[0][0] = "1; 2"; });  // a separator
  refuses([](LogExperiment& e) { e.planners[0].runs[0][0] = "two words"; });
  refuses([](LogExperiment& e) { e.planners[0].properties[0] = "time"; });       // no type
  refuses([](LogExperiment& e) { e.planners[0].properties[0] = "time TEXT"; });  // unknown type
  refuses([](LogExperiment& e) { e.planners[0].name = "two\nlines"; });
  refuses([](LogExperiment& e) { e.setup = "a\n|>>> b\n"; });  // ends the block early
  refuses([](LogExperiment& e) { e.host = "my host"; });
  refuses([](LogExperiment& e) { e.enums[0] = {"status"}; });
}
