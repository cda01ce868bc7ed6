#include "heptaplan/io/result.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/kinematics.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace heptaplan {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json peaks_json(const Peaks& p) {
  return {{"velocity", p.velocity},
          {"acceleration", p.acceleration},
          {"jerk", p.jerk},
          {"torque", p.torque}};
}

json individual_json(const std::optional<GaIndividual>& i) {
  if (!i) return nullptr;
  return {{"generation", i->generation}, {"fitness", i->fitness}, {"genes", i->genes}};
}

json settings_json(const PlannerOptions& o) {
  return {{"seed", o.seed},
          {"population", o.population},
          {"path_generations", o.path_generations},
          {"trajectory_generations", o.trajectory_generations},
          {"mutation_rate", o.mutation_rate},
          {"selection_rate", o.selection_rate},
          {"coefficient_range", {o.coefficient_min, o.coefficient_max}},
          {"duration_range", {o.duration_min, o.duration_max}},
          {"torque_weight", o.torque_weight},
          {"samples", o.samples},
          {"duration_search", o.duration_search == DurationSearch::exact ? "exact" : "ga"},
          {"optimizer", to_string(o.optimizer)},
          {"evaluations", o.evaluations},
          {"optimizer_population", o.optimizer_population},
          {"lanes", o.lanes},
          {"min_clearance", o.min_clearance},
          {"time_limit", o.time_limit}};
}

// Shortest text that reads back as the same double.
std::string number(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ResultError(source + ": " + key + ": " + what);
}

double finite_number(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_number()) fail(source, key, "expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(source, key, "must be finite");
  return x;
}

std::optional<double> optional_finite(const json& parent, const char* name, const std::string& source,
                                      const std::string& key) {
  if (!parent.contains(name) || parent[name].is_null()) return std::nullopt;
  return finite_number(parent[name], source, key);
}

std::vector<double> number_list(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_array()) fail(source, key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(finite_number(j[i], source, key + "[" + std::to_string(i) + "]"));
  return out;
}

const json& member(const json& j, const char* name, const std::string& source, const std::string& key) {
  if (!j.is_object() || !j.contains(name)) fail(source, key, "missing");
  return j[name];
}

// The value at `name` when present and not null, checked by `read`.
template <class Read>
auto optional_key(const json& parent, const char* name, const std::string& key, Read read)
    -> std::optional<decltype(read(parent, key))> {
  if (!parent.is_object() || !parent.contains(name) || parent[name].is_null()) return std::nullopt;
  return read(parent[name], key);
}

// Everything the figures and the report show beyond what a checker needs.
void parse_extras(const json& j, const std::string& source, ResultFile& r) {
  const auto text = [&](const json& v, const std::string& key) {
    if (!v.is_string()) fail(source, key, "expected a string");
    return v.get<std::string>();
  };
  const auto list = [&](const json& v, const std::string& key) { return number_list(v, source, key); };
  const auto generation = [&](const json& v, const std::string& key) {
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 1'000'000'000)
      fail(source, key, "expected a generation (an integer >= 1)");
    return v.get<int>();
  };
  const json none = json::object();
  const json& path = j.contains("path") && j["path"].is_object() ? j["path"] : none;
  const json& trajectory = j.contains("trajectory") && j["trajectory"].is_object() ? j["trajectory"] : none;
  r.scene = optional_key(j, "scene", "scene", text).value_or("");
  r.seed = optional_key(j, "seed", "seed", [&](const json& v, const std::string& key) {
    if (!v.is_number_unsigned()) fail(source, key, "expected an integer >= 0");
    return v.get<std::uint64_t>();
  });
  r.escape_generation = optional_key(path, "escape_generation", "path.escape_generation", generation);
  r.path_history = optional_key(path, "history", "path.history", list).value_or(std::vector<double>{});
  r.joint_distance = optional_key(path, "joint_distance", "path.joint_distance", list).value_or(std::vector<double>{});
  r.duration_history = optional_key(trajectory, "history", "trajectory.history", list).value_or(std::vector<double>{});
  if (trajectory.contains("escape") && !trajectory["escape"].is_null())
    r.duration_escape_generation = generation(member(trajectory["escape"], "generation", source,
                                                     "trajectory.escape.generation"),
                                              "trajectory.escape.generation");
  r.duration_search = optional_key(trajectory, "search", "trajectory.search", text).value_or("");
  r.binding = optional_key(trajectory, "binding", "trajectory.binding", text).value_or("");
  r.feasible_duration = optional_key(trajectory, "feasible_duration", "trajectory.feasible_duration",
                                     [&](const json& v, const std::string& key) {
                                       const std::vector<double> x = list(v, key);
                                       if (x.size() != 2) fail(source, key, "expected [min, max]");
                                       return std::pair(x[0], x[1]);
                                     });
  r.torque_certified = optional_key(trajectory, "torque_certified", "trajectory.torque_certified",
                                    [&](const json& v, const std::string& key) {
                                      if (!v.is_boolean()) fail(source, key, "expected true or false");
                                      return v.get<bool>();
                                    });
  if (j.contains("settings") && !j["settings"].is_null()) {
    if (!j["settings"].is_object()) fail(source, "settings", "expected an object");
    for (const auto& [key, value] : j["settings"].items())
      r.settings.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
  }
  if (j.contains("timing") && j["timing"].is_object())
    r.total_seconds = optional_finite(j["timing"], "total_seconds", source, "timing.total_seconds");
}

}  // namespace

