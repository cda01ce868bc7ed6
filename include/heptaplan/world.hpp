// The obstacles, and the arm-versus-world queries the searches and the certificate use.
#pragma once

#include "heptaplan/robot.hpp"

#include <span>
#include <vector>

namespace heptaplan {

struct World {
  std::vector<Polygon> polygons;
  std::vector<Circle> circles;

  bool empty() const { return polygons.empty() && circles.empty(); }
};

// Distance from a segment to the nearest obstacle; +infinity when there is none.
double distance_to_world(const Segment& segment, const World& world);

// Clearance of each link at joint angles theta: distance to the nearest obstacle minus the
// link's radius (<= 0 means collision; the obstacles' boundaries are solid).
// out.size() must be robot.dof().
void link_clearances(const Robot& robot, const World& world, std::span<const double> theta,
                     std::span<double> out);

// Smallest link clearance at theta; +infinity when the world is empty.
double arm_clearance(const Robot& robot, const World& world, std::span<const double> theta);

// True when some link touches or enters an obstacle. Stops at the first hit.
bool arm_collides(const Robot& robot, const World& world, std::span<const double> theta);

// Each polygon's triangles (geometry.hpp), in world.polygons' order: computed once per world
// for the signed distances below.
std::vector<std::vector<Polygon>> convex_pieces(const World& world);

struct ArmDeficit {
  double deficit = 0.0;   // sum over links and obstacles of max(0, margin - signed clearance)
  bool collides = false;  // some link touches or enters an obstacle (as arm_collides)
};

// How far the arm at theta is from keeping `margin` (m, >= 0) from every obstacle. A link's
// signed clearance to an obstacle is its signed distance (geometry.hpp) minus its radius:
// negative by the depth of its deepest point inside. `pieces` = convex_pieces(world).
ArmDeficit arm_deficit(const Robot& robot, const World& world, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin);

}  // namespace heptaplan
