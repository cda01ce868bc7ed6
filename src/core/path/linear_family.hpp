// A family of joint paths linear in its genes: joint k's angle is
//   theta_k(r) = base_k(r) + sum_j genes[k m + j] shape_j(r),
// the same m shapes for every joint. The paper's chromosome is one (m = 2: s6 and s7 over the
// quintic, chromosome.hpp); a chain of pieces with the values at its interior knots as genes is
// another (pieces/chain_family.hpp). The gradient searches see a path only through this.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <span>

namespace heptaplan {

// The shapes that are not zero at one r: shape_first .. shape_(first + count - 1).
struct ShapeRow {
  std::size_t first = 0, count = 0;
  std::array<double, 8> value{};
};

// The d-th derivative of a row (ascending powers) at u.
inline double row_derivative(const Coefficients& c, double u, int d) {
  double v = 0.0;
  for (int i = 7; i >= d; --i) {
    double factor = 1.0;
    for (int j = 0; j < d; ++j) factor *= i - j;
    v = v * u + factor * c[static_cast<std::size_t>(i)];
  }
  return v;
}

class LinearFamily {
 public:
  virtual ~LinearFamily() = default;
  virtual std::size_t dof() const = 0;
  virtual std::size_t genes_per_joint() const = 0;
  std::size_t genes() const { return dof() * genes_per_joint(); }
  // The d-th derivative in r (0 <= d <= 3) of theta_k with every gene zero, and of the shapes.
  virtual double base(std::size_t joint, double r, int d = 0) const = 0;
  virtual ShapeRow shapes(double r, int d = 0) const = 0;
  // Eq. 9's f_1 + ... + f_N of decode(genes), its gradient into gradient (overwritten) when not
  // empty.
  virtual double distance(std::span<const double> genes, std::span<double> gradient) const = 0;
  virtual JointPath decode(std::span<const double> genes) const = 0;
  // The range every gene is searched in.
  virtual double gene_min() const = 0;
  virtual double gene_max() const = 0;
};

// The paper's chromosome (a6_1, a7_1, a6_2, ...) between problem's start and goal, in
// options.path.coefficients, with Eq. 9 on simpson_intervals(options.samples). Keeps a
// reference to problem.
std::shared_ptr<const LinearFamily> chromosome_family(const Problem& problem, const Options& options);

}  // namespace heptaplan
