#include "core/path/linear_family.hpp"

#include "core/path/chromosome.hpp"
#include "core/path/path_search.hpp"
#include "core/path/travel_gradient.hpp"

namespace heptaplan {
namespace {

class ChromosomeFamily final : public LinearFamily {
 public:
  ChromosomeFamily(const Problem& problem, const Options& options)
      : problem_(problem), range_(options.path.coefficients), intervals_(simpson_intervals(options.samples)) {}

  std::size_t dof() const override { return problem_.start.size(); }
  std::size_t genes_per_joint() const override { return 2; }
  double base(std::size_t k, double r, int d) const override {
    if (d > 0) return row_derivative(joint_polynomial(problem_.start[k], problem_.goal[k], 0.0, 0.0), r, d);
    // chromosome::angle's first two terms, to the bit
    return problem_.start[k] + (problem_.goal[k] - problem_.start[k]) * chromosome::basis_at(r).quintic;
  }
  ShapeRow shapes(double r, int d) const override {
    if (d > 0)
      return {0,
              2,
              {row_derivative(joint_polynomial(0, 0, 1, 0), r, d), row_derivative(joint_polynomial(0, 0, 0, 1), r, d)}};
    const chromosome::Basis b = chromosome::basis_at(r);
    return {0, 2, {b.shape6, b.shape7}};
  }
  double distance(std::span<const double> genes, std::span<double> gradient) const override {
    double total = 0.0;
    for (std::size_t k = 0; k < dof(); ++k) {
      const TravelGradient g = travel_distance_gradient(chromosome::row(problem_, genes, k), intervals_);
      total += g.distance;
      if (!gradient.empty()) gradient[2 * k] = g.d_a6, gradient[2 * k + 1] = g.d_a7;
    }
    return total;
  }
  JointPath decode(std::span<const double> genes) const override { return chromosome::decode(problem_, genes); }
  double gene_min() const override { return range_.min; }
  double gene_max() const override { return range_.max; }

 private:
  const Problem& problem_;
  Range range_;
  int intervals_;
};

}  // namespace

std::shared_ptr<const LinearFamily> chromosome_family(const Problem& problem, const Options& options) {
  return std::make_shared<ChromosomeFamily>(problem, options);
}

}  // namespace heptaplan
