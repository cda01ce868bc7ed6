#include "core/model/world_index.hpp"

#include "core/model/arm_probes.hpp"
#include "core/model/arm_reach.hpp"

// Boost.Geometry's R-tree still includes a header Boost has deprecated; nothing to act on here.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <mutex>
#include <utility>
#include <vector>

namespace heptaplan {

using namespace probes;

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using TreePoint = bg::model::point<double, 2, bg::cs::cartesian>;
using TreeBox = bg::model::box<TreePoint>;
using Entry = std::pair<TreeBox, std::size_t>;  // an obstacle's box; circles first, then polygons

using RTree = bgi::rtree<Entry, bgi::rstar<16>>;

struct WorldIndex::Tree {
  RTree rtree;  // every obstacle, or those in reach when the index has one
  std::vector<Box> polygon_boxes;
  std::size_t circles = 0;
  // The obstacles out of reach of `centre`: no point of their boxes is nearer to it than
  // far_floor, so a query box nearer throughout cannot meet one. Their tree is built on first need.
  // Their boxes are not kept: a plan that never needs them (the usual case) then allocates
  // nothing for them (10,000 far circles' boxes were 400 KB a plan).
  Vec2 centre = Vec2::Zero();
  double reach = inf, far_floor = inf;
  std::size_t far_count = 0;
  const World* world = nullptr;
  mutable std::once_flag far_built;
  mutable RTree far_rtree;

