#include "core/path/gene_scaling.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>

namespace heptaplan {
namespace {

// Trapezoid intervals for H: it only preconditions, so a close value is enough.
constexpr int kIntervals = 256;

}  // namespace

GeneScaling::GeneScaling(const LinearFamily& family) : dof_(family.dof()), m_(family.genes_per_joint()) {
  const auto m = static_cast<Eigen::Index>(m_);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd s(m);
  for (int i = 0; i <= kIntervals; ++i) {
    const ShapeRow row = family.shapes(static_cast<double>(i) / kIntervals, 1);
    s.setZero();
    for (std::size_t j = 0; j < row.count; ++j) s(static_cast<Eigen::Index>(row.first + j)) = row.value[j];
    H += (i == 0 || i == kIntervals ? 0.5 : 1.0) / kIntervals * s * s.transpose();
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(m, m), Lt = M;
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() == Eigen::Success) {  // else the shapes are dependent: the genes as they are
    Lt = llt.matrixU();
    M = Lt.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));  // L^-T = (L^T)^-1
  }
  M_.resize(m_ * m_), Lt_.resize(m_ * m_);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      M_[static_cast<std::size_t>(i * m + j)] = M(i, j);
      Lt_[static_cast<std::size_t>(i * m + j)] = Lt(i, j);
    }
}

namespace {

// out_k = B in_k for every joint's block (B row-major m x m), or out_k = in_k B when transposed.
void per_block(const std::vector<double>& B, std::size_t m, bool transposed, std::span<const double> in,
               std::span<double> out) {
  for (std::size_t base = 0; base < in.size(); base += m)
    for (std::size_t i = 0; i < m; ++i) {
      double v = 0.0;
      for (std::size_t j = 0; j < m; ++j) v += (transposed ? B[j * m + i] : B[i * m + j]) * in[base + j];
      out[base + i] = v;
    }
}

}  // namespace

void GeneScaling::to_genes(std::span<const double> u, std::span<double> g) const { per_block(M_, m_, false, u, g); }

void GeneScaling::to_scaled(std::span<const double> g, std::span<double> u) const { per_block(Lt_, m_, false, g, u); }

void GeneScaling::row_to_scaled(std::span<const double> dg, std::span<double> du) const {
  per_block(M_, m_, true, dg, du);
}

void GeneScaling::gene_row(std::size_t j, std::span<double> du) const {
  std::fill(du.begin(), du.end(), 0.0);
  const std::size_t base = j - j % m_, i = j % m_;
  for (std::size_t c = 0; c < m_; ++c) du[base + c] = M_[i * m_ + c];
}

}  // namespace heptaplan
