// The joint path: one 7th-degree polynomial of normalised time r in [0, 1] per joint, with
// the start and goal angles fixed and zero velocity and acceleration at both ends.
#pragma once

#include <array>
#include <span>
#include <vector>

namespace heptaplan {

using Coefficients = std::array<double, 8>;  // a0 .. a7, ascending powers of r

// theta(r) = start + (goal - start)(10 r^3 - 15 r^4 + 6 r^5) + r^3 (r - 1)^3 (a6 + a7 (r + 3)):
// the unique 7th-degree polynomial with these ends, zero end velocity and acceleration, and
// the given r^6 and r^7 coefficients.
Coefficients joint_polynomial(double start, double goal, double a6, double a7);

struct JointPath {
  std::vector<Coefficients> joints;  // one row per joint

  // Genes are (a6_1, a7_1, a6_2, a7_2, ...), the paper's chromosome.
  static JointPath from_genes(std::span<const double> start, std::span<const double> goal,
                              std::span<const double> genes);

  int dof() const { return static_cast<int>(joints.size()); }
  // d-th derivative with respect to r (0 <= d <= 7) of joint k at r.
  double value(int joint, double r, int derivative = 0) const;
  // All joints at r; out.size() == dof().
  void evaluate(double r, int derivative, std::span<double> out) const;
  // Exact largest |d-th derivative| of joint k over r in [0, 1].
  double peak(int joint, int derivative) const;
  // Exact minimum and maximum of joint k's angle over r in [0, 1].
  std::pair<double, double> range(int joint) const;
};

}  // namespace heptaplan
