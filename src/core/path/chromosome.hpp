// The paper's chromosome (a6_1, a7_1, a6_2, a7_2, ...) and the joint angles it encodes:
// theta_k(r) = start_k + (goal_k - start_k) q(r) + a6_k s6(r) + a7_k s7(r), with the quintic
// q = 10r^3 - 15r^4 + 6r^5 and the shapes s6 = r^3 (r-1)^3, s7 = s6 (r + 3) (joint_path.hpp).
// Searches evaluate it at fixed points of r, where an angle then costs three products.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/problem.hpp"

#include <span>

namespace heptaplan::chromosome {

struct Basis {  // q, s6 and s7 at one r
  double quintic = 0.0, shape6 = 0.0, shape7 = 0.0;
};

inline Basis basis_at(double r) {
  const double b = r * r * r * (r - 1) * (r - 1) * (r - 1);
  return {r * r * r * (10.0 + r * (-15.0 + 6.0 * r)), b, b * (r + 3.0)};
}

// Joint k's angle at the point of r whose basis is `b`.
inline double angle(const Basis& b, const Problem& problem, std::span<const double> genes, std::size_t k) {
  return problem.start[k] + (problem.goal[k] - problem.start[k]) * b.quintic + genes[2 * k] * b.shape6 +
         genes[2 * k + 1] * b.shape7;
}

// Joint k's row (ascending powers of r), without building a whole path.
inline Coefficients row(const Problem& problem, std::span<const double> genes, std::size_t k) {
  return joint_polynomial(problem.start[k], problem.goal[k], genes[2 * k], genes[2 * k + 1]);
}

inline JointPath decode(const Problem& problem, std::span<const double> genes) {
  return JointPath::from_genes(problem.start, problem.goal, genes);
}

}  // namespace heptaplan::chromosome
