// heptaplan: plan, verify and study point-to-point motions of planar arms.
// Exit status: 0 success, 1 no feasible trajectory (or a failed verification), 2 bad input;
// a study stopped by SIGINT or SIGTERM: 130 or 143, its study.csv whole (docs/usage.md).
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "heptaplan/study.hpp"
#include "heptaplan/verify.hpp"
#include "io/atomic_file.hpp"
#include "study_file.hpp"

#include <tbb/global_control.h>
#include <CLI/CLI.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;
using namespace heptaplan;

namespace {

constexpr int kSuccess = 0, kNotFound = 1, kBadInput = 2;

// "1 sample", "3 samples".
std::string counted(long n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

struct PlanArgs {
  std::string scene, out;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
};

// out/<name>, with the name reduced to characters that cannot leave out/ or surprise a shell.
fs::path default_folder(const std::string& name) {
  std::string safe;
  for (char c : name) safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  if (safe.empty() || safe.front() == '.') safe.insert(0, "_");
  return fs::path("out") / safe;
}

Scene load(const std::string& file, const std::optional<std::uint64_t>& seed) {
  Scene scene = load_scene(file);
  if (seed) scene.options.seed = *seed;
  return scene;
}

// The largest of a per-joint quantity as a share of its limit, e.g. "81% (joint 2)".
std::string worst_share(const std::vector<double>& peak, const Robot& robot, double Link::*limit) {
  std::size_t worst = 0;
  double share = 0.0;
  for (std::size_t k = 0; k < peak.size(); ++k) {
    const double s = peak[k] / (robot.links[k].*limit);
    if (s > share) share = s, worst = k;
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f%% (joint %zu)", 100.0 * share, worst + 1);
  return buffer;
}

// What stood in the way of the closest candidate, and what to try next.
void print_obstruction(const Obstruction& o) {
  if (!o.closest) std::printf("  obstruction the search kept no candidate to analyse\n");
  for (const Contact& c : o.contacts) std::printf("  obstruction %s\n", describe(c).c_str());
  for (const JointExcursion& e : o.excursions) std::printf("  obstruction %s\n", describe(e).c_str());
  for (const std::string& advice : o.advice) std::printf("  try       %s\n", advice.c_str());
}

void print_summary(const Problem& s, const Result& r, const fs::path& out) {
  const Options& o = r.options;
  std::printf("heptaplan: %s (%d links, %zu obstacles), seed %llu: %s\n", s.name.c_str(), s.robot.dof(),
              s.world.polygons.size() + s.world.circles.size(), static_cast<unsigned long long>(o.seed),
              to_string(r.status));
  if (r.time_limit_reached)
    std::printf("  time      planner.time_limit of %g s reached: the search was cut short%s\n", o.time_limit,
                r.success() ? " (the result is certified all the same)" : "");
  const PathReport& p = r.path;
  if (p.single_cut_short && p.family == PathFamily::single)
    std::printf("  time      the one-polynomial search stopped at its half of planner.time_limit (%g s)\n",
                o.time_limit);
  if (p.family == PathFamily::pieces) {
    const std::string before = p.single_evaluations > 0
                                   ? "one polynomial found none in " + std::to_string(p.single_evaluations) +
                                         " evaluations" +
                                         (p.single_cut_short ? " (its half of planner.time_limit)" : "") + "; "
                                   : "";
    if (p.path)
      std::printf("  path      pieces: %s%zu pieces through %zu waypoints (RRTConnect, %.1f ms), %s tried\n",
                  before.c_str(), p.path->pieces.size(), p.path->pieces.size() + 1, 1e3 * r.timing.waypoint_seconds,
                  counted(p.evaluations, "chain").c_str());
    else
      std::printf("  path      pieces: %sno certified path%s%s\n", before.c_str(),
                  p.waypoint_failure.empty() ? "" : ": ", p.waypoint_failure.c_str());
  } else if (o.path.optimizer == Optimizer::structured) {
    const std::string first =
        p.escape_evaluations ? " (the first certified path after " + std::to_string(*p.escape_evaluations) + ")" : "";
    std::printf("  path      structured: %s; %ld evaluations%s, %s, %s added\n",
                p.path ? "certified path found" : "no certified path", p.evaluations, first.c_str(),
                counted(static_cast<long>(p.history.size()), "start").c_str(),
                counted(p.samples_added, "sample").c_str());
  } else if (o.path.optimizer != Optimizer::paper_ga)
    std::printf("  path      %s: %s; %ld evaluations, %s, %s added\n", to_string(o.path.optimizer),
                p.path ? "certified path found" : "no certified path", p.evaluations,
                counted(p.restarts, "restart").c_str(), counted(p.samples_added, "sample").c_str());
  else if (p.escape_generation())
    std::printf("  path      escaped zero fitness at generation %d of %d\n", *p.escape_generation(),
                o.path.generations);
  else
    std::printf("  path      never escaped zero fitness in %d generations\n", o.path.generations);
  if (p.family == PathFamily::single && !p.waypoint_failure.empty())  // auto tried pieces too
    std::printf("  path      %s\n", p.waypoint_failure.c_str());
  if (p.path) {
    std::printf("            fitness %.6f (joint distance", p.fitness);
    for (double f : p.joint_distance) std::printf(" %.4f", f);
    std::printf("), %s rejected by the continuous certificate\n", counted(p.rejected, "path").c_str());
    if (r.certificates.clearance)  // a certified lower bound, within the certificate's tolerance of the minimum
      std::printf("            certified clearance >= %.6f m (within %g m)\n", *r.certificates.clearance,
                  r.certificates.tolerance);
  }
  if (p.obstruction) print_obstruction(*p.obstruction);
  const DurationReport& d = r.duration;
  if (r.trajectory) {
    std::printf("  duration  T = %.4f s, fitness F2 = %.6f (%s search; feasible T in [%.4f, %.4f] s)\n",
                r.trajectory->duration(), d.fitness, o.duration.search == DurationSearch::exact ? "exact" : "GA",
                d.feasible.min, d.feasible.max);
    std::printf("  peaks     velocity %s, acceleration %s, jerk %s, torque %s of the limit\n",
                worst_share(d.peak->velocity, s.robot, &Link::max_velocity).c_str(),
                worst_share(d.peak->acceleration, s.robot, &Link::max_acceleration).c_str(),
                worst_share(d.peak->jerk, s.robot, &Link::max_jerk).c_str(),
                worst_share(d.peak->torque, s.robot, &Link::max_torque).c_str());
  } else if (p.path) {
    std::printf("  duration  no T in [%g, %g] s meets every limit\n", o.duration.range.min, o.duration.range.max);
  }
  std::printf("  wrote     %s (%.1f ms planning)\n",
              (out / (r.success() ? "{result.json,trajectory.csv}" : "result.json")).string().c_str(),
              1e3 * r.timing.total_seconds);
}

int run_plan(const PlanArgs& a) {
  const Scene scene = load(a.scene, a.seed);
  const Result result = plan(scene.problem, scene.options);
  const fs::path out = a.out.empty() ? default_folder(scene.problem.name) : fs::path(a.out);
  write_outputs(out, result);
  const auto drawing = std::chrono::steady_clock::now();
  write_report(out, scene.problem, result);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - drawing).count();
  if (!a.quiet) {
    print_summary(scene.problem, result, out);
    std::printf("  report    %s and its figures (%.1f ms drawing)\n", (out / "report.html").string().c_str(), ms);
  }
  return result.success() ? kSuccess : kNotFound;
}

int run_report(const std::string& scene_file, const std::string& result_file, const std::string& out_arg, bool png) {
  const Problem problem = load_scene(scene_file).problem;
  const Result result = read_result(result_file, problem);
  const fs::path out = out_arg.empty() ? fs::path(result_file).parent_path() : fs::path(out_arg);
  for (const fs::path& f : write_report(out.empty() ? fs::path(".") : out, problem, result, png))
    std::printf("wrote %s\n", f.string().c_str());
  return kSuccess;
}

int run_verify(const std::string& scene_file, const std::string& result_file) {
  const Problem problem = load_scene(scene_file).problem;
  const Verification v = verify(problem, read_result(result_file, problem));
  for (const Check& c : v.checks)
    std::printf("%s  %-52s %14.9g %s %-14.9g %s\n", c.passed ? "pass" : "FAIL", c.name.c_str(), c.measured, c.relation,
                c.limit, c.detail.c_str());
  const auto failed = std::count_if(v.checks.begin(), v.checks.end(), [](const Check& c) { return !c.passed; });
  std::printf("%s: %zu checks, %ld failed\n", v.passed() ? "verified" : "NOT verified", v.checks.size(),
              static_cast<long>(failed));
  return v.passed() ? kSuccess : kNotFound;
}

struct StudyArgs {
  std::string scene, out;
  int runs = 4;
  std::uint64_t seed = 1;
  bool seed_given = false, resume = false, force = false;
};

// SIGINT or SIGTERM: the study stops after the current run; a second one stops it at once.
// Either way study.csv holds every finished run: it is rewritten whole after each run, with
// both signals held back while it is written.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (g_stop_signal != 0) _exit(128 + signal);
  g_stop_signal = signal;
}

void write_uninterrupted(const fs::path& file, const std::string& text) {
  sigset_t held, previous;
  sigemptyset(&held);
  sigaddset(&held, SIGINT);
  sigaddset(&held, SIGTERM);
  sigprocmask(SIG_BLOCK, &held, &previous);
  try {
    write_atomically(file, text);
  } catch (...) {
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    throw;
  }
  sigprocmask(SIG_SETMASK, &previous, nullptr);
}

int run_study_command(const StudyArgs& a) {
  const Scene scene = load_scene(a.scene);
  const Problem& problem = scene.problem;
  const fs::path out = a.out.empty() ? default_folder(problem.name) : fs::path(a.out);
  const fs::path csv_file = out / "study.csv";
  StudyProgress done;
  if (a.resume && fs::exists(csv_file)) {
    done = read_study_progress(out, a.scene, problem.robot.dof());
    if (a.seed_given && !done.seeds.empty() && done.seeds.front() != a.seed)
      throw StudyError(csv_file.string() + ": the study started at seed " + std::to_string(done.seeds.front()) +
                       ", not --seed " + std::to_string(a.seed));
  } else {
    if (fs::exists(csv_file) && !a.force)
      throw StudyError(csv_file.string() + ": exists; use --resume to continue that study or --force to overwrite it");
    done.csv = study_csv_header(problem.robot.dof());
  }
  const std::uint64_t next = (done.seeds.empty() ? a.seed : done.seeds.front()) + done.seeds.size();
  const int runs = std::max(0, a.runs - static_cast<int>(done.seeds.size()));
  fs::create_directories(out);
  save_study_scene(out, a.scene);
  write_uninterrupted(csv_file, done.csv);  // valid from the start, header only
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const auto all = run_study(
      problem, scene.options, runs, next,
      [&](const StudyRun& run) {
        done.csv += study_csv_row(run);
        write_uninterrupted(csv_file, done.csv);
      },
      [] { return g_stop_signal != 0; });
  std::printf("%s", study_table(all).c_str());
  if (!done.seeds.empty()) std::printf("resumed after the %zu runs already in study.csv\n", done.seeds.size());
  // The figure shows this invocation's runs (a resumed study's earlier runs are in the CSV only).
  write_uninterrupted(out / "study.svg", study_svg(all));
  std::printf("wrote %s and study.svg\n", csv_file.string().c_str());
  if (g_stop_signal != 0) {
    std::fprintf(stderr,
                 "heptaplan: study interrupted by %s after %zu of %d runs; %s holds them (--resume continues)\n",
                 g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM", done.seeds.size() + all.size(), a.runs,
                 csv_file.string().c_str());
    return 128 + g_stop_signal;
  }
  const bool any =
      done.successes > 0 || std::any_of(all.begin(), all.end(), [](const StudyRun& r) { return r.result.success(); });
  return any ? kSuccess : kNotFound;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heptaplan: smooth, collision-free, kinodynamically feasible motions for planar arms"};
  app.require_subcommand(1);

  PlanArgs plan_args;
  CLI::App* plan_cmd = app.add_subcommand("plan", "plan a motion for a scene");
  plan_cmd->add_option("SCENE", plan_args.scene, "scene file (YAML or JSON)")->required();
  plan_cmd->add_option("-o,--out", plan_args.out, "output folder (default out/<scene name>)");
  plan_cmd->add_option("--seed", plan_args.seed, "random seed (overrides planner.seed)");
  plan_cmd->add_flag("-q,--quiet", plan_args.quiet, "print nothing");
  int threads = 0;  // 0: all cores. The result does not depend on it.
  plan_cmd->add_option("--threads", threads, "worker threads of the path search (default: all cores)")
      ->check(CLI::Range(1, 1024));

  std::string verify_scene, verify_result;
  CLI::App* verify_cmd = app.add_subcommand("verify", "re-check a result against its scene");
  verify_cmd->add_option("SCENE", verify_scene, "scene file")->required();
  verify_cmd->add_option("RESULT", verify_result, "result.json")->required();

  StudyArgs study;
  CLI::App* study_cmd = app.add_subcommand("study", "the paper's Table 2 over seeded runs");
  study_cmd->add_option("SCENE", study.scene, "scene file")->required();
  study_cmd->add_option("--runs", study.runs, "number of runs")->check(CLI::Range(1, 1000000));
  CLI::Option* seed_option = study_cmd->add_option("--seed", study.seed, "seed of the first run");
  study_cmd->add_option("-o,--out", study.out, "output folder (default out/<scene name>)");
  CLI::Option* resume = study_cmd->add_flag("--resume", study.resume, "continue the study in OUTDIR up to --runs runs");
  study_cmd->add_flag("--force", study.force, "overwrite an existing OUTDIR/study.csv")->excludes(resume);
  study_cmd->add_option("--threads", threads, "worker threads of the path search (default: all cores)")
      ->check(CLI::Range(1, 1024));

  std::string report_scene, report_result, report_out;
  bool report_png = false;
  CLI::App* report_cmd = app.add_subcommand("report", "redraw the figures and report.html of a saved result");
  report_cmd->add_option("SCENE", report_scene, "scene file")->required();
  report_cmd->add_option("RESULT", report_result, "result.json")->required();
  report_cmd->add_option("-o,--out", report_out, "output folder (default: the folder of RESULT)");
  report_cmd->add_flag("--png", report_png, "also write PNGs of the figures (motion, joints, search)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSuccess : kBadInput;
  }
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    if (plan_cmd->parsed()) return run_plan(plan_args);
    if (verify_cmd->parsed()) return run_verify(verify_scene, verify_result);
    if (report_cmd->parsed()) return run_report(report_scene, report_result, report_out, report_png);
    study.seed_given = seed_option->count() > 0;
    return run_study_command(study);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "heptaplan: %s\n", e.what());
  } catch (const ResultError& e) {
    std::fprintf(stderr, "heptaplan: %s\n", e.what());
  } catch (const StudyError& e) {
    std::fprintf(stderr, "heptaplan: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heptaplan: error: %s\n", e.what());
  }
  return kBadInput;
}
