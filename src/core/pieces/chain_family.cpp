#include "core/pieces/chain_family.hpp"

#include "core/path/path_search.hpp"

#include <cmath>
#include <numbers>

namespace heptaplan {
namespace {

constexpr double kRange = 2 * std::numbers::pi;  // every gene's range, either way

class ChainFamily final : public LinearFamily {
 public:
  ChainFamily(std::vector<Knot> knots, int samples, std::size_t free, const std::vector<bool>& pinned)
      : knots_(std::move(knots)), path_(hermite_path(knots_)), dof_(knots_.front().joints.size()), free_(free) {
    const std::size_t n = knots_.size();
    for (std::size_t i = 0; i < n; ++i) {  // gene units: the mean length of the knot's pieces
      unit_.push_back(i == 0 || i + 1 == n ? 1.0 : 0.5 * (knots_[i + 1].r - knots_[i - 1].r));
      const bool fixed = i == 0 || i + 1 == n || (i < pinned.size() && pinned[i]);
      block_.push_back(fixed ? kNone : free_ * moving_++);
    }
    for (std::size_t p = 0; p + 1 < n; ++p) pieces_.push_back(piece(p));
    const int intervals = simpson_intervals(samples);
    for (std::size_t p = 0; p + 1 < n; ++p) nodes(p, intervals);
  }

  std::size_t dof() const override { return dof_; }
  std::size_t genes_per_joint() const override { return free_ * moving_; }
  double base(std::size_t k, double r, int d) const override { return path_.value(static_cast<int>(k), r, d); }
  ShapeRow shapes(double r, int d) const override {
    const std::size_t p = path_.piece_at(r);
    const Piece& piece = pieces_[p];
    const double u = (r - knots_[p].r) / piece.length;
    ShapeRow row{piece.first, piece.shapes.size(), {}};
    const double scale = std::pow(piece.length, -d);  // d/dr = (d/du) / length
    for (std::size_t j = 0; j < row.count; ++j) row.value[j] = row_derivative(piece.shapes[j], u, d) * scale;
    return row;
  }
  double distance(std::span<const double> genes, std::span<double> gradient) const override {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    const std::size_t m = genes_per_joint();
    double total = 0.0;
    for (std::size_t k = 0; k < dof_; ++k) {
      for (const Node& node : nodes_) {
        const double* g = genes.data() + k * m + node.first;
        double d = node.base[k];
        for (std::size_t j = 0; j < node.count; ++j) d += g[j] * node.slope[j];
        const double root = std::sqrt(1.0 + d * d);
        total += node.weight * root;
        if (gradient.empty()) continue;
        for (std::size_t j = 0; j < node.count; ++j)
          gradient[k * m + node.first + j] += node.weight * d / root * node.slope[j];
      }
    }
    return total;
  }
  JointPath decode(std::span<const double> genes) const override {
    std::vector<Knot> knots = knots_;
    const std::size_t m = genes_per_joint();
    for (std::size_t i = 0; i < knots.size(); ++i)
      for (std::size_t k = 0; k < dof_ && block_[i] != kNone; ++k)
        for (std::size_t d = 0; d < free_; ++d)
          knots[i].joints[k][d] += genes[k * m + block_[i] + d] / std::pow(unit_[i], static_cast<double>(d));
    return hermite_path(knots);
  }
  double gene_min() const override { return -kRange; }
  double gene_max() const override { return kRange; }

 private:
  struct Piece {
    double length = 1.0;
    std::size_t first = 0;             // the gene of the first shape not zero on it
    std::vector<Coefficients> shapes;  // in u, of genes first, first + 1, ...
  };
  struct Node {  // a point of Simpson's rule
    double weight = 0.0;
    std::vector<double> base;  // dtheta_k/dr with the genes zero
    std::size_t first = 0, count = 0;
    std::array<double, 8> slope{};  // d(shape)/dr
  };

  // The shapes on piece p: those of its first knot's genes, then its last's (fixed knots have
  // none), consecutive genes.
  Piece piece(std::size_t p) const {
    Piece out;
    out.length = knots_[p + 1].r - knots_[p].r;
    out.first = block_[p] != kNone ? block_[p] : block_[p + 1] != kNone ? block_[p + 1] : 0;
    for (const std::size_t i : {p, p + 1}) {
      if (block_[i] == kNone) continue;
      for (std::size_t d = 0; d < free_; ++d) {
        KnotValue unit{}, zero{};
        unit[d] = 1.0 / std::pow(unit_[i], static_cast<double>(d));
        out.shapes.push_back(i == p ? hermite_row(unit, zero, out.length) : hermite_row(zero, unit, out.length));
      }
    }
    return out;
  }

  // Simpson's nodes on piece p, as travel_distance(JointPath, ...) spaces them.
  void nodes(std::size_t p, int intervals) {
    const Piece& piece = pieces_[p];
    const PathPiece& rows = path_.pieces[p];
    const int m0 = std::max(2, static_cast<int>(std::lround(intervals * piece.length)));
    const int m = m0 + m0 % 2;
    const double h = 1.0 / m;
    for (int s = 0; s <= m; ++s) {
      const double u = s * h;
      Node node;
      node.weight = (s == 0 || s == m ? 1.0 : s % 2 ? 4.0 : 2.0) * h * piece.length / 3.0;
      for (std::size_t k = 0; k < dof_; ++k) node.base.push_back(row_derivative(rows.joints[k], u, 1) / piece.length);
      node.first = piece.first;
      node.count = piece.shapes.size();
      for (std::size_t j = 0; j < node.count; ++j) node.slope[j] = row_derivative(piece.shapes[j], u, 1) / piece.length;
      nodes_.push_back(std::move(node));
    }
  }

  std::vector<Knot> knots_;
  JointPath path_;
  std::size_t dof_;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t free_;  // the derivatives free at each moving knot, from the angle on
  std::size_t moving_ = 0;
  std::vector<double> unit_;
  std::vector<std::size_t> block_;  // each knot's first gene, kNone for a fixed one
  std::vector<Piece> pieces_;
  std::vector<Node> nodes_;
};

}  // namespace

std::shared_ptr<const LinearFamily> chain_family(std::vector<Knot> knots, int samples, std::size_t free,
                                                 const std::vector<bool>& pinned) {
  return std::make_shared<ChainFamily>(std::move(knots), samples, free, pinned);
}

}  // namespace heptaplan
