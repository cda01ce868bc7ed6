#include "heptaplan/world.hpp"
#include "core/model/world_queries.hpp"

#include "core/model/arm_probes.hpp"
#include "core/model/geometry_queries.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace heptaplan {

using namespace probes;

namespace {

// The indices 0 .. count - 1: every obstacle of a kind. (A hand-made range: clang 14, the fuzz
// build's compiler, cannot use libstdc++ 12's std::views::iota.)
struct AllIndices {
  struct Iterator {
    std::size_t i;
    std::size_t operator*() const { return i; }
    Iterator& operator++() { return ++i, *this; }
    bool operator!=(const Iterator& other) const { return i != other.i; }
  };
  std::size_t count;
  Iterator begin() const { return {0}; }
  Iterator end() const { return {count}; }
};
AllIndices all(std::size_t count) { return {count}; }

// The box of polygon i, computed once per pose.
auto box_on_the_fly(const World& world) {
  return [&world](std::size_t i) { return bounds_of(world.polygons[i]); };
}

}  // namespace

double distance_to_world(const Segment& segment, const World& world) {
  const Probe l = probe(segment);
  double best = inf;
  for (const Circle& c : world.circles) best = std::min(best, distance(segment, c));
  for (const Polygon& p : world.polygons) best = polygon_distance(l, p, bounds_of(p), best);
  return best;
}

// The loops run obstacle by obstacle so that each polygon's box is computed once per pose.

void link_clearances(const Robot& robot, const World& world, std::span<const double> theta, std::span<double> out) {
  link_clearances(robot, world, theta, out, {});
}

void link_clearances(const Robot& robot, const World& world, std::span<const double> theta, std::span<double> out,
                     std::span<const double> caps) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  for (std::size_t k = 0; k < probes.size(); ++k) out[k] = caps.empty() ? inf : caps[k] + robot.links[k].radius;
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k) out[k] = std::min(out[k], distance(probes[k].s, c));
  for (const Polygon& p : world.polygons) {
    const Box pbox = bounds_of(p);
    for (std::size_t k = 0; k < probes.size(); ++k) out[k] = polygon_distance(probes[k], p, pbox, out[k]);
  }
  for (std::size_t k = 0; k < probes.size(); ++k) out[k] -= robot.links[k].radius;
}

double arm_clearance(const Robot& robot, const World& world, std::span<const double> theta) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  double clearance = inf;
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k)
      clearance = std::min(clearance, distance(probes[k].s, c) - robot.links[k].radius);
  return polygon_clearance(robot, world, probes, clearance, box_on_the_fly(world));
}

bool arm_collides(const Robot& robot, const World& world, std::span<const double> theta) {
  const auto links = Links(robot, theta);
  return collides_with(robot, world, links.probes(), all(world.circles.size()), all(world.polygons.size()),
                       box_on_the_fly(world));
}

std::vector<std::vector<Polygon>> convex_pieces(const World& world) {
  std::vector<std::vector<Polygon>> out;
  for (const Polygon& p : world.polygons) out.push_back(triangulate(p));
  return out;
}

ArmDeficit arm_deficit(const Robot& robot, const World& world, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin) {
  const auto links = Links(robot, theta);
  return deficit_of(robot, world, pieces, links.probes(), margin, all(world.circles.size()), all(world.polygons.size()),
                    box_on_the_fly(world));
}

}  // namespace heptaplan