  bool has_far() const { return far_count > 0; }
  const RTree& far() const;
};

namespace {

// From this many far obstacles on, a nearest query searches the far tree by its nearest boxes
// rather than by a box grown by the best distance, which takes in most of a far ring: 10,000
// far circles 131 -> 54 ms a plan, 1,000 7.9 -> 6.3 ms, but 100 1.4 -> 2.3 ms (docs/scaling.md).
constexpr std::size_t kFarByNearest = 500;

TreeBox tree_box(const Box& b) { return {{b.xlo, b.ylo}, {b.xhi, b.yhi}}; }

// Boxes and distances are rounded; anything within this of a cut-off is looked at.
double rounding_margin(const Box& b, double reach) {
  const double scale = std::max({std::abs(b.xlo), std::abs(b.xhi), std::abs(b.ylo), std::abs(b.yhi), reach});
  return 1e-9 * (1.0 + scale);
}

// The distances from c to the nearest and the farthest point of b, less and more a margin for
// rounding: a lower and an upper bound. By sqrt, not std::hypot: no overflow at a scene's
// scale, within the margin of it, and with 10,000 far circles a plan took 0.23 ms more by hypot.
double distance_from(const Vec2& c, const Box& b) {
  const double dx = std::max({b.xlo - c.x(), 0.0, c.x() - b.xhi}), dy = std::max({b.ylo - c.y(), 0.0, c.y() - b.yhi});
  return std::sqrt(dx * dx + dy * dy) - rounding_margin(b, c.lpNorm<Eigen::Infinity>());
}
double farthest_from(const Vec2& c, const Box& b) {
  const double dx = std::max(std::abs(b.xlo - c.x()), std::abs(b.xhi - c.x()));
  const double dy = std::max(std::abs(b.ylo - c.y()), std::abs(b.yhi - c.y()));
  return std::sqrt(dx * dx + dy * dy) + rounding_margin(b, c.lpNorm<Eigen::Infinity>());
}

// f(box, id) for every obstacle: circles first, then polygons, id their index in that order.
template <class F>
void for_each_box(const World& world, F&& f) {
  std::size_t id = 0;
  for (const Circle& c : world.circles) {
    const double r = c.radius;
    f(Box{c.center.x() - r, c.center.x() + r, c.center.y() - r, c.center.y() + r}, id++);
  }
  for (const Polygon& p : world.polygons) f(probes::bounds_of(p), id++);
}

// Every obstacle's box into one tree; with a reach, those beyond it left for the far tree.
std::shared_ptr<const WorldIndex::Tree> build(const World& world, const Vec2& centre, double reach) {
  auto tree = std::make_shared<WorldIndex::Tree>();
  tree->centre = centre;
  tree->reach = reach;
  tree->world = &world;
  std::vector<Entry> entries;
  for_each_box(world, [&](const Box& b, std::size_t id) {
    if (id >= world.circles.size()) tree->polygon_boxes.push_back(b);
    const double from = distance_from(centre, b);
    if (from > reach) {
      ++tree->far_count;
      tree->far_floor = std::min(tree->far_floor, from);
    } else {
      entries.emplace_back(tree_box(b), id);
    }
  });
  tree->circles = world.circles.size();
  tree->rtree = RTree(entries);  // bulk-loaded (packed)
  return tree;
}

}  // namespace

// The obstacles build() left out, in the same order: the same entries as if it had kept them.
const RTree& WorldIndex::Tree::far() const {
  std::call_once(far_built, [this] {
    std::vector<Entry> entries;
    entries.reserve(far_count);
    for_each_box(*world, [&](const Box& b, std::size_t id) {
      if (distance_from(centre, b) > reach) entries.emplace_back(tree_box(b), id);
    });
    far_rtree = RTree(entries);
  });
  return far_rtree;
}

namespace {

// The far tree is looked at only where box b may meet one of its boxes.
bool may_reach_far(const WorldIndex::Tree& tree, const Box& b) {
  return tree.has_far() && farthest_from(tree.centre, b) >= tree.far_floor;
}

// Calls visit on every entry whose box intersects b, in either tree.
template <class Visit>
void query_intersecting(const WorldIndex::Tree& tree, const Box& b, Visit visit) {
  tree.rtree.query(bgi::intersects(tree_box(b)), visit);
  if (may_reach_far(tree, b)) tree.far().query(bgi::intersects(tree_box(b)), visit);
}

// The obstacles whose boxes come within links[k]'s radius + extra of some link's box, as
// ascending circle and polygon indices (the order the full scan visits them in).
struct Near {
  std::vector<std::size_t> circles, polygons;
};

const Near& near_arm(const WorldIndex::Tree& tree, const Robot& robot, std::span<const Probe> links, double extra) {
  thread_local Near near;  // reused: the searches' inner loop must not allocate
  near.circles.clear();
  near.polygons.clear();
  auto keep = [&](const Entry& e) {
    if (e.second < tree.circles)
      near.circles.push_back(e.second);
    else
      near.polygons.push_back(e.second - tree.circles);
  };
  for (std::size_t k = 0; k < links.size(); ++k) {
    const Box& b = links[k].box;
    const double reach = robot.links[k].radius + extra;
    const double grow = reach + rounding_margin(b, reach);
    query_intersecting(tree, {b.xlo - grow, b.xhi + grow, b.ylo - grow, b.yhi + grow},
                       boost::make_function_output_iterator(keep));
  }
  for (auto* ids : {&near.circles, &near.polygons}) {
    std::sort(ids->begin(), ids->end());
    ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  }
  return near;
}

// The obstacle nearest to each probe slot the last time (per thread): the next query starts its
// search there. Only the cost depends on it; the result is the exact minimum whatever it holds.
std::size_t& nearest_hint(std::size_t slot) {
  thread_local std::vector<std::size_t> hints;
  if (slot >= hints.size()) hints.resize(slot + 1, 0);
  return hints[slot];
}

// min over the obstacles of the distance to the probe (the circles' only, without polygons).
// Any obstacle's distance is an upper bound, and only boxes within it can hold a nearer one:
// the bound comes from the obstacle nearest to the same slot last time (a query of a box
// grown by it costs far less than the tree's nearest-box search), or, where that one is not of
// the kind wanted, from the obstacle with the nearest box.
// Nothing farther than `cap` is looked for: the result is then min(distance, cap).
double nearest(const WorldIndex::Tree& tree, const World& world, const Probe& l, bool polygons, std::size_t slot,
               double cap = inf) {
  double best = cap;
  std::size_t& hint = nearest_hint(2 * slot + (polygons ? 0 : 1));
  auto look = [&](std::size_t id) {
    const double before = best;
    if (id < tree.circles)
      best = std::min(best, distance(l.s, world.circles[id]));
    else if (polygons)
      best = polygon_distance(l, world.polygons[id - tree.circles], tree.polygon_boxes[id - tree.circles], best);
    if (best < before) hint = id;
  };
  auto visit = boost::make_function_output_iterator([&](const Entry& e) { look(e.second); });
  const std::size_t obstacles = tree.circles + tree.polygon_boxes.size();
  if (hint < obstacles && (polygons || hint < tree.circles)) look(hint);
  auto wanted = [&](const Entry& e) { return polygons || e.second < tree.circles; };
  if (best == inf) {
    tree.rtree.query(bgi::nearest(tree_box(l.box), 1) && bgi::satisfies(wanted), visit);
    if (best == inf && tree.has_far())
      tree.far().query(bgi::nearest(tree_box(l.box), 1) && bgi::satisfies(wanted), visit);
  }
  if (best == inf) return best;  // no obstacle of the kind wanted
  const double grow = best + rounding_margin(l.box, best);
  const Box& b = l.box;
  const Box grown{b.xlo - grow, b.xhi + grow, b.ylo - grow, b.yhi + grow};
  tree.rtree.query(bgi::intersects(tree_box(grown)), visit);
  if (!may_reach_far(tree, grown)) return best;
  const RTree& far = tree.far();
  if (tree.far_count < kFarByNearest) {
    far.query(bgi::intersects(tree_box(grown)), visit);
    return best;
  }
  // The far tree k nearest boxes at a time, k doubling, until the farthest of them lies beyond the
  // best found: where nothing is in reach, the grown box would take in most of that tree. (Boost
  // 1.74's incremental nearest iterator, unbounded, walks it depth first and sorts all it has seen
  // at each leaf: far slower than the grown box.)
  for (std::size_t k = 8;; k *= 2) {
    std::size_t found = 0;
    double farthest = 0.0;
    far.query(bgi::nearest(tree_box(b), static_cast<unsigned>(k)) && bgi::satisfies(wanted),
              boost::make_function_output_iterator([&](const Entry& e) {
                ++found;
                farthest = std::max(farthest, bg::distance(tree_box(b), e.first));
                look(e.second);
              }));
    if (found < k || farthest - rounding_margin(b, best) > best) return best;
  }
}

}  // namespace

WorldIndex::WorldIndex(const World& world, std::size_t min_indexed)
    : WorldIndex(world, Vec2::Zero(), inf, min_indexed) {}

WorldIndex::WorldIndex(const World& world, const Robot& robot, std::size_t min_indexed)
    : WorldIndex(world, robot.base, 2 * arm_reach(robot), min_indexed) {}

WorldIndex::WorldIndex(const World& world, const Vec2& centre, double far_beyond, std::size_t min_indexed)
    : world_(&world) {
  if (world.circles.size() + world.polygons.size() >= min_indexed && !world.empty())
    tree_ = build(world, centre, far_beyond);
}

double distance_to_world(const Segment& segment, const WorldIndex& index) {
  if (!index.indexed()) return distance_to_world(segment, index.world());
  return nearest(index.tree(), index.world(), probe(segment), true, 0);
}

void link_clearances(const Robot& robot, const WorldIndex& index, std::span<const double> theta,
                     std::span<double> out) {
  link_clearances(robot, index, theta, out, {});
}

void link_clearances(const Robot& robot, const WorldIndex& index, std::span<const double> theta, std::span<double> out,
                     std::span<const double> caps) {
  if (!index.indexed()) return link_clearances(robot, index.world(), theta, out, caps);
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const double r = robot.links[k].radius;
    out[k] = nearest(index.tree(), index.world(), probes[k], true, k, caps.empty() ? inf : caps[k] + r) - r;
  }
}

