// heptaplan against what users would pick instead: for every bundled scene, heptaplan's plan()
// and OMPL's RRTConnect + simplifyMax (time-parameterised rest-to-rest two ways) over N seeds,
// one table side by side, optionally a Markdown section and OMPL benchmark .log files.
#include "benchmark_log.hpp"
#include "ompl_baseline.hpp"
#include "retime.hpp"

#include "core/certify/certificate.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "io/atomic_file.hpp"

#include <yaml-cpp/yaml.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#ifdef HEPTAPLAN_HAVE_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using namespace heptaplan;
using namespace heptaplan::bench;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run of one method, in the table's terms.
struct Run {
  std::uint64_t seed = 0;
  bool solved = false;      // the planner's own success (heptaplan: a certified trajectory)
  bool trajectory = false;  // a time-parameterised trajectory exists
  bool certified = false;   // heptaplan's continuous collision certificate holds for the path
  bool clips = false;       // the certificate proves a collision: the path clips an obstacle
  double seconds = 0.0;     // wall time to the trajectory (OMPL: solve + simplify + retime)
  double path_seconds = 0.0, retime_seconds = 0.0;
  double length = kNan;  // Euclidean joint-space length (OMPL's measure)
  double least = kNan;   // least feasible duration of the path (OMPL's retimings: their duration)
  Measures m;            // duration, joint travel, Eq. 9, peaks
  double jerk_share = kNan, torque_share = kNan;
  int status = 0;  // heptaplan Status or ompl PlannerStatus
  long segments = 0, graph_states = 0, checks = 0;
  double simplify_seconds = 0.0;
};

struct Method {
  std::string name;  // planner name in the table and the .log
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<Run> runs;
};

// The scene's YAML with `planner:` keys overridden by "KEY=VALUE" (VALUE is YAML).
YAML::Node scene_yaml(const fs::path& file, const std::vector<std::string>& sets) {
  YAML::Node root = YAML::LoadFile(file.string());
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) throw SceneError("--set " + set + ": expected KEY=VALUE");
    root["planner"][set.substr(0, eq)] = YAML::Load(set.substr(eq + 1));
  }
  return root;
}

Scene load_with(const fs::path& file, const std::vector<std::string>& sets) {
  if (sets.empty()) return load_scene(file);  // line numbers of the file itself in messages
  YAML::Emitter out;
  out << scene_yaml(file, sets);
  return parse_scene(out.c_str(), file.string() + " with --set");
}

// The planner keys the scene sets (after --set), for the log; the others are at their defaults.
std::vector<std::pair<std::string, std::string>> planner_keys(const fs::path& file,
                                                              const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> keys;
  const YAML::Node planner = scene_yaml(file, sets)["planner"];
  if (!planner.IsMap()) return keys;
  for (const auto& kv : planner) {
    if (kv.first.as<std::string>() == "seed") continue;  // each run has its own
    YAML::Emitter value;
    value << YAML::Flow << kv.second;
    keys.push_back({kv.first.as<std::string>(), value.c_str()});
  }
  return keys;
}

// Certifies every piece: sets run.certified, and run.clips when some piece provably collides.
void certify(const Problem& scene, const std::vector<JointPath>& pieces, Run& run) {
  CertificateOptions proof_only;  // a proof of positive clearance; its tightness is not needed
  proof_only.tolerance = kInf;
  run.certified = true;
  for (const JointPath& p : pieces) {
    const Verdict v = certify_path(scene.robot, scene.world, p, proof_only).verdict;
    run.certified &= v == Verdict::proven;
    run.clips |= v == Verdict::violated;
  }
}

void shares(const Robot& robot, Run& run) {
  run.jerk_share = worst_share(run.m.jerk, robot, &Link::max_jerk);
  run.torque_share = worst_share(run.m.torque, robot, &Link::max_torque);
}

