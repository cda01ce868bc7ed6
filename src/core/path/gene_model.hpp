// The path search's constraints as smooth functions of the genes of a linear path family
// (linear_family.hpp: the paper's chromosome unless another is given), with exact gradients:
// the signed clearance of (sample, link, obstacle) triples (clearance_gradient.hpp through the
// arm's Jacobian, arm_jacobian.hpp, and theta_k(r) = base_k(r) + sum_j genes_kj shape_j(r)),
// the joint angles at the samples (linear in the genes), a smooth penalty of both, and Eq. 9's
// total travelling distance.
//
// A broad phase keeps it cheap: obstacles the arm cannot come within `reach_margin` of (from
// its base, whatever the angles) are dropped once, and every query skips an obstacle whose
// bounding disc is farther from a link than the cut-off that query needs.
#pragma once

#include "core/model/clearance_gradient.hpp"
#include "core/path/linear_family.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace heptaplan {

class GeneModel {
 public:
  // Checks options.samples evenly spaced points of r. Keeps a reference to problem.
  // Obstacles farther than reach_margin beyond the arm's reach are never looked at.
  GeneModel(const Problem& problem, const Options& options, double reach_margin);
  // The same over another family of paths between problem's start and goal, keeping the angles'
  // derivatives in r up to the `derivatives`-th (at most 3) at every checked point as well.
  GeneModel(const Problem& problem, const Options& options, double reach_margin,
            std::shared_ptr<const LinearFamily> family, int derivatives = 0);

  // A link's clearance to one obstacle at one checked point. link is 1-based (p_{k-1} p_k);
  // obstacle indexes circles first, then polygons.
  struct Triple {
    std::size_t sample = 0, link = 1, obstacle = 0;
    bool operator==(const Triple&) const = default;
  };
  struct Contact {
    Triple triple;
    double clearance = 0.0;
  };
  // Every triple whose clearance at genes is below cutoff, in (sample, link, obstacle) order.
  void contacts(std::span<const double> genes, double cutoff, std::vector<Contact>& out) const;
  // One triple's clearance, and its gradient over the genes into gradient (genes(), overwritten).
  double clearance(std::span<const double> genes, const Triple& triple, std::span<double> gradient) const;
  // Many triples' clearances into values, and their gradients as rows of gradients (genes() each,
  // overwritten) when not empty: the arm's pose at each checked point is computed once.
  void clearances(std::span<const double> genes, std::span<const Triple> triples, std::span<double> values,
                  std::span<double> gradients) const;

  // A joint angle at a checked point; its gradient is shapes(sample).value[j] at gene
  // joint * genes_per_joint + shapes(sample).first + j, zero elsewhere.
  double angle(std::span<const double> genes, std::size_t sample, std::size_t joint) const {
    return derivative(genes, sample, joint, 0);
  }
  // The d-th derivative in r (d up to the constructor's `derivatives`) of a joint angle at a
  // checked point; its gradient in the same way from shapes(sample, d).
  double derivative(std::span<const double> genes, std::size_t sample, std::size_t joint, int d) const {
    const ShapeRow& s = shapes(sample, d);
    const double* g = genes.data() + joint * per_joint_ + s.first;
    double q = base_[(sample * dof() + joint) * orders_ + static_cast<std::size_t>(d)];
    for (std::size_t j = 0; j < s.count; ++j) q += g[j] * s.value[j];
    return q;
  }
  const ShapeRow& shapes(std::size_t sample, int d = 0) const {
    return shapes_[sample * orders_ + static_cast<std::size_t>(d)];
  }

  // sum over checked points, links and obstacles of max(0, target - clearance)^2, plus the
  // squared joint-range excess of every joint at every checked point; its gradient into
  // gradient (overwritten) when not empty. `worst` receives the largest of the clearance
  // deficits below `level` and the joint excesses (0 when every triple keeps `level`).
  // With `give_up` finite and no gradient, it may stop at a checked point where the sum
  // already exceeds `give_up` and return that partial sum (and `worst` so far): enough for
  // a caller that only asks whether the penalty is below `give_up`.
  double penalty(std::span<const double> genes, double target, double level, double& worst, std::span<double> gradient,
                 double give_up = std::numeric_limits<double>::infinity()) const;

  // Eq. 9's f_1 + ... + f_N, and its gradient into gradient (overwritten) when not empty.
  double distance(std::span<const double> genes, std::span<double> gradient) const {
    return family_->distance(genes, gradient);
  }
  JointPath decode(std::span<const double> genes) const { return family_->decode(genes); }
  const LinearFamily& family() const { return *family_; }

  bool add_sample(double r);  // false when r is checked already
  std::size_t samples() const { return r_.size(); }
  std::size_t dof() const { return problem_.start.size(); }
  std::size_t genes() const { return dof() * per_joint_; }
  std::size_t obstacles() const { return obstacles_.size(); }
  const Problem& problem() const { return problem_; }

 private:
  struct Obstacle {
    std::size_t circle = 0, polygon = 0;  // index into world.circles, or into world.polygons
    bool is_circle = true;
    Vec2 centre;  // of a disc that holds the obstacle
    double bound = 0.0;
  };
  std::span<const double> theta_at(std::span<const double> genes, std::size_t sample, std::vector<double>& theta) const;
  // The clearance to o when it is below cutoff (else some value >= cutoff, without gradient).
  ClearanceGradient clearance_at(const Segment& link, double radius, const Obstacle& o, double cutoff) const;
  // Adds weight * d(clearance)/d(genes) of link k at a checked point to gradient.
  void add_gradient(std::size_t sample, std::span<const Vec2> points, std::size_t k, const Vec2& da, const Vec2& db,
                    double weight, std::span<double> gradient) const;

  const Problem& problem_;
  std::vector<Obstacle> obstacles_;
  std::vector<std::vector<PreparedConvex>> pieces_;  // every polygon's convex pieces
  struct Disc {
    Vec2 centre;
    double bound = 0.0;
  };
  std::vector<std::vector<Disc>> piece_discs_;  // a disc holding each piece
  std::shared_ptr<const LinearFamily> family_;
  std::size_t per_joint_;
  std::vector<double> r_;
  std::size_t orders_;  // derivatives kept, the angle's included
  // At each checked point, every joint's base angle and its derivatives, and the shapes'.
  std::vector<double> base_;
  std::vector<ShapeRow> shapes_;
};

}  // namespace heptaplan
