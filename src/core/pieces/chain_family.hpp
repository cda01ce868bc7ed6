// A chain of pieces (hermite_path.hpp) with its knots' positions fixed, as a linear path family
// (linear_family.hpp): the genes are offsets of each moving knot's angle and next `free` - 1
// derivatives in r (free = 1: the angles only), the derivative d in units of the knot's mean
// adjacent piece length^d so that every gene is an angle's size. Genes zero are the chain
// itself. The end knots and the pinned ones (the user's via points) do not move.
#pragma once

#include "core/path/linear_family.hpp"
#include "core/pieces/hermite_path.hpp"

#include <memory>
#include <vector>

namespace heptaplan {

// Knots from r = 0 to 1 as hermite_path takes them, 1 <= free <= 4, pinned[i] for knot i (may be
// shorter than knots); Eq. 9 on simpson_intervals(samples), per piece as
// travel_distance(JointPath, ...) takes it.
std::shared_ptr<const LinearFamily> chain_family(std::vector<Knot> knots, int samples, std::size_t free,
                                                 const std::vector<bool>& pinned = {});

}  // namespace heptaplan
