// A broad phase for the arm-versus-world queries: the obstacles' boxes in an R-tree, so that a
// query looks at the obstacles near the arm, not at all of them. Every query returns what its
// world.hpp namesake returns, to the last bit: an obstacle is left out only where it cannot
// change the result (farther than the nearest one found so far, or than the radius and margin
// a boolean or a deficit depends on), with a margin for rounding in the boxes.
#pragma once

#include "core/model/world_queries.hpp"
#include "heptaplan/world.hpp"

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace heptaplan {

class WorldIndex {
 public:
  // Below this many obstacles the full scan is cheaper than the tree (docs/benchmarks.md).
  static constexpr std::size_t kMinIndexed = 64;

  // Keeps a reference to world. Worlds with fewer than min_indexed obstacles get no tree and
  // every query runs world.hpp's full scan.
  explicit WorldIndex(const World& world, std::size_t min_indexed = kMinIndexed);
  // The same for queries about `robot`'s links: the obstacles farther than twice its reach from
  // its base go into a second tree, built only when a query's box comes near them (the arm's
  // own queries seldom do), so far obstacles cost a plan little more than their boxes.
  WorldIndex(const World& world, const Robot& robot, std::size_t min_indexed = kMinIndexed);

  const World& world() const { return *world_; }
  bool indexed() const { return tree_ != nullptr; }

  struct Tree;  // world_index.cpp
  const Tree& tree() const { return *tree_; }

 private:
  // Obstacles whose boxes are farther than far_beyond from centre go into the far tree.
  WorldIndex(const World& world, const Vec2& centre, double far_beyond, std::size_t min_indexed);

  const World* world_;
  std::shared_ptr<const Tree> tree_;  // shared: copies of an index share its tree
};

// world.hpp's queries through the index.
double distance_to_world(const Segment& segment, const WorldIndex& index);
void link_clearances(const Robot& robot, const WorldIndex& index, std::span<const double> theta, std::span<double> out);
// With a cap per link, as world_queries.hpp's.
void link_clearances(const Robot& robot, const WorldIndex& index, std::span<const double> theta, std::span<double> out,
                     std::span<const double> caps);
double arm_clearance(const Robot& robot, const WorldIndex& index, std::span<const double> theta);
bool arm_collides(const Robot& robot, const WorldIndex& index, std::span<const double> theta);
ArmDeficit arm_deficit(const Robot& robot, const WorldIndex& index, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin);

}  // namespace heptaplan
