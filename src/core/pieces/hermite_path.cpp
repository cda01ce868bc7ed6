#include "core/pieces/hermite_path.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace heptaplan {
namespace {

// c4..c7 from what u = 1 asks after c0..c3: rows are the 0th..3rd derivatives of u^4..u^7 at 1.
const Eigen::Matrix4d& upper_inverse() {
  static const Eigen::Matrix4d inverse = [] {
    Eigen::Matrix4d m;
    m << 1, 1, 1, 1, 4, 5, 6, 7, 12, 20, 30, 42, 24, 60, 120, 210;
    return Eigen::Matrix4d(m.inverse());
  }();
  return inverse;
}

// x rounded to 39 significant bits (a relative change below 2e-12).
double to_39_bits(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);  // in [0.5, 1)
  return std::ldexp(std::nearbyint(std::ldexp(mantissa, 39)), exponent - 39);
}

bool at_rest(const KnotValue& v) { return v[1] == 0.0 && v[2] == 0.0 && v[3] == 0.0; }

}  // namespace

Coefficients hermite_row(const KnotValue& from, const KnotValue& to, double length) {
  // At rest at both ends the row is the move times 35, -84, 70, -20 (the smoothstep). With the
  // move rounded to 39 significant bits every product and sum in its derivatives at u = 0 and 1
  // is exact in double: a chain that stops at its knots meets formats.md's 1e-9 on d3theta/dr3
  // there however short its pieces (otherwise a sum of terms up to 8,400 times the move that
  // cancel, divided by the length cubed; docs/method.md). The end angle moves by < 2e-12 of the move.
  if (at_rest(from) && at_rest(to)) {
    const double move = to_39_bits(to[0] - from[0]);
    return Coefficients{from[0], 0, 0, 0, 35 * move, -84 * move, 70 * move, -20 * move};
  }
  // In u the d-th derivative is length^d times the one in r.
  const double l2 = length * length, l3 = l2 * length;
  const double a[4] = {from[0], from[1] * length, from[2] * l2, from[3] * l3};
  const double b[4] = {to[0], to[1] * length, to[2] * l2, to[3] * l3};
  Coefficients c{};
  c[0] = a[0];
  c[1] = a[1];
  c[2] = a[2] / 2;
  c[3] = a[3] / 6;
  // What c0..c3 contribute at u = 1 to each derivative.
  // The angle as a difference, so that its size does not cost the derivatives digits.
  const Eigen::Vector4d rest(b[0] - a[0] - (c[1] + c[2] + c[3]), b[1] - (c[1] + 2 * c[2] + 3 * c[3]),
                             b[2] - (2 * c[2] + 6 * c[3]), b[3] - 6 * c[3]);
  const Eigen::Vector4d high = upper_inverse() * rest;
  for (int i = 0; i < 4; ++i) c[static_cast<std::size_t>(4 + i)] = high[i];
  return c;
}

JointPath hermite_path(std::span<const Knot> knots) {
  if (knots.size() < 2 || knots.front().r != 0.0 || knots.back().r != 1.0)
    throw std::invalid_argument("hermite_path: needs knots from r = 0 to r = 1");
  JointPath path;
  for (std::size_t i = 1; i < knots.size(); ++i) {
    const Knot &a = knots[i - 1], &b = knots[i];
    if (!(b.r > a.r) || a.joints.size() != b.joints.size())
      throw std::invalid_argument("hermite_path: knots out of order or of different joint counts");
    PathPiece piece{a.r, b.r, {}};
    for (std::size_t k = 0; k < a.joints.size(); ++k)
      piece.joints.push_back(hermite_row(a.joints[k], b.joints[k], b.r - a.r));
    path.pieces.push_back(std::move(piece));
  }
  return path;
}

std::vector<Knot> knots_of(const JointPath& path) {
  std::vector<Knot> out;
  auto knot = [&](double r) {
    Knot k{r, {}};
    for (int j = 0; j < path.dof(); ++j)
      k.joints.push_back({path.value(j, r, 0), path.value(j, r, 1), path.value(j, r, 2), path.value(j, r, 3)});
    return k;
  };
  out.push_back(knot(0.0));
  for (double r : path.knots()) out.push_back(knot(r));
  out.push_back(knot(1.0));
  return out;
}

}  // namespace heptaplan
