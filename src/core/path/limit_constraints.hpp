// Step 2's limits at fixed points of r as smooth functions of the genes and the duration T,
// for a path search that minimises T itself (planner.objective: time). Under linear time
// scaling joint k's velocity is theta_k'(r) / T, its acceleration theta_k''(r) / T^2, its jerk
// theta_k'''(r) / T^3, and its torque comes from the inverse dynamics of those; theta_k is
// linear in its two genes, so every limit has an exact gradient.
#pragma once

#include "heptaplan/problem.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace heptaplan {

enum class LimitKind { velocity, acceleration, jerk, torque };

class LimitConstraints {
 public:
  // The limits of problem.robot at the points r (each in [0, 1]). Keeps a reference to problem.
  LimitConstraints(const Problem& problem, std::span<const double> r);

  // One constraint per point, joint and kind, in the order [(point * dof + joint) * 4 + kind].
  std::size_t size() const { return 4 * points_.size() * static_cast<std::size_t>(dof_); }
  // The number of variables: the 2 N genes (a6_1, a7_1, a6_2, ...), then T.
  std::size_t variables() const { return 2 * static_cast<std::size_t>(dof_) + 1; }
  double point(std::size_t constraint) const { return points_[constraint / (4 * dof_)].r; }
  int joint(std::size_t constraint) const { return static_cast<int>(constraint / 4 % dof_); }
  LimitKind kind(std::size_t constraint) const { return static_cast<LimitKind>(constraint % 4); }

  // values[c] = |quantity| / limit - 1 (<= 0 where the limit holds) and, when gradient is not
  // empty, its derivatives gradient[c * variables() + v]. T > 0. Where a quantity is exactly 0
  // the gradient taken is that of +quantity (|x| has no derivative there; the constraint is
  // then as far from binding as it gets).
  void evaluate(std::span<const double> genes, double duration, std::span<double> values,
                std::span<double> gradient) const;

 private:
  // What one point of r contributes: the r-derivatives 0..3 of the quintic and of the two shapes.
  struct Point {
    double r;
    std::array<double, 4> quintic, shape6, shape7;
  };

  const Problem& problem_;
  int dof_;
  std::vector<Point> points_;
};

}  // namespace heptaplan
