// The genes a gradient search steps in: g = M u, with M block diagonal, one m x m block per
// joint (m = genes_per_joint), M = L^-T for the Gram matrix H = L L^T of the shapes' first
// derivatives,
//   H_ij = integral over [0, 1] of shape_i'(r) shape_j'(r) dr,
// the Hessian of Eq. 9's travel distance sum_k int sqrt(1 + theta_k'^2) dr where theta' = 0.
// In u that Hessian is the identity. The paper's shapes s6 and s7 are 0.998 correlated (H's
// condition number is about 3,000), and SLSQP's quasi-Newton model starts from the identity:
// in the genes it needs several times the evaluations (docs/method.md, "Scaled genes").
#pragma once

#include "core/path/linear_family.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace heptaplan {

class GeneScaling {
 public:
  explicit GeneScaling(const LinearFamily& family);
  // The same blocks for `dof` joints: for families whose shapes do not depend on the problem
  // (the paper's chromosome), so the blocks are worked out once.
  GeneScaling with_dof(std::size_t dof) const {
    GeneScaling out = *this;
    out.dof_ = dof;
    return out;
  }

  std::size_t genes() const { return dof_ * m_; }
  // g = M u.
  void to_genes(std::span<const double> u, std::span<double> g) const;
  // u = M^-1 g = L^T g.
  void to_scaled(std::span<const double> g, std::span<double> u) const;
  // A row of derivatives over g as the row over u: row M.
  void row_to_scaled(std::span<const double> dg, std::span<double> du) const;
  // d g_j / d u (zero outside gene j's joint): row j of M.
  void gene_row(std::size_t j, std::span<double> du) const;

 private:
  std::size_t dof_, m_;
  std::vector<double> M_, Lt_;  // one m x m block, row-major, the same for every joint
};

}  // namespace heptaplan
