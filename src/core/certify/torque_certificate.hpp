// A rigorous torque certificate for a timed joint path: proof that |tau_k(r; T)| stays within
// its limit for EVERY r in [0, 1], not just on the check grid, or a point r where it does not.
// Mean-value form in interval arithmetic, with adaptive best-first bisection of [0, 1].
#pragma once

#include "core/deadline.hpp"
#include "core/math/verdict.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/robot.hpp"

#include <limits>

namespace heptaplan {

struct TorqueCertificateOptions {
  int initial_intervals = 16;  // the first, uniform partition of [0, 1], split at every knot (bisection adapts)
  // Keep bisecting until worst_upper - worst_sampled <= tolerance (ratio units). The default
  // stops as soon as the limit is proven or a point is proven to violate it.
  double tolerance = std::numeric_limits<double>::infinity();
  double min_width = 1e-12;            // narrowest sub-interval of r before giving up (undecided)
  long max_intervals = 1'000'000;      // sub-intervals evaluated before giving up (undecided)
  const Deadline* deadline = nullptr;  // undecided once it expires (checked every 256 intervals)
  // Polish the witness to its local peak even when proven (worst_sampled then a better lower
  // bound); a caller that only needs the verdict, or a violation's witness, saves the time.
  bool polish_proven = true;
};

struct TorqueCertificate {
  // proven: |tau_k(r)| <= limit_k for all r in [0, 1] and all k; violated: at r = witness;
  // undecided: neither within min_width / max_intervals.
  Verdict verdict = Verdict::undecided;
  double worst_upper = 0;    // certified upper bound of max_k max_r |tau_k(r)| / max_torque_k
  double worst_sampled = 0;  // certified lower bound of the same: the ratio at r = witness
  double witness = 0;        // violated: |tau_joint(witness)| > limit_joint
  int joint = 0;             // 0-based joint of the witness
  long intervals = 0;        // sub-intervals evaluated
};

// Proves |tau_k(r; T)| <= limit_k := max_torque_k * (1 - margin) for all r in [0, 1], T =
// duration, gravity included; or returns violated with a witness r where tau provably
// exceeds limit_k (the first violation met in best-first order, i.e. near the largest upper
// bound, polished to the nearby local peak; with a finite tolerance, the worst to within it);
// or undecided when neither closes, which happens only when max |tau_k| / limit_k is 1 to
// within rounding (then certify with a slightly smaller margin than the solver used).
TorqueCertificate certify_torque(const Robot& robot, const JointPath& path, double duration, double margin,
                                 const TorqueCertificateOptions& options = {});

// The local maximum of |tau_joint(r; T)| (N m) on [r0 - h, r0 + h] ∩ [0, 1] by golden-section
// search to ~1e-12 in r, the best point evaluated (r0 included) in *r_at. Not a bound: the
// constraint point a cutting-plane duration solver adds at a witness.
double local_torque_peak(const Robot& robot, const JointPath& path, double duration, int joint, double r0, double h,
                         double* r_at = nullptr);

}  // namespace heptaplan
