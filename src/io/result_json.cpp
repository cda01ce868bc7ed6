// result.json: the Result written as the contract (formats.md) describes it, and read back.
#include "heptaplan/io/result.hpp"

#include "io/obstruction_json.hpp"
#include "io/option_keys.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace heptaplan {
namespace {

using nlohmann::json;

// --- writing

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json peaks_json(const Peaks& p) {
  return {{"velocity", p.velocity}, {"acceleration", p.acceleration}, {"jerk", p.jerk}, {"torque", p.torque}};
}

json individual_json(const std::optional<Individual>& i) {
  if (!i) return nullptr;
  return {{"generation", i->generation}, {"fitness", i->fitness}, {"genes", i->genes}};
}

json rows_json(const std::vector<Coefficients>& joints) {
  json rows = json::array();
  for (const Coefficients& c : joints) rows.push_back(c);
  return rows;
}

// A piecewise path as `pieces` (formats.md): each interval of r and its rows in its own u.
json pieces_json(const JointPath& path) {
  json pieces = json::array();
  for (const PathPiece& p : path.pieces)
    pieces.push_back({{"r", {p.begin, p.end}}, {"coefficients", rows_json(p.joints)}});
  return pieces;
}

// Exactly one of `coefficients` (the one-piece path, as it always was) and `pieces`.
void put_path(json& out, const JointPath& path) {
  if (path.piecewise())
    out["pieces"] = pieces_json(path);
  else
    out["coefficients"] = rows_json(path.joints());
}

json settings_json(const Options& options) {
  json out = json::object();
  option_keys::for_each(options, [&](const char* name, const auto& field, auto) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<Field, Range>)
      out[name] = {field.min, field.max};
    else if constexpr (std::is_enum_v<Field>)
      out[name] = to_string(field);
    else
      out[name] = field;
  });
  return out;
}

json path_json(const Result& r) {
  const PathReport& p = r.path;
  json out = p.path ? json{{"fitness", p.fitness}, {"joint_distance", p.joint_distance}}
                    : json{{"coefficients", nullptr}, {"fitness", 0.0}, {"joint_distance", nullptr}};
  if (p.path) put_path(out, *p.path);
  out["escape_generation"] = p.escape_generation() ? json(*p.escape_generation()) : json(nullptr);
  out["history"] = p.history;
  out["escape"] = individual_json(p.escape);
  out["evolved"] = individual_json(p.evolved);
  out["evaluations"] = p.evaluations;
  // Written only where they say something: the GA and pagmo results stay as they were.
  if (p.history_unit != PathReport{}.history_unit) out["history_unit"] = p.history_unit;
  if (p.escape_evaluations) out["escape_evaluations"] = *p.escape_evaluations;
  out["rejected_by_certificate"] = p.rejected;
  out["optimizer"] = to_string(r.options.path.optimizer);
  out["restarts"] = p.restarts;
  out["samples_added"] = p.samples_added;
  out["violation"] = optional_number(p.violation);
  if (p.family == PathFamily::pieces) {  // planner.path: how the pieces came about
    out["family"] = to_string(p.family);
    if (p.path) out["waypoints"] = p.path->pieces.size() + 1;  // start, via points, goal: the knots
    if (p.single_evaluations > 0) out["single_evaluations"] = p.single_evaluations;
  }
  if (p.single_cut_short) out["single_cut_short"] = true;
  if (!p.waypoint_failure.empty()) out["waypoint_failure"] = p.waypoint_failure;
  return out;
}

json trajectory_json(const Result& r) {
  const DurationReport& d = r.duration;
  json out = {{"duration", r.trajectory ? json(r.trajectory->duration()) : json(nullptr)},
              {"fitness", d.fitness},
              {"peak", d.peak ? peaks_json(*d.peak) : json(nullptr)},
              {"search", to_string(r.options.duration.search)}};
  if (r.path.path) {
    out["feasible_duration"] = {d.feasible.min, d.feasible.max};
    out["binding"] = d.binding;
    out["torque_certified"] = r.certificates.torque;
    out["torque_points_added"] = d.torque_points_added;
  }
  if (!d.history.empty()) {
    out["history"] = d.history;
    out["escape"] = individual_json(d.escape);
    out["evolved"] = individual_json(d.evolved);
  }
  return out;
}