std::string result_json(const Result& r) {
  json path = nullptr, trajectory;
  if (r.path) {
    json rows = json::array();
    for (const Coefficients& c : r.path->joints) rows.push_back(c);
    path = {{"coefficients", rows}, {"fitness", r.path_fitness}, {"joint_distance", r.joint_distance}};
  } else {
    path = {{"coefficients", nullptr}, {"fitness", 0.0}, {"joint_distance", nullptr}};
  }
  path["escape_generation"] = r.escape_generation() ? json(*r.escape_generation()) : json(nullptr);
  path["history"] = r.path_history;
  path["escape"] = individual_json(r.path_escape);
  path["evolved"] = individual_json(r.path_evolved);
  path["evaluations"] = r.path_evaluations;
  path["rejected_by_certificate"] = r.path_rejected;
  path["optimizer"] = to_string(r.settings.optimizer);
  path["restarts"] = r.path_restarts;
  path["samples_added"] = r.path_samples_added;
  path["violation"] = optional_number(r.path_violation);

  trajectory = {{"duration", optional_number(r.duration)},
                {"fitness", r.trajectory_fitness},
                {"peak", r.peak ? peaks_json(*r.peak) : json(nullptr)},
                {"search", r.settings.duration_search == DurationSearch::exact ? "exact" : "ga"}};
  if (r.path) {
    trajectory["feasible_duration"] = {r.feasible_min, r.feasible_max};
    trajectory["binding"] = r.binding;
    trajectory["torque_certified"] = r.torque_certified;
    trajectory["torque_points_added"] = r.torque_points_added;
  }
  if (!r.duration_history.empty()) {
    trajectory["history"] = r.duration_history;
    trajectory["escape"] = individual_json(r.duration_escape);
    trajectory["evolved"] = individual_json(r.duration_evolved);
  }
  json out = {{"scene", r.scene},
              {"status", to_string(r.status)},
              {"seed", r.seed},
              {"path", path},
              {"trajectory", trajectory},
              {"clearance", optional_number(r.clearance)},
              {"certificate", {{"intervals", r.certificate_intervals}, {"tolerance", 1e-6},
                               {"min_clearance", r.settings.min_clearance}}},
              {"settings", settings_json(r.settings)},
              {"time_limit_reached", r.time_limit_reached},
              {"timing", {{"path_seconds", r.path_seconds},
                          {"duration_seconds", r.duration_seconds},
                          {"total_seconds", r.total_seconds}}}};
  return out.dump(2) + "\n";
}

std::string trajectory_csv(const Robot& robot, const JointPath& path, double duration, int rows) {
  const auto n = static_cast<std::size_t>(robot.dof());
  std::ostringstream out;
  out << "t";
  for (const char* q : {"theta", "velocity", "acceleration", "jerk", "torque"})
    for (std::size_t k = 1; k <= n; ++k) out << ',' << q << '_' << k;
  out << ",x_ee,y_ee\n";
  std::vector<double> d[4], tau(n);
  for (auto& v : d) v.resize(n);
  for (int i = 0; i < rows; ++i) {
    const double r = static_cast<double>(i) / (rows - 1);
    double scale = 1.0;
    for (int order = 0; order < 4; ++order, scale /= duration) {
      path.evaluate(r, order, d[order]);
      for (double& x : d[order]) x *= scale;
    }
    inverse_dynamics(robot, d[0], d[1], d[2], robot.gravity, tau);
    const Vec2 tip = joint_positions(robot, d[0]).back();
    out << number(r * duration);
    for (const std::vector<double>* v : {&d[0], &d[1], &d[2], &d[3], &tau})
      for (double x : *v) out << ',' << number(x);
    out << ',' << number(tip.x()) << ',' << number(tip.y()) << '\n';
  }
  return out.str();
}

