// A continuous collision certificate for a joint path: proof that no point of the arm
// touches an obstacle for any r in [0, 1], not just at samples, and a certified clearance.
#pragma once

#include "core/deadline.hpp"
#include "core/math/verdict.hpp"
#include "core/model/world_index.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/world.hpp"

namespace heptaplan {

struct CertificateOptions {
  int initial_intervals = 100;  // the first partition of [0, 1]
  double tolerance = 1e-6;      // m: how tight the certified clearance must be
  // ... or this share of the smallest clearance measured, where that is looser: a bound within
  // 0.5% of a 0.25 m clearance says as much to a user as one within 1e-4 m, for a fraction of
  // the intervals (certificate.cpp).
  double relative_tolerance = 0.0;
  double min_width = 1e-9;  // narrowest sub-interval before giving up (undecided)
  long max_intervals = 2'000'000;
  const Deadline* deadline = nullptr;  // undecided once it expires (checked every 256 intervals)
  // Only the verdict and `intervals` are wanted, as with an infinite tolerance (which it implies):
  // a link's clearance is then measured only as far as its interval's bound, which decides the
  // same leaves in the same order (certificate.cpp); clearance_lower, clearance_upper and witness
  // mean nothing.
  bool verdict_only = false;
};

// A check that wants the verdict alone (a motion of the waypoint search, a chain of pieces):
// verdict_only, undecided (so refused) at the deadline, from 4 first leaves. The verdict is the
// path's, not the first partition's: the bisection splits every leaf whose bound reaches an
// obstacle until a midpoint collides or every leaf is clear, so only contact narrower than
// min_width could tell partitions apart (tests/test_certificate.cpp). On five random scenes
// that need pieces RRTConnect made the same checks with the same answers, examining 4-20x fewer
// leaves than from 100 (docs/method.md). The witness is then the first colliding midpoint
// found, which depends on the partition: a search that adds it as a sample keeps 100 leaves.
inline constexpr int kVerdictLeaves = 4;
inline CertificateOptions verdict_check(const Deadline& deadline) {
  CertificateOptions o;
  o.initial_intervals = kVerdictLeaves;
  o.deadline = &deadline;
  o.verdict_only = true;
  return o;
}

struct Certificate {
  // proven: the arm keeps a positive clearance for all r in [0, 1]; violated: at r = witness
  // the arm touches or enters an obstacle; undecided: treat as not collision-free.
  Verdict verdict = Verdict::undecided;
  // Certified lower bound on the clearance over all r (the true minimum lies in
  // [clearance_lower, clearance_upper], and the two are within `tolerance` when proven).
  double clearance_lower = 0.0;
  double clearance_upper = 0.0;  // smallest clearance actually measured, at r = witness
  double witness = 0.0;
  long intervals = 0;  // sub-intervals examined
  // m: the larger of CertificateOptions::tolerance and relative_tolerance x clearance_upper,
  // the one it was tightened to
  double tolerance = 0.0;
};

// Bounds how far any point of each link can move within a sub-interval of r (from the exact
// peak joint speeds |dtheta/dr|), and bisects every sub-interval whose bound reaches the
// clearance measured at its midpoint. For an empty world: proven, clearance +inf.
Certificate certify_path(const Robot& robot, const World& world, const JointPath& path,
                         const CertificateOptions& options = {});
// The same with the world indexed once by the caller.
Certificate certify_path(const Robot& robot, const WorldIndex& world, const JointPath& path,
                         const CertificateOptions& options = {});

}  // namespace heptaplan
