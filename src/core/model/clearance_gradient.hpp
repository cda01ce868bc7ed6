// A link's signed clearance to one obstacle with its gradient with respect to the link's end
// points, for the gradient-based path search (structured_search.cpp). The value is the one
// geometry_queries.hpp's signed distances give, minus the link's radius.
//
// Apart, the clearance is |p(s*) - q| - radius for the closest points p(s*) = (1 - s*) a + s* b
// of the link and q of the obstacle: by the envelope theorem its gradient is (1 - s*) n for a
// and s* n for b, with n the unit normal from q to p. Inside a convex piece, a point's signed
// distance is the largest of n_e . p - c_e over the edges e, and the link's is the minimum of
// that along the link; at an end the active edge's normal takes n's place, at a crossing of two
// edges' lines the value is smooth in (a, b) and its gradient is the convex combination of the
// two normals that makes the crossing's value move (derived in clearance_gradient.cpp).
#pragma once

#include "heptaplan/geometry.hpp"

#include <limits>
#include <span>
#include <vector>

namespace heptaplan {

struct ClearanceGradient {
  double clearance = 0.0;  // signed distance minus the link's radius
  Vec2 da = Vec2::Zero();  // d clearance / d a
  Vec2 db = Vec2::Zero();  // d clearance / d b
};

// A disc.
ClearanceGradient clearance_gradient(const Segment& link, double radius, const Circle& circle);
// A convex polygon with its edges' outward unit normals, worked out once for the many links the
// search measures against it.
struct PreparedConvex {
  explicit PreparedConvex(Polygon convex);
  Polygon polygon;
  std::vector<Vec2> outward;  // of the edge from vertex i to i + 1; none (zero) for a repeated vertex
};

// A convex polygon (either winding; repeated or collinear vertices allowed). +infinity, without
// gradient, when the link is seen (from both its ends beyond one edge's line) to be at least
// `cutoff` clear of it.
ClearanceGradient clearance_gradient_convex(const Segment& link, double radius, const PreparedConvex& convex,
                                            double cutoff = std::numeric_limits<double>::infinity());
ClearanceGradient clearance_gradient_convex(const Segment& link, double radius, const Polygon& convex,
                                            double cutoff = std::numeric_limits<double>::infinity());
// A simple polygon as convex pieces that tile it: the piece of least clearance (as
// signed_distance(segment, pieces)); empty pieces give +infinity.
ClearanceGradient clearance_gradient(const Segment& link, double radius, std::span<const Polygon> pieces);

}  // namespace heptaplan
