#include "core/pieces/piecewise_search.hpp"

#include "core/model/arm_reach.hpp"
#include "core/model/world_index.hpp"
#include "core/path/structured_search.hpp"
#include "core/pieces/chain_family.hpp"
#include "core/pieces/fastest_knots.hpp"
#include "core/pieces/hermite_path.hpp"
#include "core/pieces/waypoint_search.hpp"
#include "core/timing/time_scaling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

namespace heptaplan {
namespace {

using Configuration = std::vector<double>;

std::uint64_t mix(std::uint64_t seed, int draw) {  // splitmix64's finaliser of seed + draw
  std::uint64_t x = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(draw);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Extra clearance asked of OMPL's waypoint path, x the arm's reach: room for the chain to
// round its corners. Tight passages fall back to the bare min_clearance.
constexpr double kRoom = 0.02;
// The waypoint search's share of what is left of the plan's time limit, and its cap.
constexpr double kWaypointShare = 0.5;
constexpr double kWaypointSeconds = 5.0;
// Of which the search with room to spare may take (up to half), and the motion checks it may
// make. Where such a way exists it was found within 550-800 checks (10-20 ms); where none does,
// the whole bound is spent before the search at the bare margin, 2000 checks taking 30-45 ms
// where 0.1 s took 5,000-8,000 (docs/benchmarks-ompl.md). The checks decide, the same on every
// machine; the seconds only guard against a machine many times slower.
constexpr double kRoomySeconds = 0.5;
constexpr long kRoomyChecks = 2000;
constexpr int kWaysPerLeg = 4;  // RRTConnect runs (seeds) per leg, the fastest way kept
// The search at the bare margin (bare_waypoints): the motion checks of its brief first run, the
// share of them found valid below which the space counts as crowded, and the share of OMPL's
// default range it then goes on with. Measured valid shares after 4,000 checks: constricted-10
// 0.03-0.3%, random-s1-0021 3-5%, random-s11-0013 18%, random-s1-0039 25%, -0019 28%.
constexpr long kBriefChecks = 4000;
constexpr double kCrowded = 0.1;
constexpr double kShortRange = 0.3;
// Velocity scales at the waypoints, tried in turn; 0 stops at each (the straight segments).
constexpr double kBlends[] = {1.0, 0.75, 0.5, 0.35, 0.2, 0.1, 0.0};
// Mixes of even knot spacing into the time-proportional one, tried until the chain's knots meet
// formats.md's continuity tolerance once written (path_defect).
constexpr double kEvenMixes[] = {0.0, 0.25, 0.5, 1.0};
constexpr int kRespacings = 3;  // rounds of knot respacing by each piece's own least duration
// The polish moves the interior waypoints' angles only: on 15 (scene, seed) pairs of random
// scenes that need pieces it raised the fitness 1 / Eq. 9 by 15.9% on average for ~5% more
// path-search time; their velocities, accelerations and jerks free as well gave 17.5% for
// 1.5-1.9x (docs/method.md, "The polish of a chain").
constexpr std::size_t kFreeDerivatives = 1;

// The least time of the move from a to b at rest at both ends along the straight segment, by
// the kinematic limits: the 7th-degree smoothstep's peak slope, acceleration and jerk are
// 35/16, 7.5132 and 52.5 times the move's.
double rest_to_rest(const Robot& robot, const Configuration& a, const Configuration& b) {
  double time = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Link& link = robot.links[k];
    const double move = std::abs(b[k] - a[k]);
    time = std::max({time, 2.1875 * move / link.max_velocity, std::sqrt(7.5132 * move / link.max_acceleration),
                     std::cbrt(52.5 * move / link.max_jerk)});
  }
  return time;
}

double rest_to_rest(const Robot& robot, const std::vector<Configuration>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += rest_to_rest(robot, points[i - 1], points[i]);
  return total;
}

// RRTConnect at the bare margin: a brief run at OMPL's default range (a fifth of the joint box's
// diagonal); if it finds no way, the rest of `seconds` at the default range from the same seed
// (so the brief run's checks are repeated, and the way found is the one a single run finds),
// unless fewer than kCrowded of the brief run's motions were valid: then at kShortRange of it.
// Long steps mostly fail there, and a shorter range finds a way sooner (docs/method.md:
// random-s1-0021, 3-5% valid, needs a median 444,641 checks at the default range and 9,563 at
// 0.3 of it; random-s11-0013, 18% valid, 52,589 and none in 10 s).
WaypointSearch bare_waypoints(const Problem& problem, const WorldIndex& index, std::span<const double> a,
                              std::span<const double> b, double margin, std::uint64_t seed, double seconds,
                              const Deadline& deadline) {
  const auto begin = std::chrono::steady_clock::now();
  const WaypointSearch brief = find_waypoints(problem, index, a, b, margin, seed, seconds, deadline, kBriefChecks);
  // Found, or stopped before its bound: at an invalid end, or out of time.
  if (brief.found || brief.motion_checks < kBriefChecks || deadline.expired()) return brief;
  const bool crowded = static_cast<double>(brief.valid_checks) < kCrowded * static_cast<double>(brief.motion_checks);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  WaypointSearch found = find_waypoints(problem, index, a, b, margin, crowded ? mix(seed, -1) : seed,
                                        std::max(0.0, seconds - spent), deadline, 0, crowded ? kShortRange : 1.0);
  found.motion_checks += brief.motion_checks;
  found.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return found;
}

struct Waypoints {
  std::vector<Configuration> points;
  std::vector<bool> via;  // per point: one of the problem's via points, which the path must pass
  std::string failure;
};

// Start, via points and goal, each leg straight where that is certified with `room` to spare,
// else OMPL's waypoints for it.
Waypoints waypoints(const Problem& problem, const WorldIndex& index, const Options& options, const Deadline& deadline) {
  std::vector<Configuration> stops{problem.start};
  stops.insert(stops.end(), problem.via.begin(), problem.via.end());
  stops.push_back(problem.goal);
  const double room = options.path.min_clearance + kRoom * arm_reach(problem.robot);
  Options roomy = options;
  roomy.path.min_clearance = room;
  Waypoints out{{problem.start}, {false}, {}};
  for (std::size_t leg = 1; leg < stops.size(); ++leg) {
    const Configuration &a = stops[leg - 1], &b = stops[leg];
    if (a == b) continue;
    if (candidate_certified(problem, index, roomy, segment_path(a, b), deadline)) {
      out.points.push_back(b);
      out.via.push_back(leg + 1 < stops.size());
      continue;
    }
    // With room to spare first, briefly: a way that exists is found in milliseconds
    // (bench/waypoints.cpp). The leg's searches together keep within the share.
    const double seconds = std::min(kWaypointSeconds, kWaypointShare * deadline.remaining());
    const double roomy_seconds = std::min(kRoomySeconds, 0.5 * seconds);
    const auto seed = options.seed + 0x9E3779B97F4A7C15ull * leg;
    WaypointSearch found = find_waypoints(problem, index, a, b, room, seed, roomy_seconds, deadline, kRoomyChecks);
    const double spent = found.seconds;  // the roomy search's, when it found nothing
    // RRTConnect's ways differ from seed to seed: of a few, the fastest to follow at rest.
    for (int draw = 1; found.found && draw < kWaysPerLeg && !deadline.expired(); ++draw) {
      WaypointSearch other =
          find_waypoints(problem, index, a, b, room, mix(seed, draw), roomy_seconds, deadline, kRoomyChecks);
      if (other.found && rest_to_rest(problem.robot, other.waypoints) < rest_to_rest(problem.robot, found.waypoints))
        found = std::move(other);
    }
    if (!found.found && !deadline.expired())
      found = bare_waypoints(problem, index, a, b, options.path.min_clearance, seed, std::max(0.0, seconds - spent),
                             deadline);
    if (!found.found) {
      out.failure = "leg " + std::to_string(leg) + " of " + std::to_string(stops.size() - 1) + ": " + found.why;
      return out;
    }
    out.points.insert(out.points.end(), found.waypoints.begin() + 1, found.waypoints.end());
    out.via.resize(out.points.size(), false);
    out.via.back() = leg + 1 < stops.size();
  }
  return out;
}

// Knots in r in proportion to each segment's rest_to_rest time (so a chain that stops at every
// knot is as fast as the segments timed one by one), mixed with even spacing by `even` in
// [0, 1]: short pieces amplify rounding in d/dr = (d/du) / L, and even spacing is the best
// conditioned.
std::vector<double> knot_positions(const Robot& robot, const std::vector<Configuration>& points, double even) {
  std::vector<double> time;
  for (std::size_t i = 1; i < points.size(); ++i) time.push_back(rest_to_rest(robot, points[i - 1], points[i]));
  double total = 0.0;
  for (double t : time) total += t;
  const double pieces = static_cast<double>(time.size());
  std::vector<double> r{0.0};
  for (double t : time) r.push_back(r.back() + (1 - even) * (total > 0 ? t / total : 1 / pieces) + even / pieces);
  for (double& x : r) x /= r.back();
  r.back() = 1.0;
  return r;
}

// The chain through the points at these knots, each interior point crossed at `blend` times the
// harmonic mean of its two segments' slopes in r (zero where a joint turns back there) and
// `blend` times their second divided difference as acceleration (the bend the points ask for;
// docs/benchmarks-ompl.md measures T before and after), with zero jerk; at rest at both ends.
// Blend 0 is the straight segments, at rest at every point.
std::vector<Knot> chain_knots(const std::vector<Configuration>& points, const std::vector<double>& r, double blend) {
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Knot knot{r[i], {}};
    for (std::size_t k = 0; k < points[i].size(); ++k) {
      double velocity = 0.0, acceleration = 0.0;
      if (i > 0 && i + 1 < points.size()) {
        const double before = (points[i][k] - points[i - 1][k]) / (r[i] - r[i - 1]);
        const double after = (points[i + 1][k] - points[i][k]) / (r[i + 1] - r[i]);
        if (before * after > 0) velocity = blend * 2 / (1 / before + 1 / after);
        acceleration = blend * 2 * (after - before) / (r[i + 1] - r[i - 1]);
      }
      knot.joints.push_back({points[i][k], velocity, acceleration, 0.0});
    }
    knots.push_back(std::move(knot));
  }
  return knots;
}

JointPath chain(const std::vector<Configuration>& points, const std::vector<double>& r, double blend) {
  return hermite_path(chain_knots(points, r, blend));
}

double eq9(const JointPath& path, int samples) {
  double total = 0.0;
  for (int k = 0; k < path.dof(); ++k) total += travel_distance(path, k, simpson_intervals(samples));
  return total;
}

// Knots respaced so that every piece gets the share of T it needs: a piece run on its own at
// duration D (u = t / D) meets its limits from its own least D_p on, and in the chain it runs for
// L_p T, so T = max_p D_p / L_p, least with L_p = D_p / sum D (then T = sum D). The chain's
// shape follows the knots (the blend's slopes are in r), so this is repeated a few times; the
// spacing is kept only where the format's knot tolerance still holds. Empty when a piece has no
// feasible duration.
std::vector<double> respaced(const Robot& robot, const std::vector<Configuration>& points, std::vector<double> r,
                             double blend, const Options& options, const Deadline& deadline) {
  for (int round = 0; round < kRespacings && !deadline.expired(); ++round) {
    const JointPath path = chain(points, r, blend);
    std::vector<double> next{0.0};
    for (const PathPiece& piece : path.pieces) {
      // At the samples only: an estimate for the spacing, which the chain's own T then settles.
      const JointPath alone = JointPath::single(piece.joints);
      const double d = least_duration_at_points(
          robot, duration_profile(robot, alone, options.samples, TorqueChecks::samples_only), options);
      if (!std::isfinite(d)) return r;
      next.push_back(next.back() + d);
    }
    for (double& x : next) x /= next.back();
    next.back() = 1.0;
    if (!path_defect(chain(points, next, blend), robot.dof()).empty()) return r;
    r = std::move(next);
  }
  return r;
}

double score(const Problem& problem, const JointPath& path, const Options& options, const Deadline& deadline) {
  return options.objective == Objective::time ? least_duration(problem.robot, path, options, deadline)
                                              : eq9(path, options.samples);
}

// The best chain's interior knots moved by the structured search's local solves, on its
// gradients, for Eq. 9 under the clearance and the joint ranges at the samples
// (structured_polish; chain_family.hpp): kept when certified and better for the objective.
void polish(const Problem& problem, const WorldIndex& index, const Options& options, const std::vector<Knot>& knots,
            const std::vector<bool>& via, double best, PathSearchResult& out, const Deadline& deadline) {
  auto family = chain_family(knots, options.samples, kFreeDerivatives, via);
  if (family->genes() == 0 || deadline.expired()) return;
  // No slower than the chain by the kinematic limits: at its least duration T0 joint k's
  // d-th derivative in r may reach T0^d times its limit.
  const double t0 = least_duration(problem.robot, hermite_path(knots), options, deadline);
  if (!std::isfinite(t0)) return;
  DerivativeCaps caps;
  for (const Link& link : problem.robot.links)
    caps.push_back({t0 * link.max_velocity, t0 * t0 * link.max_acceleration, t0 * t0 * t0 * link.max_jerk});
  const PathSearchResult polished =
      structured_polish(problem, index, options, std::move(family), std::move(caps), deadline);
  out.ga.evaluations += polished.ga.evaluations;
  out.ga.rejected += polished.ga.rejected;
  out.samples_added += polished.samples_added;
  if (!polished.found || !path_defect(polished.path, problem.robot.dof()).empty()) return;
  if (!(score(problem, polished.path, options, deadline) < best)) return;
  if (!(least_duration(problem.robot, polished.path, options, deadline) <= t0)) return;
  out.path = polished.path;
  out.fitness = 1.0 / eq9(out.path, options.samples);
  out.ga.history.push_back(out.fitness);
}

// A chain's angles at its knots, and the knots' r from 0 to 1.
std::pair<std::vector<Configuration>, std::vector<double>> points_and_knots(const JointPath& path) {
  std::vector<Configuration> points;
  for (const Knot& knot : knots_of(path)) {
    points.emplace_back();
    for (const KnotValue& v : knot.joints) points.back().push_back(v[0]);
  }
  std::vector<double> r{0.0};
  for (double knot : path.knots()) r.push_back(knot);
  r.push_back(1.0);
  return {std::move(points), std::move(r)};
}

// The chain through the polished angles again, with the winning blend and its knots respaced
// for those angles (respaced): the polish moves the waypoints but not the knots, and a piece it
// lengthened needs more of T. Kept when certified, better for the objective and no slower; on 18
// (scene, seed) pairs T fell 2.2% on average (up to 16.9%), at no measurable cost
// (docs/method.md).
void respace(const Problem& problem, const WorldIndex& index, const Options& options, double blend,
             PathSearchResult& out, const Deadline& deadline) {
  const auto [points, r] = points_and_knots(out.path);
  JointPath path = chain(points, respaced(problem.robot, points, r, blend, options, deadline), blend);
  if (deadline.expired() || !path_defect(path, problem.robot.dof()).empty() ||
      !(score(problem, path, options, deadline) < score(problem, out.path, options, deadline)) ||
      !(least_duration(problem.robot, path, options, deadline) <=
        least_duration(problem.robot, out.path, options, deadline)) ||
      !candidate_certified(problem, index, options, path, deadline))
    return;
  out.path = std::move(path);
  out.fitness = 1.0 / eq9(out.path, options.samples);
  out.ga.history.push_back(out.fitness);
}

// With `objective: time`, the chain through the same angles with the same blend, its knots
// moved for the least T (fastest_knots.hpp) from where respace left them. Kept when certified
// and faster. For Eq. 9 the knots are not moved: the spacing that shortens Eq. 9 most made T
// 29-180% longer on the random scenes of docs/benchmarks-ompl.md (docs/method.md).
void time_knots(const Problem& problem, const WorldIndex& index, const Options& options, double blend,
                PathSearchResult& out, const Deadline& deadline) {
  const auto [points, r] = points_and_knots(out.path);
  const int dof = problem.robot.dof();
  const ChainAt chain_at = [&points, blend, dof](const std::vector<double>& knots) -> std::optional<JointPath> {
    JointPath path = chain(points, knots, blend);
    if (!path_defect(path, dof).empty()) return std::nullopt;
    return path;
  };
  const KnotMove move = fastest_knots(chain_at, r, problem.robot, options, deadline);
  out.ga.evaluations += move.chains;
  if (deadline.expired() || !(move.duration < least_duration(problem.robot, out.path, options, deadline))) return;
  JointPath path = chain(points, move.r, blend);
  if (!candidate_certified(problem, index, options, path, deadline)) return;
  out.path = std::move(path);
  out.fitness = 1.0 / eq9(out.path, options.samples);
  out.ga.history.push_back(out.fitness);
}

}  // namespace

