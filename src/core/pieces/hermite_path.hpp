// Piecewise paths by their knots: at each knot the angle and its first three derivatives in r
// of every joint; between two knots the unique polynomial of degree 7 that takes both knots'
// values (7th-degree Hermite interpolation). Such a path is C3 by construction: velocity,
// acceleration and jerk are continuous at every knot, whatever the knots' values.
#pragma once

#include "heptaplan/joint_path.hpp"

#include <array>
#include <span>
#include <vector>

namespace heptaplan {

// One joint at one knot: theta, dtheta/dr, d2theta/dr2, d3theta/dr3.
using KnotValue = std::array<double, 4>;

struct Knot {
  double r = 0.0;
  std::vector<KnotValue> joints;  // one per joint
};

// The piece's row in its own u in [0, 1] (length = r_end - r_begin > 0).
Coefficients hermite_row(const KnotValue& from, const KnotValue& to, double length);

// The path through knots (r strictly increasing from 0 to 1, at least two, the same joint count).
JointPath hermite_path(std::span<const Knot> knots);

// The knots at which a piecewise path's pieces meet, with the derivatives of the piece that
// begins there (and the two ends): hermite_path(knots_of(p)) rebuilds p (to rounding).
std::vector<Knot> knots_of(const JointPath& path);

}  // namespace heptaplan