// --- reading: every key is checked, and a problem names the file and the key

class JsonReader {
 public:
  explicit JsonReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ResultError(source_ + ": " + key + ": " + what);
  }
  const json& member(const json& j, const char* name, const std::string& key) const {
    if (!j.is_object() || !j.contains(name)) fail(key, "missing");
    return j[name];
  }
  // The member when present and not null.
  const json* find(const json& j, const char* name) const {
    return j.is_object() && j.contains(name) && !j[name].is_null() ? &j[name] : nullptr;
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number");
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(key, "must be finite");
    return x;
  }
  std::vector<double> numbers(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, "expected a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }
  std::string text(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string");
    return j.get<std::string>();
  }
  bool boolean(const json& j, const std::string& key) const {
    if (!j.is_boolean()) fail(key, "expected true or false");
    return j.get<bool>();
  }
  template <class Int>
  Int integer(const json& j, const std::string& key, long long lo, long long hi) const {
    if (!j.is_number_integer() || j.get<long long>() < lo || j.get<long long>() > hi)
      fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<Int>(j.get<long long>());
  }
  std::uint64_t seed(const json& j, const std::string& key) const {
    if (!j.is_number_unsigned()) fail(key, "expected an integer >= 0");
    return j.get<std::uint64_t>();
  }
  int generation(const json& j, const std::string& key) const {
    if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1'000'000'000)
      fail(key, "expected a generation (an integer >= 1)");
    return j.get<int>();
  }
  Individual individual(const json& j, const std::string& key) const {
    Individual out;
    out.generation = generation(member(j, "generation", key + ".generation"), key + ".generation");
    if (const json* v = find(j, "fitness")) out.fitness = number(*v, key + ".fitness");
    if (const json* v = find(j, "genes")) out.genes = numbers(*v, key + ".genes");
    return out;
  }

 private:
  const std::string& source_;
};

// The enum value named by `text`, for messages under `key`.
template <class Enum>
Enum enum_named(const JsonReader& in, const std::string& text, const std::string& key) {
  for (Enum e : option_keys::values_of(Enum{}))
    if (text == to_string(e)) return e;
  in.fail(key, "unknown value '" + text + "'");
}

// One "settings" value into its Options field; only the type is checked (verify and the
// report read them, neither plans with them).
struct SettingReader {
  const JsonReader& in;
  const json& settings;

  template <class Field, class Rule>
  void operator()(const char* name, Field& field, Rule) const {
    const json* v = in.find(settings, name);
    if (!v) return;
    const std::string key = std::string("settings.") + name;
    if constexpr (std::is_same_v<Field, std::uint64_t>)
      field = in.seed(*v, key);
    else if constexpr (std::is_same_v<Field, int> || std::is_same_v<Field, long>)
      field = in.integer<Field>(*v, key, std::numeric_limits<Field>::min(), std::numeric_limits<Field>::max());
    else if constexpr (std::is_same_v<Field, double>)
      field = in.number(*v, key);
    else if constexpr (std::is_same_v<Field, Range>) {
      const std::vector<double> ends = in.numbers(*v, key);
      if (ends.size() != 2) in.fail(key, "expected [min, max]");
      field = {ends[0], ends[1]};
    } else {
      field = enum_named<Field>(in, in.text(*v, key), key);
    }
  }
};

Status read_status(const JsonReader& in, const json& j) {
  const std::string s = in.text(in.member(j, "status", "status"), "status");
  for (Status status : {Status::success, Status::no_collision_free_path, Status::no_feasible_duration})
    if (s == to_string(status)) return status;
  in.fail("status", "unknown status '" + s + "'");
}

// One row of 8 numbers per joint of the problem, under `key`.
std::vector<Coefficients> read_rows(const JsonReader& in, const json& rows, const std::string& key,
                                    const Problem& problem) {
  if (!rows.is_array() || rows.empty()) in.fail(key, "expected a list of rows");
  if (rows.size() != problem.robot.links.size())
    in.fail(key, std::to_string(rows.size()) + " rows but the scene's arm has " + std::to_string(problem.robot.dof()) +
                     " joints");
  std::vector<Coefficients> joints;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string row_key = key + "[" + std::to_string(k) + "]";
    const std::vector<double> row = in.numbers(rows[k], row_key);
    if (row.size() != 8) in.fail(row_key, "expected 8 coefficients (a0 .. a7)");
    Coefficients c{};
    std::copy(row.begin(), row.end(), c.begin());
    joints.push_back(c);
  }
  return joints;
}