PathFamily first_family(const Problem& problem, const Options& options) {
  if (options.path.family != PathFamily::automatic) return options.path.family;
  const bool paper = options.path.optimizer == Optimizer::paper_ga;  // the paper's mode stays the paper's
  return paper || problem.via.empty() ? PathFamily::single : PathFamily::pieces;
}

PathSearchResult piecewise_search(const Problem& problem, const Options& options, const Deadline& deadline) {
  PathSearchResult out;
  out.family = PathFamily::pieces;
  out.optimizer = options.path.optimizer;
  const auto start = std::chrono::steady_clock::now();
  // Built once: the waypoint searches, the chains' certificates and the final one share it.
  const WorldIndex index(problem.world, problem.robot);
  const Waypoints way = waypoints(problem, index, options, deadline);
  out.waypoint_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.waypoint_failure = way.failure;
  if (!way.failure.empty() || way.points.size() < 2) {
    if (way.failure.empty()) out.waypoint_failure = "the start is the goal";
    return out;
  }
  std::vector<double> r;
  for (double even : kEvenMixes) {
    r = knot_positions(problem.robot, way.points, even);
    if (path_defect(chain(way.points, r, 0.0), problem.robot.dof()).empty()) break;
    r.clear();
  }
  if (r.empty()) {
    out.waypoint_failure = "no spacing of the " + std::to_string(way.points.size()) +
                           " waypoints' knots meets the format's continuity tolerance";
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  std::vector<Knot> best_knots;
  for (double blend : kBlends) {
    if (deadline.expired()) break;
    std::vector<Knot> knots =
        chain_knots(way.points, respaced(problem.robot, way.points, r, blend, options, deadline), blend);
    JointPath path = hermite_path(knots);
    ++out.ga.evaluations;
    if (!path_defect(path, problem.robot.dof()).empty() ||
        !candidate_certified(problem, index, options, path, deadline)) {
      ++out.ga.rejected;
      out.ga.history.push_back(out.found ? out.fitness : 0.0);
      continue;
    }
    const double distance = eq9(path, options.samples);
    const double value = score(problem, path, options, deadline);
    if (!out.found || value < best) {
      best = value;
      out.found = true;
      out.path = std::move(path);
      best_knots = std::move(knots);
      out.fitness = 1.0 / distance;
      out.ga.best = Individual{{blend}, out.fitness, static_cast<int>(out.ga.evaluations)};
      if (!out.ga.escape) out.ga.escape = out.ga.best;
    }
    out.ga.history.push_back(out.fitness);
  }
  if (out.found) polish(problem, index, options, best_knots, way.via, best, out, deadline);
  if (out.found) respace(problem, index, options, out.ga.best.genes.front(), out, deadline);
  if (out.found && options.objective == Objective::time)
    time_knots(problem, index, options, out.ga.best.genes.front(), out, deadline);
  if (out.found) finish_path(problem, index, options, out, deadline);
  if (!out.found)
    out.waypoint_failure = "no chain through the " + std::to_string(way.points.size()) + " waypoints was certified";
  return out;
}

}  // namespace heptaplan
