// Why a path search failed, read off the closest candidate it saw: where a link enters (or comes
// within planner.min_clearance of) an obstacle and where a joint leaves its range, each
// episode at its worst point, and what to try next.
#pragma once

#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"

#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

inline constexpr int kObstructionScan = 2001;       // evenly spaced points of r scanned
inline constexpr std::size_t kObstructionKept = 5;  // contacts, and joint excursions, kept

// The contact and joint-range episodes of `path` (no advice): every run of scanned points where
// a link's signed clearance to an obstacle is below min_clearance (or a joint is out of range),
// its worst point refined between the scanned points beside it; deepest (worst) first.
Obstruction find_obstruction(const Problem& problem, const Options& options, const JointPath& path);

// What to try next, from what `found` holds, the search used and whether time ran out.
std::vector<std::string> obstruction_advice(const Options& options, const Obstruction& found, bool time_limit_reached);

// Both, for a failed search's closest candidate genes (none when it kept none).
Obstruction explain_failure(const Problem& problem, const Options& options,
                            const std::optional<std::vector<double>>& closest, bool time_limit_reached);

}  // namespace heptaplan