// `pieces`: each {"r": [begin, end], "coefficients": rows in the piece's own u}, together a
// valid tiling of [0, 1] with C3 knots (path_defect).
JointPath read_pieces(const JsonReader& in, const json& pieces, const Problem& problem) {
  if (!pieces.is_array() || pieces.empty()) in.fail("path.pieces", "expected a list of pieces");
  JointPath path;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::string key = "path.pieces[" + std::to_string(i) + "]";
    if (!pieces[i].is_object()) in.fail(key, "expected {\"r\": [begin, end], \"coefficients\": [...]}");
    const std::vector<double> r = in.numbers(in.member(pieces[i], "r", key + ".r"), key + ".r");
    if (r.size() != 2) in.fail(key + ".r", "expected [begin, end]");
    const json& rows = in.member(pieces[i], "coefficients", key + ".coefficients");
    path.pieces.push_back({r[0], r[1], read_rows(in, rows, key + ".coefficients", problem)});
  }
  if (const std::string defect = path_defect(path, problem.robot.dof()); !defect.empty())
    in.fail("path.pieces", defect);
  return with_exact_tiling(std::move(path));
}

// A per-joint list must have one value per joint of the problem.
std::vector<double> per_joint(const JsonReader& in, const json& j, const std::string& key, const Problem& problem) {
  std::vector<double> v = in.numbers(j, key);
  if (v.size() != problem.robot.links.size())
    in.fail(key, std::to_string(v.size()) + " values but the scene's arm has " + std::to_string(problem.robot.dof()) +
                     " joints");
  return v;
}

void read_path(const JsonReader& in, const json& j, const Problem& problem, PathReport& p) {
  static const json none = json::object();
  const json& path = j.contains("path") && j["path"].is_object() ? j["path"] : none;
  const json* rows = in.find(path, "coefficients");
  const json* pieces = in.find(path, "pieces");
  if (rows && pieces) in.fail("path.pieces", "given together with path.coefficients; a path has one or the other");
  if (rows) p.path = JointPath::single(read_rows(in, *rows, "path.coefficients", problem));
  if (pieces) p.path = read_pieces(in, *pieces, problem);
  p.fitness = std::numeric_limits<double>::quiet_NaN();  // not claimed unless given
  if (const json* v = in.find(path, "fitness")) p.fitness = in.number(*v, "path.fitness");
  if (const json* v = in.find(path, "joint_distance"))
    p.joint_distance = per_joint(in, *v, "path.joint_distance", problem);
  if (const json* v = in.find(path, "history")) p.history = in.numbers(*v, "path.history");
  if (const json* v = in.find(path, "escape")) p.escape = in.individual(*v, "path.escape");
  if (const json* g = in.find(path, "escape_generation")) {  // the contract's key; escape has the details
    const int generation = in.generation(*g, "path.escape_generation");
    if (!p.escape) p.escape = Individual{{}, 0.0, generation};
    if (p.escape->generation != generation) in.fail("path.escape_generation", "disagrees with path.escape.generation");
  }
  if (const json* v = in.find(path, "evolved")) p.evolved = in.individual(*v, "path.evolved");
  constexpr long long kMax = std::numeric_limits<long>::max();
  if (const json* v = in.find(path, "evaluations")) p.evaluations = in.integer<long>(*v, "path.evaluations", 0, kMax);
  if (const json* v = in.find(path, "history_unit")) {
    p.history_unit = in.text(*v, "path.history_unit");
    if (p.history_unit.empty()) in.fail("path.history_unit", "must not be empty");
  }
  if (const json* v = in.find(path, "escape_evaluations"))
    p.escape_evaluations = in.integer<long>(*v, "path.escape_evaluations", 0, kMax);
  if (const json* v = in.find(path, "rejected_by_certificate"))
    p.rejected = in.integer<long>(*v, "path.rejected_by_certificate", 0, kMax);
  if (const json* v = in.find(path, "restarts")) p.restarts = in.integer<int>(*v, "path.restarts", 0, 1 << 30);
  if (const json* v = in.find(path, "samples_added"))
    p.samples_added = in.integer<int>(*v, "path.samples_added", 0, 1 << 30);
  if (const json* v = in.find(path, "violation")) p.violation = in.number(*v, "path.violation");
  if (const json* v = in.find(path, "family")) {
    const std::string family = in.text(*v, "path.family");
    if (family != "single" && family != "pieces")
      in.fail("path.family", "expected single or pieces, got '" + family + "'");
    p.family = family == "pieces" ? PathFamily::pieces : PathFamily::single;
  }
  if (const json* v = in.find(path, "waypoint_failure")) p.waypoint_failure = in.text(*v, "path.waypoint_failure");
  if (const json* v = in.find(path, "single_evaluations"))
    p.single_evaluations = in.integer<long>(*v, "path.single_evaluations", 0, kMax);
  if (const json* v = in.find(path, "single_cut_short")) p.single_cut_short = in.boolean(*v, "path.single_cut_short");
}

