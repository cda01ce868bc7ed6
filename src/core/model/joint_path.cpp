#include "heptaplan/joint_path.hpp"

#include "core/math/polynomial.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace heptaplan {
namespace {

// Coefficients of the d-th derivative of a 7th-degree polynomial (8 - d of them).
std::vector<double> derivative_coefficients(const Coefficients& c, int d) {
  std::vector<double> out(c.begin(), c.end());
  for (int i = 0; i < d; ++i) out = polynomial::derivative(out);
  return out;
}

}  // namespace

Coefficients joint_polynomial(double start, double goal, double a6, double a7) {
  const double span = goal - start;
  // The quintic 10r^3 - 15r^4 + 6r^5 meets all six end conditions; r^3 (r-1)^3 and
  // r^3 (r-1)^3 (r+3) vanish to second order at both ends and carry r^6 and r^7.
  return {start,
          0.0,
          0.0,
          10.0 * span - a6 - 3.0 * a7,
          -15.0 * span + 3.0 * a6 + 8.0 * a7,
          6.0 * span - 3.0 * a6 - 6.0 * a7,
          a6,
          a7};
}

JointPath JointPath::from_genes(std::span<const double> start, std::span<const double> goal,
                                std::span<const double> genes) {
  if (start.size() != goal.size() || genes.size() != 2 * start.size())
    throw std::invalid_argument("JointPath::from_genes: sizes do not match");
  JointPath path;
  path.joints.reserve(start.size());
  for (std::size_t k = 0; k < start.size(); ++k)
    path.joints.push_back(joint_polynomial(start[k], goal[k], genes[2 * k], genes[2 * k + 1]));
  return path;
}

// kFalling[d][i] = i! / (i - d)!, the factor the d-th derivative puts on the r^i term.
constexpr auto kFalling = [] {
  std::array<std::array<double, 8>, 8> f{};
  for (int d = 0; d < 8; ++d)
    for (int i = d; i < 8; ++i) {
      f[d][i] = 1.0;
      for (int j = 0; j < d; ++j) f[d][i] *= i - j;
    }
  return f;
}();

double JointPath::value(int joint, double r, int d) const {
  assert(d >= 0 && d <= 7);
  const Coefficients& c = joints[static_cast<std::size_t>(joint)];
  const auto& factor = kFalling[static_cast<std::size_t>(d)];
  double y = 0.0;
  for (int i = 7; i >= d; --i) y = y * r + factor[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(i)];
  return y;
}

void JointPath::evaluate(double r, int d, std::span<double> out) const {
  for (int k = 0; k < dof(); ++k) out[static_cast<std::size_t>(k)] = value(k, r, d);
}

double JointPath::peak(int joint, int d) const {
  const auto [lo, hi] =
      polynomial::extrema(derivative_coefficients(joints[static_cast<std::size_t>(joint)], d), 0.0, 1.0);
  return std::max(std::abs(lo), std::abs(hi));
}

std::pair<double, double> JointPath::range(int joint) const {
  const Coefficients& c = joints[static_cast<std::size_t>(joint)];
  return polynomial::extrema(std::vector<double>(c.begin(), c.end()), 0.0, 1.0);
}

}  // namespace heptaplan
