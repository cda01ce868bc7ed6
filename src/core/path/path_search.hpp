// Step 1 of the paper: the joint path of least joint travelling distance whose links
// never touch an obstacle and whose joints stay in range (Eqs. 8 and 9).
#pragma once

#include "core/certify/certificate.hpp"
#include "core/deadline.hpp"
#include "core/path/chromosome.hpp"
#include "core/path/genetic_algorithm.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

// Eq. 9, f = integral over [0, 1] of sqrt(1 + (dtheta/dr)^2) dr, by composite Simpson's rule
// on `intervals` sub-intervals (rounded up to an even number).
double travel_distance(const Coefficients& joint, int intervals);
// The same for joint `joint` of a path, over r in [0, 1]: Simpson's rule per piece, each piece
// given a share of `intervals` proportional to its length (at least 2, even). A one-piece path
// gives exactly travel_distance(path.joints()[joint], intervals).
double travel_distance(const JointPath& path, int joint, int intervals);

// Simpson sub-intervals used with `samples` checked points: samples - 1, rounded up to even.
int simpson_intervals(int samples);

// The paper's fitness of a chromosome (a6_1, a7_1, a6_2, ...), Eq. 8: 0 when a link touches an
// obstacle or a joint leaves its range at one of `samples` evenly spaced points of r (the
// death penalty), else 1 / (f_1 + ... + f_N).
class PathFitness {
 public:
  PathFitness(const Problem& problem, const Options& options);  // keeps a reference to problem
  double operator()(std::span<const double> genes) const;

 private:
  const Problem& problem_;
  WorldIndex index_;
  std::vector<chromosome::Basis> basis_;  // at each checked point
};

struct PathSearchResult {
  bool found = false;                  // a path passed the samples and the continuous certificate
  JointPath path;                      // the best path (certified when found)
  double fitness = 0.0;                // Eq. 8
  std::vector<double> joint_distance;  // f_k of Eq. 9
  GaResult ga;                         // the paper's GA, or the same record of a pagmo optimizer
  Certificate certificate;             // of `path` with the links grown by min_clearance (when found)
  Optimizer optimizer = Optimizer::paper_ga;
  int restarts = 0;        // pagmo optimizers: fresh populations after a stall
  int samples_added = 0;   // pagmo optimizers: points of r added where a certificate found contact
  double violation = 0.0;  // feasibility.hpp's measure of the best (0 when found)
  // Evaluations spent up to the first certified path (the structured search records it).
  std::optional<long> escape_evaluations;
  // A path of pieces (piecewise_search.hpp): the wall time its waypoint search took, and why it
  // found none when it did not.
  PathFamily family = PathFamily::single;
  double waypoint_seconds = 0.0;
  std::string waypoint_failure;
  long single_evaluations = 0;    // planner.path auto: the single polynomial's search, tried first
  bool single_cut_short = false;  // ... stopped at its half of the time limit
  // When none was found: the genes of the candidate nearest to feasible that the search saw
  // (the least violation; the paper's GA: the last candidate its certificate refused).
  std::optional<std::vector<double>> closest;
};

// options.path.optimizer selects the search:
// paper_ga: the paper's GA with the death penalty. Every candidate that becomes the best is
// certified continuously (certificate.hpp) and the joint ranges are checked exactly; one that
// fails is marked infeasible and the search carries on.
// Once `deadline` expires a search stops after the current generation (a certificate cut
// short counts as failed).
// cmaes, sade, de, pso: pagmo2's optimizers on feasibility.hpp's ranking, in options.path.lanes
// independent restart chains (evolutionary_search.cpp).
PathSearchResult search_path(const Problem& problem, const Options& options, const Deadline& deadline = {});
// The pagmo search alone, without the final tight certificate and Eq. 9 distances that
// search_path adds to whatever either search found.
PathSearchResult evolutionary_search(const Problem& problem, const Options& options, const Deadline& deadline = {});

// What search_path adds to a found path: Eq. 9's distances and the tight final certificate
// (found becomes false when that certificate cannot prove the path). The certificate pins the
// clearance to 1e-4 m (formats.md allows a certified lower bound; 1e-6 m took 3-7x the
// intervals, 10x where the clearance stays at its minimum over a stretch of r: docs/method.md),
// and to 1e-6 m in the paper's mode, whose outputs are a fixed point.
void finish_path(const Problem& problem, const Options& options, PathSearchResult& out, const Deadline& deadline);
void finish_path(const Problem& problem, const WorldIndex& world, const Options& options, PathSearchResult& out,
                 const Deadline& deadline);

// Proof-only certification of a candidate: joint ranges exact, and the continuous certificate
// of the robot grown by min_clearance. On failure, `witness` is an r where it fails.
struct CandidateCheck {
  bool certified = false;
  double witness = 0.0;
};
CandidateCheck certify_candidate(const Problem& problem, const Options& options, const JointPath& path,
                                 const Deadline& deadline = {});
// The same with the problem's world indexed once by the caller.
CandidateCheck certify_candidate(const Problem& problem, const WorldIndex& world, const Options& options,
                                 const JointPath& path, const Deadline& deadline = {});
// certify_candidate's verdict alone, for callers that want no witness: the same verdict from
// fewer leaves (verdict_check, certificate.hpp).
bool candidate_certified(const Problem& problem, const WorldIndex& world, const Options& options, const JointPath& path,
                         const Deadline& deadline = {});

// True when every joint of `path` stays within its limits for all r (exact extrema).
bool within_joint_limits(const Robot& robot, const JointPath& path);

}  // namespace heptaplan