Method run_heptaplan(const Scene& base, int runs, const std::string& name,
                     std::vector<std::pair<std::string, std::string>> settings) {
  Method method{name, std::move(settings), {}};
  for (int i = 1; i <= runs; ++i) {
    Scene scene = base;
    scene.options.seed = static_cast<std::uint64_t>(i);
    Run run;
    run.seed = scene.options.seed;
    const auto start = std::chrono::steady_clock::now();
    const Result r = plan(scene.problem, scene.options);
    run.seconds = seconds_since(start);
    run.path_seconds = r.timing.path_seconds;
    run.retime_seconds = r.timing.duration_seconds;
    run.status = static_cast<int>(r.status);
    run.solved = run.trajectory = r.success();
    if (const auto& path = r.path.path) {
      certify(scene.problem, {*path}, run);
      run.length = euclidean_length(*path);
      run.m.joint_travel = joint_travel(*path);
      run.m.eq9 = eq9_length(*path);
      run.segments = 1;
    }
    if (r.success()) {
      const Peaks& peak = *r.duration.peak;
      run.m.duration = r.trajectory->duration();
      run.least = r.duration.feasible.min;
      run.m.velocity = peak.velocity;
      run.m.acceleration = peak.acceleration;
      run.m.jerk = peak.jerk;
      run.m.torque = peak.torque;
      shares(scene.problem.robot, run);
    }
    method.runs.push_back(run);
  }
  return method;
}

// OMPL over the seeds, each path retimed both ways: two methods sharing the planning runs.
std::pair<Method, Method> run_ompl(const Problem& scene, int runs, const OmplOptions& base) {
  const std::string planner = "geometric_RRTConnect+simplifyMax";
  std::vector<std::pair<std::string, std::string>> settings = {
      {"range", base.range > 0.0 ? log_real(base.range) : "OMPL default (0.2 x joint box diagonal)"},
      {"longest_valid_segment_fraction", log_real(base.resolution)},
      {"time_limit", log_real(base.time_limit)},
      {"simplifier", "PathSimplifier::simplifyMax"}};
  Method trapezoid{planner + "+trapezoid", settings, {}}, smooth{planner + "+smooth7", settings, {}};
  trapezoid.settings.push_back({"retiming", "rest-to-rest trapezoid per segment (v, a limits)"});
  smooth.settings.push_back({"retiming", "rest-to-rest 7th-degree smoothstep per segment (v, a, jerk, torque limits)"});
  for (int i = 1; i <= runs; ++i) {
    OmplOptions options = base;
    options.seed = static_cast<std::uint32_t>(i);
    const OmplRun o = plan_with_ompl(scene, options);
    Run run;
    run.seed = options.seed;
    run.status = o.status;
    run.solved = o.solved;
    run.path_seconds = o.solve_seconds + o.simplify_seconds;
    run.simplify_seconds = o.simplify_seconds;
    run.graph_states = o.graph_states;
    run.checks = o.validity_checks;
    Run r_trap = run, r_smooth = run;
    if (o.solved) {
      std::vector<JointPath> lines;
      for (std::size_t k = 1; k < o.path.size(); ++k) lines.push_back(straight_path(o.path[k - 1], o.path[k]));
      certify(scene, lines, run);
      run.length = o.length;
      run.segments = static_cast<long>(lines.size());
      r_trap = run, r_smooth = run;

      auto start = std::chrono::steady_clock::now();
      const WaypointTrajectory t = trapezoid_retime(scene.robot, o.path);
      r_trap.retime_seconds = seconds_since(start);
      r_trap.trajectory = true;
      r_trap.m = measure(scene.robot, t);
      r_trap.least = r_trap.m.duration;
      shares(scene.robot, r_trap);

      start = std::chrono::steady_clock::now();
      const SmoothRetime s = smooth_retime(scene.robot, o.path);
      r_smooth.retime_seconds = seconds_since(start);
      r_smooth.trajectory = s.found;
      if (s.found) {
        r_smooth.m = measure(scene.robot, s.trajectory);
        r_smooth.least = r_smooth.m.duration;
        shares(scene.robot, r_smooth);
      }
      r_smooth.m.joint_travel = r_trap.m.joint_travel;  // the path's, with or without a timing
    }
    r_trap.seconds = r_trap.path_seconds + r_trap.retime_seconds;
    r_smooth.seconds = r_smooth.path_seconds + r_smooth.retime_seconds;
    trapezoid.runs.push_back(r_trap);
    smooth.runs.push_back(r_smooth);
  }
  return {trapezoid, smooth};
}