Peaks read_peaks(const JsonReader& in, const json& peak, const Problem& problem) {
  auto list = [&](const char* name) {
    const std::string key = std::string("trajectory.peak.") + name;
    return per_joint(in, in.member(peak, name, key), key, problem);
  };
  return Peaks{list("velocity"), list("acceleration"), list("jerk"), list("torque")};
}

// The trajectory's duration, when the file gives one.
std::optional<double> read_duration(const JsonReader& in, const json& j, const Problem& problem, Result& r) {
  static const json none = json::object();
  const json& t = j.contains("trajectory") && j["trajectory"].is_object() ? j["trajectory"] : none;
  DurationReport& d = r.duration;
  d.fitness = std::numeric_limits<double>::quiet_NaN();
  if (const json* v = in.find(t, "fitness")) d.fitness = in.number(*v, "trajectory.fitness");
  if (const json* v = in.find(t, "peak")) d.peak = read_peaks(in, *v, problem);
  if (const json* v = in.find(t, "feasible_duration")) {
    const std::vector<double> x = in.numbers(*v, "trajectory.feasible_duration");
    if (x.size() != 2) in.fail("trajectory.feasible_duration", "expected [min, max]");
    d.feasible = {x[0], x[1]};
  }
  if (const json* v = in.find(t, "binding")) d.binding = in.text(*v, "trajectory.binding");
  if (const json* v = in.find(t, "torque_certified"))
    r.certificates.torque = in.boolean(*v, "trajectory.torque_certified");
  if (const json* v = in.find(t, "torque_points_added"))
    d.torque_points_added = in.integer<int>(*v, "trajectory.torque_points_added", 0, 1 << 30);
  if (const json* v = in.find(t, "history")) d.history = in.numbers(*v, "trajectory.history");
  if (const json* v = in.find(t, "escape")) d.escape = in.individual(*v, "trajectory.escape");
  if (const json* v = in.find(t, "evolved")) d.evolved = in.individual(*v, "trajectory.evolved");
  if (r.status != Status::success) return std::nullopt;
  const double duration = in.number(in.member(t, "duration", "trajectory.duration"), "trajectory.duration");
  if (!(duration > 0.0)) in.fail("trajectory.duration", "must be positive");
  return duration;
}

