// The arm-versus-world queries only the searches and the certificate use.
#pragma once

#include "heptaplan/world.hpp"

#include <span>
#include <vector>

namespace heptaplan {

// link_clearances (world.hpp) with a cap per link: out[k] is link k's clearance where that is
// below caps[k], and caps[k] (to rounding) where it is not; the obstacles a cap shows to be
// farther are skipped. For a certificate that only needs to know whether each clearance
// exceeds a bound. Bit for bit the uncapped value where that is below the cap.
void link_clearances(const Robot& robot, const World& world, std::span<const double> theta, std::span<double> out,
                     std::span<const double> caps);

// Distance from a segment to the nearest obstacle; +infinity when there is none.
double distance_to_world(const Segment& segment, const World& world);

// Each polygon's triangles (geometry_queries.hpp), in world.polygons' order: computed once per world
// for the signed distances below.
std::vector<std::vector<Polygon>> convex_pieces(const World& world);

struct ArmDeficit {
  double deficit = 0.0;   // sum over links and obstacles of max(0, margin - signed clearance)
  bool collides = false;  // some link touches or enters an obstacle (as arm_collides)
};

// How far the arm at theta is from keeping `margin` (m, >= 0) from every obstacle. A link's
// signed clearance to an obstacle is its signed distance (geometry_queries.hpp) minus its radius:
// negative by the depth of its deepest point inside. `pieces` = convex_pieces(world).
ArmDeficit arm_deficit(const Robot& robot, const World& world, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin);

}  // namespace heptaplan
