#include "benchmark_log.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace heptaplan::bench {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("OMPL benchmark log: " + what);
}

void one_line(const std::string& text, const std::string& what) {
  require(text.find_first_of("\r\n") == std::string::npos, what + " has a line break: '" + text + "'");
}

// A token that the reader splits on nothing else: no whitespace, no separators.
void token(const std::string& text, const std::string& what) {
  require(text.find_first_of(" \t\r\n;,|") == std::string::npos, what + " must be a single token: '" + text + "'");
}

void multi_line(std::ostream& out, const std::string& text, const std::string& what) {
  out << "<<<|\n";
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string line = text.substr(begin, end - begin);
    require(line.rfind("|>>>", 0) != 0, what + " has a line starting with |>>>");
    out << line << '\n';
    begin = end + 1;
  }
  out << "|>>>\n";
}

}  // namespace

std::string log_real(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

void write_benchmark_log(std::ostream& out, const LogExperiment& e) {
  token(e.library, "library name");
  token(e.version, "version");
  one_line(e.name, "experiment name");
  token(e.host, "host");
  one_line(e.date, "date");
  out << e.library << " version " << e.version << '\n';
  out << "Experiment " << e.name << '\n';
  if (!e.properties.empty()) {
    out << e.properties.size() << " experiment properties\n";
    for (const auto& [name, value] : e.properties) {
      one_line(name, "experiment property");
      token(value, "experiment property value");
      out << name << " = " << value << '\n';
    }
  }
  out << "Running on " << e.host << '\n';
  out << "Starting at " << e.date << '\n';
  multi_line(out, e.setup, "setup");
  multi_line(out, e.cpuinfo, "cpuinfo");
  out << e.seed << " is the random seed\n";
  out << log_real(e.time_limit) << " seconds per run\n";
  out << log_real(e.memory_limit) << " MB per run\n";
  out << e.runs_per_planner << " runs per planner\n";
  out << log_real(e.total_time) << " seconds spent to collect the data\n";
  if (!e.enums.empty()) {
    out << e.enums.size() << " enum type" << (e.enums.size() == 1 ? "" : "s") << '\n';
    for (const std::vector<std::string>& en : e.enums) {
      require(en.size() >= 2, "an enum needs a name and a value");
      for (std::size_t i = 0; i < en.size(); ++i) {
        one_line(en[i], "enum entry");
        require(en[i].find('|') == std::string::npos, "enum entry with '|': " + en[i]);
        out << (i ? "|" : "") << en[i];
      }
      out << '\n';
    }
  }
  out << e.planners.size() << " planners\n";
  for (const LogPlanner& p : e.planners) {
    one_line(p.name, "planner name");
    out << p.name << '\n';
    out << p.common.size() << " common properties\n";
    for (const auto& [name, value] : p.common) {
      one_line(name, "planner setting");
      one_line(value, "planner setting value");
      out << name << " = " << value << '\n';
    }
    out << p.properties.size() << " properties for each run\n";
    for (const std::string& property : p.properties) {
      one_line(property, "property");
      const std::size_t space = property.rfind(' ');
      require(space != std::string::npos && space > 0, "property without a type: '" + property + "'");
      const std::string type = property.substr(space + 1);
      require(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" || type == "ENUM",
              "unknown property type: '" + property + "'");
      out << property << '\n';
    }
    out << p.runs.size() << " runs\n";
    for (const std::vector<std::string>& run : p.runs) {
      require(run.size() == p.properties.size(), "a run of " + p.name + " has " + std::to_string(run.size()) +
                                                     " values for " + std::to_string(p.properties.size()) +
                                                     " properties");
      for (const std::string& value : run) {
        if (!value.empty()) token(value, "run value");
        out << value << "; ";
      }
      out << '\n';
    }
    out << ".\n";
  }
}

}  // namespace heptaplan::bench