double arm_clearance(const Robot& robot, const WorldIndex& index, std::span<const double> theta) {
  if (!index.indexed()) return arm_clearance(robot, index.world(), theta);
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  // min over circles and links of distance - radius = min over links of (nearest circle - radius).
  double clearance = inf;
  for (std::size_t k = 0; k < probes.size(); ++k)
    clearance = std::min(clearance, nearest(index.tree(), index.world(), probes[k], false, k) - robot.links[k].radius);
  // The polygons' part rounds through (clearance + radius) - radius for every polygon, near or
  // not: kept as the full scan, with the boxes made once.
  const auto& boxes = index.tree().polygon_boxes;
  return polygon_clearance(robot, index.world(), probes, clearance, [&](std::size_t i) { return boxes[i]; });
}

bool arm_collides(const Robot& robot, const WorldIndex& index, std::span<const double> theta) {
  if (!index.indexed()) return arm_collides(robot, index.world(), theta);
  const auto links = Links(robot, theta);
  const Near& near = near_arm(index.tree(), robot, links.probes(), 0.0);
  const auto& boxes = index.tree().polygon_boxes;
  return collides_with(robot, index.world(), links.probes(), near.circles, near.polygons,
                       [&](std::size_t i) { return boxes[i]; });
}

ArmDeficit arm_deficit(const Robot& robot, const WorldIndex& index, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin) {
  if (!index.indexed()) return arm_deficit(robot, index.world(), pieces, theta, margin);
  const auto links = Links(robot, theta);
  const Near& near = near_arm(index.tree(), robot, links.probes(), margin);
  const auto& boxes = index.tree().polygon_boxes;
  return deficit_of(robot, index.world(), pieces, links.probes(), margin, near.circles, near.polygons,
                    [&](std::size_t i) { return boxes[i]; });
}

}  // namespace heptaplan
