// The knots of a chain moved for the fastest motion (`objective: time`): where the pieces meet
// in r decides how much of T each gets, and so the least feasible T of the whole. The chain's
// shape between its waypoints follows the knots, so T is a black box of their positions here,
// minimised by a derivative-free trust-region solver (NLopt's BOBYQA).
#pragma once

#include "core/deadline.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/robot.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace heptaplan {

// The chain at knots r (0 = r_0 < ... < r_m = 1); none where it cannot be built (e.g. a spacing
// past formats.md's knot tolerance).
using ChainAt = std::function<std::optional<JointPath>(const std::vector<double>& r)>;

struct KnotMove {
  std::vector<double> r;  // the knots with the least T found: the given ones when none is lower
  double duration = 0.0;  // least_duration there (infinite when the given knots have none)
  long chains = 0;        // chains built and timed
};

// Each piece's length relative to the first piece's may grow or shrink by up to e^kShareRange
// times its given ratio.
inline constexpr double kShareRange = 1.0;
inline constexpr long kKnotEvaluations = 100;  // chains timed at most

KnotMove fastest_knots(const ChainAt& chain_at, std::vector<double> r, const Robot& robot, const Options& options,
                       const Deadline& deadline = {});

}  // namespace heptaplan