namespace {

// The content in a temporary file beside `file`, flushed to disk; returns its path.
std::filesystem::path write_temporary(const std::filesystem::path& file, const std::string& content, bool sync = true) {
  std::string name = file.filename().string();
  name.append(".tmp.").append(std::to_string(::getpid()));
  const std::filesystem::path tmp = file.parent_path() / std::string(".").append(name);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                  std::fflush(f) == 0 && (!sync || ::fsync(::fileno(f)) == 0);
  if (std::fclose(f) != 0 || !ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(tmp.string() + ": write failed");
  }
  return tmp;
}

}  // namespace

void write_atomically(const std::filesystem::path& file, const std::string& content, bool sync) {
  std::filesystem::rename(write_temporary(file, content, sync), file);
}

void write_outputs(const std::filesystem::path& folder, const Scene& scene, const Result& result) {
  std::filesystem::create_directories(folder);
  const auto json_file = folder / "result.json", csv_file = folder / "trajectory.csv";
  const auto json_tmp = write_temporary(json_file, result_json(result));
  std::filesystem::path csv_tmp;
  if (result.success()) {
    try {
      csv_tmp = write_temporary(csv_file, trajectory_csv(scene.robot, *result.path, *result.duration));
    } catch (...) {
      std::filesystem::remove(json_tmp);
      throw;
    }
  }
  if (!csv_tmp.empty()) std::filesystem::rename(csv_tmp, csv_file);
  else std::filesystem::remove(csv_file);  // a trajectory of an earlier run would mislead
  std::filesystem::rename(json_tmp, json_file);
}

ResultFile parse_result(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    throw ResultError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) fail(source, "(top level)", "expected an object");
  ResultFile r;
  const json& status = member(j, "status", source, "status");
  if (!status.is_string()) fail(source, "status", "expected a string");
  r.status = status.get<std::string>();
  if (r.status != "success" && r.status != "no_collision_free_path" && r.status != "no_feasible_duration")
    fail(source, "status", "unknown status '" + r.status + "'");
  parse_extras(j, source, r);
  const bool success = r.status == "success";
  if (!success && !(j.contains("path") && j["path"].is_object() && j["path"].contains("coefficients") &&
                    !j["path"]["coefficients"].is_null()))
    return r;  // a failed search need not have a path; one that found a path keeps it

  const json& path = member(j, "path", source, "path");
  const json& rows = member(path, "coefficients", source, "path.coefficients");
  if (!rows.is_array() || rows.empty()) fail(source, "path.coefficients", "expected a list of rows");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string key = "path.coefficients[" + std::to_string(k) + "]";
    const std::vector<double> row = number_list(rows[k], source, key);
    if (row.size() != 8) fail(source, key, "expected 8 coefficients (a0 .. a7)");
    Coefficients c{};
    std::copy(row.begin(), row.end(), c.begin());
    r.coefficients.push_back(c);
  }
  r.path_fitness = optional_finite(path, "fitness", source, "path.fitness");
  if (!success) return r;
  const json& trajectory = member(j, "trajectory", source, "trajectory");
  r.duration = finite_number(member(trajectory, "duration", source, "trajectory.duration"), source,
                             "trajectory.duration");
  if (!(*r.duration > 0.0)) fail(source, "trajectory.duration", "must be positive");
  r.trajectory_fitness = optional_finite(trajectory, "fitness", source, "trajectory.fitness");
  r.clearance = optional_finite(j, "clearance", source, "clearance");
  if (trajectory.contains("peak") && !trajectory["peak"].is_null()) {
    const json& peak = trajectory["peak"];
    auto list = [&](const char* name) {
      const std::string key = std::string("trajectory.peak.") + name;
      return number_list(member(peak, name, source, key), source, key);
    };
    r.peak = Peaks{list("velocity"), list("acceleration"), list("jerk"), list("torque")};
  }
  return r;
}

ResultFile read_result(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ResultError(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_result(text.str(), file.string());
}

}  // namespace heptaplan