// ---- statistics and the table ----

double quantile(std::vector<double> v, double q) {  // nearest rank; median averages the middle two
  std::erase_if(v, [](double x) { return std::isnan(x); });
  if (v.empty()) return kNan;
  std::sort(v.begin(), v.end());
  if (q == 0.5) return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

template <class F>
std::vector<double> column(const Method& m, F f, bool only_trajectories = true) {
  std::vector<double> out;
  for (const Run& r : m.runs)
    if (!only_trajectories || r.trajectory) out.push_back(f(r));
  return out;
}

struct Row {
  std::string scene, method;
  double success = 0, certified = kNan, median_ms = kNan, p90_ms = kNan, travel = kNan, eq9 = kNan, duration = kNan,
         least = kNan, jerk = kNan, torque = kNan, torque_max = kNan, path_ms = kNan, segments = kNan;
  int clips = 0, trajectories = 0;  // runs whose path provably collides; runs with a trajectory
  int over_torque = 0;              // runs whose torque exceeds a limit somewhere
};

Row summarise(const std::string& scene, const Method& m) {
  Row row{scene, m.name};
  const double n = static_cast<double>(m.runs.size());
  double ok = 0, cert = 0;
  for (const Run& r : m.runs) {
    ok += r.trajectory, cert += r.trajectory && r.certified;
    row.clips += r.trajectory && r.clips;
    row.over_torque += r.trajectory && r.torque_share > 1.0 + 1e-9;
  }
  row.trajectories = static_cast<int>(ok);
  row.segments = quantile(column(m, [](const Run& r) { return static_cast<double>(r.segments); }), 0.5);
  row.success = 100.0 * ok / n;
  if (ok > 0) row.certified = 100.0 * cert / ok;
  row.median_ms = 1e3 * quantile(column(
                                     m, [](const Run& r) { return r.seconds; }, false),
                                 0.5);
  row.p90_ms = 1e3 * quantile(column(
                                  m, [](const Run& r) { return r.seconds; }, false),
                              0.9);
  row.path_ms = 1e3 * quantile(column(
                                   m, [](const Run& r) { return r.path_seconds; }, false),
                               0.5);
  row.travel = quantile(column(m, [](const Run& r) { return r.m.joint_travel; }), 0.5);
  row.eq9 = quantile(column(m, [](const Run& r) { return r.m.eq9; }), 0.5);
  row.duration = quantile(column(m, [](const Run& r) { return r.m.duration; }), 0.5);
  row.least = quantile(column(m, [](const Run& r) { return r.least; }), 0.5);
  row.jerk = 100.0 * quantile(column(m, [](const Run& r) { return r.jerk_share; }), 0.5);
  row.torque = 100.0 * quantile(column(m, [](const Run& r) { return r.torque_share; }), 0.5);
  row.torque_max = 100.0 * quantile(column(m, [](const Run& r) { return r.torque_share; }), 1.0);
  return row;
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return "unbounded";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

const std::vector<std::string> kHeader = {"scene",  "planner", "traj. %",  "certified %",   "median ms",
                                          "p90 ms", "path ms", "segments", "travel rad",    "Eq. 9",
                                          "T s",    "T min s", "jerk %",   "torque % (max)"};

std::vector<std::string> cells(const Row& r) {
  return {r.scene,
          r.method,
          fixed(r.success, 0),
          fixed(r.certified, 0),
          fixed(r.median_ms, 2),
          fixed(r.p90_ms, 2),
          fixed(r.path_ms, 2),
          fixed(r.segments, 0),
          fixed(r.travel, 3),
          fixed(r.eq9, 3),
          fixed(r.duration, 3),
          fixed(r.least, 3),
          fixed(r.jerk, 0),
          fixed(r.torque, 0) + " (" + fixed(r.torque_max, 0) + ")"};
}

using Table = std::vector<std::vector<std::string>>;  // a header line, then the rows

template <class T, class F>
Table table(const std::vector<std::string>& header, const std::vector<T>& rows, F cells_of) {
  Table t = {header};
  for (const T& r : rows) t.push_back(cells_of(r));
  return t;
}

void print_table(std::ostream& out, const Table& t) {
  std::vector<std::size_t> width(t.front().size());
  for (const auto& cs : t)
    for (std::size_t c = 0; c < cs.size(); ++c) width[c] = std::max(width[c], cs[c].size());
  for (const auto& cs : t) {
    for (std::size_t c = 0; c < cs.size(); ++c)
      out << (c ? "  " : "") << std::setw(static_cast<int>(width[c])) << std::left << cs[c];
    out << '\n';
  }
}

// `text_columns` leading columns left-aligned, the numbers right-aligned.
void markdown_table(std::ostream& out, const Table& t, std::size_t text_columns) {
  for (std::size_t row = 0; row < t.size(); ++row) {
    for (const std::string& c : t[row]) out << "| " << c << ' ';
    out << "|\n";
    if (row == 0) {
      for (std::size_t c = 0; c < t[row].size(); ++c) out << (c < text_columns ? "|---" : "|---:");
      out << "|\n";
    }
  }
}

// One line per scene, for many scenes at once: heptaplan's whole plan against RRTConnect +
// simplifyMax's geometric path (the ratio), and T against OMPL + smooth7's under the
// same limits.
struct SceneSummary {
  std::string scene;
  int links = 0, obstacles = 0;
  double heptaplan_success = 0, ompl_success = 0, ompl_certified = kNan;  // %; certified: of OMPL's paths
  double heptaplan_ms = kNan, ompl_path_ms = kNan, smooth_ms = kNan;      // medians over all runs
  double heptaplan_t = kNan, smooth_t = kNan;                             // medians over the runs with one
};

double success_share(const Method& m) {
  double ok = 0;
  for (const Run& r : m.runs) ok += r.trajectory;
  return m.runs.empty() ? kNan : 100.0 * ok / static_cast<double>(m.runs.size());
}

SceneSummary summarise_scene(const std::string& scene, const Problem& p, const std::vector<Method>& m) {
  SceneSummary s{scene, p.robot.dof(), static_cast<int>(p.world.polygons.size() + p.world.circles.size())};
  const Method &h = m[0], &trapezoid = m[1], &smooth = m[2];
  s.heptaplan_success = success_share(h);
  s.ompl_success = success_share(trapezoid);  // every OMPL solution has a trapezoid timing
  const std::vector<double> certified = column(trapezoid, [](const Run& r) { return r.certified ? 100.0 : 0.0; });
  if (!certified.empty()) {
    double sum = 0;
    for (double c : certified) sum += c;
    s.ompl_certified = sum / static_cast<double>(certified.size());
  }
  auto median_ms = [](const Method& method, double Run::*field) {
    return 1e3 * quantile(column(
                              method, [field](const Run& r) { return r.*field; }, false),
                          0.5);
  };
  s.heptaplan_ms = median_ms(h, &Run::seconds);
  s.ompl_path_ms = median_ms(trapezoid, &Run::path_seconds);
  s.smooth_ms = median_ms(smooth, &Run::seconds);
  s.heptaplan_t = quantile(column(h, [](const Run& r) { return r.m.duration; }), 0.5);
  s.smooth_t = quantile(column(smooth, [](const Run& r) { return r.m.duration; }), 0.5);
  return s;
}

const std::vector<std::string> kSummaryHeader = {
    "scene",        "links", "obstacles",  "heptaplan %",     "RRTConnect %",  "OMPL certified %", "heptaplan ms",
    "OMPL path ms", "ratio", "smooth7 ms", "ratio (smooth7)", "heptaplan T s", "smooth7 T s",      "T ratio"};

// Time ratios only where both found a trajectory on some seed: a ratio of times to give up says nothing.
double vs_ompl_ratio(const SceneSummary& s, double heptaplan, double other) {
  return s.heptaplan_success > 0 && s.ompl_success > 0 ? heptaplan / other : kNan;
}

std::vector<std::string> summary_cells(const SceneSummary& s) {
  return {s.scene,
          std::to_string(s.links),
          std::to_string(s.obstacles),
          fixed(s.heptaplan_success, 0),
          fixed(s.ompl_success, 0),
          fixed(s.ompl_certified, 0),
          fixed(s.heptaplan_ms, 2),
          fixed(s.ompl_path_ms, 2),
          fixed(vs_ompl_ratio(s, s.heptaplan_ms, s.ompl_path_ms), 1),
          fixed(s.smooth_ms, 2),
          fixed(vs_ompl_ratio(s, s.heptaplan_ms, s.smooth_ms), 1),
          fixed(s.heptaplan_t, 3),
          fixed(s.smooth_t, 3),
          fixed(s.heptaplan_t / s.smooth_t, 2)};
}

// Over the scenes: how many each solved at all, and the medians of the per-scene ratios.
std::string summary_totals(const std::vector<SceneSummary>& scenes) {
  int both = 0, only_ompl = 0, only_heptaplan = 0, neither = 0;
  std::vector<double> ratio, smooth_ratio, t_ratio;
  for (const SceneSummary& s : scenes) {
    const bool h = s.heptaplan_success > 0, o = s.ompl_success > 0;
    both += h && o, only_ompl += !h && o, only_heptaplan += h && !o, neither += !h && !o;
    ratio.push_back(vs_ompl_ratio(s, s.heptaplan_ms, s.ompl_path_ms));
    smooth_ratio.push_back(vs_ompl_ratio(s, s.heptaplan_ms, s.smooth_ms));
    t_ratio.push_back(s.heptaplan_t / s.smooth_t);
  }
  std::ostringstream out;
  out << scenes.size() << " scenes: solved (on some seed) by both " << both << ", only RRTConnect " << only_ompl
      << ", only heptaplan " << only_heptaplan << ", neither " << neither
      << ". Medians over the scenes both solved: heptaplan / RRTConnect+simplifyMax time "
      << fixed(quantile(ratio, 0.5), 1) << "x, heptaplan / OMPL+smooth7 time " << fixed(quantile(smooth_ratio, 0.5), 1)
      << "x, heptaplan T / smooth7 T " << fixed(quantile(t_ratio, 0.5), 2) << ".\n";
  return out.str();
}

// Per scene: OMPL paths that provably clip an obstacle, and those the certificate leaves undecided.
std::string certificate_notes(const std::vector<Row>& rows) {
  std::ostringstream out;
  for (std::size_t i = 0; i + 2 < rows.size(); i += 3) {
    const Row& r = rows[i + 1];  // the trapezoid row: every OMPL path has a trapezoid
    const int uncertified = static_cast<int>(std::lround(r.trajectories * (100.0 - r.certified) / 100.0));
    if (uncertified == 0) continue;
    out << "- " << r.scene << ": " << uncertified << " of " << r.trajectories << " paths, " << r.clips
        << " of them provably colliding (the rest undecided)\n";
  }
  return out.str().empty() ? "- none\n" : out.str();
}

// The markers of a generated section; a page may hold several, each with its own name.
std::string marker(const std::string& section, const char* where) {
  return "<!-- heptaplan_vs_ompl" + (section.empty() ? std::string() : " " + section) + ": generated " + where + " -->";
}
std::string begin_marker(const std::string& section) { return marker(section, "from here"); }
std::string end_marker(const std::string& section) { return marker(section, "up to here"); }

// What the table says, in words: where OMPL is faster, where its trajectories break a limit,
// which of its paths the certificate rejects.
std::string findings(const std::vector<Row>& rows) {
  std::ostringstream md;
  md << "Where OMPL is faster (median time to a trajectory):\n\n";
  bool any = false;
  for (std::size_t i = 0; i + 2 < rows.size(); i += 3)
    for (std::size_t j = 1; j <= 2; ++j)
      if (rows[i + j].median_ms < rows[i].median_ms) {
        any = true;
        md << "- " << rows[i].scene << ": " << rows[i + j].method << " " << fixed(rows[i + j].median_ms, 2)
           << " ms against heptaplan's " << fixed(rows[i].median_ms, 2) << " ms ("
           << fixed(rows[i].median_ms / rows[i + j].median_ms, 1) << "x faster)\n";
      }
  if (!any) md << "- nowhere in this run\n";
  md << "\nOMPL trajectories whose torque exceeds a limit (the trapezoid ignores torque):\n\n";
  any = false;
  for (const Row& r : rows)
    if (r.over_torque > 0) {
      any = true;
      md << "- " << r.scene << ", " << r.method << ": " << r.over_torque << " of " << r.trajectories << " runs\n";
    }
  if (!any) md << "- none\n";
  md << "\nOMPL paths that heptaplan's continuous certificate does not certify (the same paths in both OMPL rows):\n\n"
     << certificate_notes(rows);
  return md.str();
}

// `file`'s text with the generated part named `name` replaced by `section`, or `section` appended.
std::string spliced(const std::string& file, const std::string& name, const std::string& section) {
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string first = begin_marker(name), last = end_marker(name);
  const std::size_t begin = text.find(first), end = text.find(last);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    return text + (text.empty() || text.back() == '\n' ? "" : "\n") + section;
  std::size_t after = end + last.size();
  if (after < text.size() && text[after] == '\n') ++after;
  return text.substr(0, begin) + section + text.substr(after);
}

// ---- machine, date, .log ----

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 && name[0] ? std::string(name) : "UNKNOWN";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string utc_now(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, format, &tm);
  return buffer;
}

LogPlanner log_planner(const Method& m, bool heptaplan, const Robot& robot) {
  LogPlanner p{m.name, m.settings, {}, {}};
  p.properties = {"time REAL",
                  "solved BOOLEAN",
                  "trajectory found BOOLEAN",
                  "certified collision free BOOLEAN",
                  "solution length REAL",
                  "joint travel REAL",
                  "eq9 length REAL",
                  "duration REAL",
                  "least duration REAL",
                  "peak jerk ratio REAL",
                  "peak torque ratio REAL",
                  "path time REAL",
                  "retime time REAL",
                  "seed INTEGER",
                  heptaplan ? "heptaplan status ENUM" : "status ENUM"};
  if (!heptaplan)
    for (const char* extra : {"simplification time REAL", "solution segments INTEGER", "graph states INTEGER",
                              "state validity checks INTEGER"})
      p.properties.push_back(extra);
  const int dof = robot.dof();
  for (int k = 1; k <= dof; ++k) {
    p.properties.push_back("peak jerk ratio joint " + std::to_string(k) + " REAL");
    p.properties.push_back("peak torque ratio joint " + std::to_string(k) + " REAL");
  }
  for (const Run& r : m.runs) {
    const bool traj = r.trajectory;
    std::vector<std::string> v = {log_real(r.seconds),
                                  log_bool(r.solved),
                                  log_bool(traj),
                                  r.solved ? log_bool(r.certified) : "",
                                  r.solved ? log_real(r.length) : "",
                                  r.solved ? log_real(r.m.joint_travel) : "",
                                  traj ? log_real(r.m.eq9) : "",
                                  traj ? log_real(r.m.duration) : "",
                                  traj ? log_real(r.least) : "",
                                  traj ? log_real(r.jerk_share) : "",
                                  traj ? log_real(r.torque_share) : "",
                                  log_real(r.path_seconds),
                                  log_real(r.retime_seconds),
                                  std::to_string(r.seed),
                                  std::to_string(r.status)};
    if (!heptaplan) {
      v.push_back(log_real(r.simplify_seconds));
      v.push_back(r.solved ? std::to_string(r.segments) : "");
      v.push_back(std::to_string(r.graph_states));
      v.push_back(std::to_string(r.checks));
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(dof); ++k) {  // per joint, as a share of its limit
      v.push_back(traj ? log_real(r.m.jerk[k] / robot.links[k].max_jerk) : "");
      v.push_back(traj ? log_real(r.m.torque[k] / robot.links[k].max_torque) : "");
    }
    p.runs.push_back(v);
  }
  return p;
}

void write_log(const fs::path& file, const Problem& scene, const std::vector<Method>& methods, const OmplOptions& o,
               int runs, double total_seconds, const std::string& date) {
  LogExperiment e;
  e.version = HEPTAPLAN_VERSION;
  e.name = scene.name;
  e.properties = {{"dof INTEGER", std::to_string(scene.robot.dof())},
                  {"obstacles INTEGER", std::to_string(scene.world.polygons.size() + scene.world.circles.size())}};
  e.host = host_name();
  e.date = date;
  std::ostringstream setup;
  setup << "heptaplan_vs_ompl: heptaplan plan() against " << ompl_version()
        << " RRTConnect + PathSimplifier::simplifyMax, retimed rest-to-rest per segment.\n"
        << "Seeds 1.." << runs << " (heptaplan planner.seed; ompl::RNG::setSeed before each OMPL run).\n"
        << "State validity: heptaplan arm_collides; DiscreteMotionValidator at " << o.resolution
        << " of the joint box diagonal.\n"
        << "certified collision free: heptaplan's continuous collision certificate of the path.\n";
  e.setup = setup.str();
  e.cpuinfo = cpu_model() + "\n" + std::to_string(std::thread::hardware_concurrency()) + " hardware threads\n";
  e.seed = 1;
  e.time_limit = o.time_limit;
  e.memory_limit = 0.0;
  e.runs_per_planner = runs;
  e.total_time = total_seconds;
  std::vector<std::string> status = {"status"}, hstatus = {"heptaplan_status"};
  for (const std::string& s : planner_status_names()) status.push_back(s);
  for (const Status s : {Status::success, Status::no_collision_free_path, Status::no_feasible_duration})
    hstatus.push_back(to_string(s));
  e.enums = {status, hstatus};
  for (const Method& m : methods) e.planners.push_back(log_planner(m, &m == &methods.front(), scene.robot));
  std::ostringstream text;
  write_benchmark_log(text, e);
  write_atomically(file, text.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heptaplan against OMPL's RRTConnect + simplifier on the same scenes"};
  int runs = 100;
  std::vector<std::string> scenes, scene_dirs, sets;
  bool summary_only = false;
  OmplOptions ompl;
  std::string markdown, section, log_dir;
  app.add_option("--runs", runs, "seeds 1..N per method")->check(CLI::PositiveNumber);
  app.add_option("--scene", scenes, "scene files (default: examples/*.yaml)");
  app.add_option("--scenes", scene_dirs,
                 "folders of scene files: every *.yaml in each, in name order (bench/heptaplan_scenes)")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--summary-only", summary_only, "print only the per-scene summary, not the table of every method");
  app.add_option("--set", sets, "override a planner setting of every scene, KEY=VALUE (e.g. optimizer=cmaes)");
  app.add_option("--ompl-time", ompl.time_limit, "RRTConnect time limit per run, s")->check(CLI::PositiveNumber);
  app.add_option("--resolution", ompl.resolution, "OMPL motion check step, fraction of the joint box diagonal")
      ->check(CLI::PositiveNumber);
  app.add_option("--range", ompl.range, "RRTConnect range, rad (default: OMPL's)");
  int threads = 1;
  app.add_option("--threads", threads,
                 "worker threads for heptaplan's path search (default 1, as OMPL's RRTConnect; 0: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--markdown", markdown, "write a Markdown section (docs/benchmarks-ompl.md)");
  app.add_option("--section", section,
                 "name of the generated section --markdown replaces (default: the bundled scenes' one)");
  app.add_option("--log-dir", log_dir, "write one OMPL benchmark .log per scene into this directory");
  CLI11_PARSE(app, argc, argv);
#ifdef HEPTAPLAN_HAVE_TBB
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
#endif

  const std::vector<std::string> given_scenes = scenes, given_dirs = scene_dirs;  // for the Markdown's command
  if (scenes.empty() && scene_dirs.empty())
    scene_dirs.push_back((fs::path(HEPTAPLAN_SOURCE_DIR) / "examples").string());
  for (const std::string& dir : scene_dirs) {
    std::vector<std::string> found;
    for (const auto& f : fs::directory_iterator(dir))
      if (f.path().extension() == ".yaml") found.push_back(f.path().string());
    std::sort(found.begin(), found.end());
    scenes.insert(scenes.end(), found.begin(), found.end());
  }
  const std::string date = utc_now("%Y-%m-%dT%H:%M:%S");
  std::string name = "heptaplan";
  for (const std::string& s : sets) name += " " + s;

  std::vector<Row> rows;
  std::vector<SceneSummary> summary;
  try {
    if (!log_dir.empty()) fs::create_directories(log_dir);
    for (const std::string& file : scenes) {
      const Scene scene = load_with(file, sets);
      const auto start = std::chrono::steady_clock::now();
      std::vector<Method> methods = {run_heptaplan(scene, runs, name, planner_keys(file, sets))};
      auto [trapezoid, smooth] = run_ompl(scene.problem, runs, ompl);
      methods.push_back(std::move(trapezoid));
      methods.push_back(std::move(smooth));
      const double total = seconds_since(start);
      const std::string stem = fs::path(file).stem().string();
      for (const Method& m : methods) rows.push_back(summarise(stem, m));
      summary.push_back(summarise_scene(stem, scene.problem, methods));
      if (!log_dir.empty())
        write_log(fs::path(log_dir) / (stem + ".log"), scene.problem, methods, ompl, runs, total, date);
      std::cerr << stem << ": " << total << " s\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "heptaplan_vs_ompl: " << e.what() << '\n';
    return 2;
  }
  if (!summary_only) {
    print_table(std::cout, table(kHeader, rows, cells));
    std::cout << '\n' << findings(rows) << '\n';
  }
  print_table(std::cout, table(kSummaryHeader, summary, summary_cells));
  std::cout << summary_totals(summary);

  if (!markdown.empty()) {
    std::ostringstream md;
    md << begin_marker(section) << "\n### Measured " << utc_now("%Y-%m-%d %H:%M UTC") << "\n\n"
       << "`build/bench/heptaplan_vs_ompl --runs " << runs;
    for (const std::string& s : given_scenes) md << " --scene " << s;
    for (const std::string& d : given_dirs) md << " --scenes " << d;
    for (const std::string& s : sets) md << " --set " << s;
    md << " --threads " << threads << " --ompl-time " << ompl.time_limit << " --resolution " << ompl.resolution;
    if (ompl.range > 0.0) md << " --range " << ompl.range;
    if (!section.empty()) md << " --section '" << section << "'";
    md << " --markdown " << markdown << "` on " << cpu_model() << " (" << std::thread::hardware_concurrency()
       << " hardware threads), "
       << (threads == 1 ? std::string("single-threaded")
                        : "heptaplan on " + (threads ? std::to_string(threads) : std::string("all")) +
                              " threads, OMPL single-threaded")
       << ", " << ompl_version() << ". Medians over seeds 1.." << runs
       << "; times over all runs, the other columns over the runs with a trajectory.\n\n";
    markdown_table(md, table(kHeader, rows, cells), 2);
    md << "\n" << findings(rows) << "\nPer scene:\n\n";
    markdown_table(md, table(kSummaryHeader, summary, summary_cells), 1);
    md << "\n" << summary_totals(summary) << end_marker(section) << "\n";
    try {
      write_atomically(markdown, spliced(markdown, section, md.str()));
    } catch (const std::exception& e) {
      std::cerr << "heptaplan_vs_ompl: " << e.what() << '\n';
      return 2;
    }
  }
  return 0;
}