void read_rest(const JsonReader& in, const json& j, Result& r) {
  // The searches' names stand beside their records too; "settings", when given, has the last word.
  if (const json* p = in.find(j, "path"))
    if (const json* v = in.find(*p, "optimizer"))
      r.options.path.optimizer = enum_named<Optimizer>(in, in.text(*v, "path.optimizer"), "path.optimizer");
  if (const json* t = in.find(j, "trajectory"))
    if (const json* v = in.find(*t, "search"))
      r.options.duration.search = enum_named<DurationSearch>(in, in.text(*v, "trajectory.search"), "trajectory.search");
  if (const json* v = in.find(j, "settings")) {
    if (!v->is_object()) in.fail("settings", "expected an object");
    option_keys::for_each(r.options, SettingReader{in, *v});
  }
  if (const json* v = in.find(j, "scene")) r.problem = in.text(*v, "scene");
  if (const json* v = in.find(j, "seed")) r.options.seed = in.seed(*v, "seed");
  if (const json* v = in.find(j, "clearance")) r.certificates.clearance = in.number(*v, "clearance");
  if (const json* c = in.find(j, "certificate")) {
    if (const json* v = in.find(*c, "intervals"))
      r.certificates.intervals = in.integer<long>(*v, "certificate.intervals", 0, std::numeric_limits<long>::max());
    if (const json* v = in.find(*c, "tolerance")) {
      r.certificates.tolerance = in.number(*v, "certificate.tolerance");
      // The planner's are 1e-6 m, or 1e-4 m or 0.5% of the clearance: a claim looser than 1 mm
      // or 1% would make verify's check of the clearance vacuous.
      const double clearance = r.certificates.clearance ? std::abs(*r.certificates.clearance) : 0.0;
      if (!(r.certificates.tolerance >= 0 && r.certificates.tolerance <= std::max(1e-3, 0.01 * clearance)))
        in.fail("certificate.tolerance", "expected a number in [0, max(0.001, 1% of clearance)] (m)");
    }
  }
  if (const json* v = in.find(j, "time_limit_reached")) r.time_limit_reached = in.boolean(*v, "time_limit_reached");
  if (const json* t = in.find(j, "timing")) {
    if (const json* v = in.find(*t, "path_seconds")) r.timing.path_seconds = in.number(*v, "timing.path_seconds");
    if (const json* v = in.find(*t, "duration_seconds"))
      r.timing.duration_seconds = in.number(*v, "timing.duration_seconds");
    if (const json* v = in.find(*t, "total_seconds")) r.timing.total_seconds = in.number(*v, "timing.total_seconds");
    if (const json* v = in.find(*t, "waypoint_seconds"))
      r.timing.waypoint_seconds = in.number(*v, "timing.waypoint_seconds");
  }
}

}  // namespace

std::string to_json(const Result& r) {
  json out = {{"scene", r.problem},
              {"status", to_string(r.status)},
              {"seed", r.options.seed},
              {"path", path_json(r)},
              {"trajectory", trajectory_json(r)},
              {"clearance", optional_number(r.certificates.clearance)},
              {"certificate",
               {{"intervals", r.certificates.intervals},
                {"tolerance", r.certificates.tolerance},
                {"min_clearance", r.options.path.min_clearance}}},
              {"settings", settings_json(r.options)},
              {"time_limit_reached", r.time_limit_reached},
              {"timing",
               {{"path_seconds", r.timing.path_seconds},
                {"duration_seconds", r.timing.duration_seconds},
                {"total_seconds", r.timing.total_seconds}}}};
  if (r.timing.waypoint_seconds > 0) out["timing"]["waypoint_seconds"] = r.timing.waypoint_seconds;
  if (r.path.obstruction) out["obstruction"] = obstruction_json(*r.path.obstruction);  // failures only
  return out.dump(2) + "\n";
}

std::vector<std::pair<std::string, std::string>> settings_text(const Options& options) {
  std::vector<std::pair<std::string, std::string>> out;
  const json settings = settings_json(options);
  for (const auto& [key, value] : settings.items())
    out.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
  return out;
}

Result from_json(std::string_view text, const Problem& problem, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    throw ResultError(source + ": not valid JSON (" + e.what() + ")");
  }
  const JsonReader in(source);
  if (!j.is_object()) in.fail("(top level)", "expected an object");
  Result r;
  r.status = read_status(in, j);
  read_rest(in, j, r);
  read_path(in, j, problem, r.path);
  r.path.obstruction = read_obstruction(j, problem, source);
  if (r.success() && !r.path.path) in.fail("path.coefficients", "missing (a path needs it or path.pieces)");
  if (const auto duration = read_duration(in, j, problem, r))
    r.trajectory.emplace(problem.robot, *r.path.path, *duration);
  return r;
}

Result read_result(const std::filesystem::path& file, const Problem& problem) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ResultError(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return from_json(text.str(), problem, file.string());
}

}  // namespace heptaplan
