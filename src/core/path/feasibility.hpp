// Feasibility rules for the path search (Deb's rules): a measure of how badly a chromosome
// violates the constraints, and a ranking in which any feasible path beats any infeasible one,
// less violation wins among infeasible paths and higher fitness (Eq. 8) among feasible ones.
// The joint ranges come first: a path that leaves them at a checked point ranks below every
// path that keeps them, and only then are collisions measured. The joint pass is the cheap one,
// and it rejects most random chromosomes (docs/method.md has the numbers).
// Collisions are then measured coarse to fine: at every kCoarse-th of the `samples` points
// first, and at all checked points only for a path clear at those; a path clear at the coarse
// points ranks above every path that is not.
#pragma once

#include "core/model/world_index.hpp"
#include "core/path/chromosome.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <array>
#include <span>
#include <vector>

namespace heptaplan {

struct PathEvaluation {
  bool feasible = false;  // at every checked r: joints in range, no contact, clearance >= margin
  bool in_range = false;  // at every checked r: joints in range
  bool fine = false;      // in range and clear at the coarse points: measured at all of them
  // Mean over the checked r of the joint-limit excess (rad) when !in_range, else mean over
  // the coarse (!fine) or all (fine) checked points of the clearance deficit (m); 0 when feasible.
  double violation = 0.0;
  double distance = 0.0;  // f_1 + ... + f_N of Eq. 9 (computed for feasible paths only)
  double fitness() const { return feasible ? 1.0 / distance : 0.0; }  // Eq. 8
};

// The feasibility rules: true when a ranks strictly before b.
bool better(const PathEvaluation& a, const PathEvaluation& b);

class PathEvaluator {
 public:
  // Checks options.samples evenly spaced points of r with margin options.path.min_clearance.
  // Keeps references to both.
  PathEvaluator(const Problem& problem, const Options& options);

  // The clearance deficit of link k at r is the sum over obstacles of
  // max(0, margin - signed clearance), world.hpp's arm_deficit; the joint-limit excess of joint
  // k is max(0, lo - theta_k) + max(0, theta_k - hi). Thread-safe (const, no shared buffers).
  PathEvaluation operator()(std::span<const double> genes) const;

  // The ranking as one number to minimise, for unconstrained optimizers: the distance when
  // feasible, infeasible_offset() + violation when in range, out_of_range_offset() + violation
  // otherwise. infeasible_offset() exceeds the distance of every chromosome within
  // coefficient_range; each next offset exceeds the one before by more than any clearance deficit.
  double objective(const PathEvaluation& e) const {
    if (e.feasible) return e.distance;
    if (!e.in_range) return out_of_range_offset_ + e.violation;
    return (e.fine ? offset_ : coarse_offset_) + e.violation;
  }
  double infeasible_offset() const { return offset_; }
  double coarse_offset() const { return coarse_offset_; }
  double out_of_range_offset() const { return out_of_range_offset_; }

  // Adds r to the checked points (adaptive samples); false when it is checked already.
  bool add_sample(double r);
  int checked_points() const { return static_cast<int>(r_.size()); }
  const WorldIndex& world_index() const { return index_; }

 private:
  static constexpr std::size_t kCoarse = 4;
  const Problem& problem_;
  const Options& options_;
  std::size_t samples_;  // the evenly spaced points come first in r_; added ones after
  WorldIndex index_;
  std::vector<std::vector<Polygon>> pieces_;
  std::vector<double> r_;
  std::vector<chromosome::Basis> basis_;  // at each checked point
  int intervals_;                         // Simpson intervals of Eq. 9, from options.samples
  double offset_, coarse_offset_, out_of_range_offset_;
};

}  // namespace heptaplan
