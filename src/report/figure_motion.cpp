// motion.svg: the paper's panel (a) of Figs. 5-7, at equal aspect and with a scale bar.
#include "core/model/geometry_queries.hpp"
#include "heptaplan/kinematics.hpp"
#include "report/figures.hpp"

#include "report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace heptaplan {
namespace {

using namespace plot;

constexpr int kInstants = 10, kTraceSamples = 241;
constexpr Rgb kObstacleFill = rgb(0xc9c9c9), kObstacleEdge = rgb(0x808080), kTrace = kOkabeIto[1];
constexpr Rgb kLight = rgb(0x9dbad6), kDark = rgb(0x0b3050);  // the arm at the start and at the goal
constexpr Rgb kKnotArm = kOkabeIto[3];                        // the arm where two pieces of a path meet
constexpr Rgb kBlocked = rgb(0xd7191c);  // a failed search's closest candidate at its deepest contact

Rgb mix(const Rgb& a, const Rgb& b, double u) {
  auto c = [u](std::uint8_t x, std::uint8_t y) { return static_cast<std::uint8_t>(std::lround(x + u * (y - x))); };
  return {c(a.r, b.r), c(a.g, b.g), c(a.b, b.b)};
}

// Joint positions at r (the path), or at the start (r < 0.5) / goal when there is no path.
std::vector<Vec2> pose(const Problem& s, const JointPath* path, double r) {
  if (!path) return joint_positions(s.robot, r < 0.5 ? s.start : s.goal);
  std::vector<double> q(static_cast<std::size_t>(s.robot.dof()));
  path->evaluate(r, 0, q);
  return joint_positions(s.robot, q);
}

void draw_arm(Group& g, const Axes& a, const Problem& s, const std::vector<Vec2>& p, const Rgb& color, double width,
              const std::string& role) {
  std::vector<Point> pts;
  for (const Vec2& v : p) pts.push_back(a.at(v.x(), v.y()));
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const double capsule = 2.0 * s.robot.links[k].radius * (a.x(1.0) - a.x(0.0));
    g.marks.push_back(line({pts[k], pts[k + 1]}, color, std::max(width, capsule), role, {}, static_cast<int>(k) + 1));
  }
  for (std::size_t k = 1; k + 1 < pts.size(); ++k)
    g.marks.push_back(DotMark{pts[k], width * 0.9, stroke(color, 1.0), Fill{rgb(0xffffff)}, "joint"});
}

// The deepest contact of a failed search's closest candidate, when there is one to draw.
const Contact* deepest(const Problem& s, const Result& r) {
  const auto& o = r.path.obstruction;
  if (!o || !o->closest || o->closest->dof() != s.robot.dof() || o->contacts.empty()) return nullptr;
  return &o->contacts.front();
}

// The point of link k (joint positions p) deepest in obstacle c, sampled along the link.
Vec2 contact_point(const Problem& s, const std::vector<Vec2>& p, const Contact& c) {
  const std::size_t k = static_cast<std::size_t>(c.link - 1);
  std::vector<Polygon> pieces;
  const Circle* circle = nullptr;
  for (std::size_t j = 0; j < (c.circle ? s.world.circles.size() : s.world.polygons.size()); ++j)
    if (s.world.listed(c.circle, j) == c.obstacle)
      c.circle ? void(circle = &s.world.circles[j]) : void(pieces = triangulate(s.world.polygons[j]));
  Vec2 best = 0.5 * (p[k] + p[k + 1]);
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 200 && (circle || !pieces.empty()); ++i) {
    const Vec2 v = p[k] + (i / 200.0) * (p[k + 1] - p[k]);
    const double d = circle ? signed_distance(Segment{v, v}, *circle) : signed_distance(Segment{v, v}, pieces);
    if (d < least) least = d, best = v;
  }
  return best;
}

// The closest candidate's arm at its deepest contact in red, a ring at the contact and the
// obstacle outlined.
Group obstruction_group(const Problem& s, const Result& r, const Axes& a, double px) {
  Group g{"motion-obstruction", "obstruction", "", {}};
  const Contact* c = deepest(s, r);
  if (!c) return g;
  const std::vector<Vec2> p = pose(s, &*r.path.obstruction->closest, c->r);
  for (std::size_t j = 0; j < (c->circle ? s.world.circles.size() : s.world.polygons.size()); ++j) {
    if (s.world.listed(c->circle, j) != c->obstacle) continue;
    if (c->circle) {
      const Circle& circle = s.world.circles[j];
      g.marks.push_back(DotMark{a.at(circle.center.x(), circle.center.y()), circle.radius * px, stroke(kBlocked, 2.0),
                                std::nullopt, "obstruction-obstacle"});
    } else {
      PathMark m;
      for (const Vec2& v : s.world.polygons[j].vertices) m.points.push_back(a.at(v.x(), v.y()));
      m.closed = true;
      m.stroke = stroke(kBlocked, 2.0);
      m.role = "obstruction-obstacle";
      g.marks.push_back(m);
    }
  }
  draw_arm(g, a, s, p, kBlocked, 2.5, "obstruction-arm");
  const Vec2 v = contact_point(s, p, *c);
  g.marks.push_back(DotMark{a.at(v.x(), v.y()), 6.0, stroke(kBlocked, 2.0), std::nullopt, "obstruction-contact"});
  return g;
}

// The title and the legend, wrapped to the plot's width; *bottom is the legend's last row.
Group header(const Problem& s, const Result& r, bool has_path, double left, double right, double* bottom) {
  Group head{"motion-legend", "legend", "", {}};
  const std::string outcome = r.trajectory                                 ? ""
                              : r.status == Status::no_collision_free_path ? ": no collision-free path found"
                              : has_path                                   ? ": a path, but no feasible duration"
                                                                           : std::string(": ") + to_string(r.status);
  TextMark title = text({left, 20}, "Motion: " + s.name + outcome, 14);
  title.bold = true;
  head.marks.push_back(title);
  std::vector<LegendEntry> entries;
  if (has_path) {
    char arm_label[64];
    if (r.trajectory)
      std::snprintf(arm_label, sizeof arm_label, "arm every %.2f s, light to dark",
                    r.trajectory->duration() / (kInstants - 1));
    else
      std::snprintf(arm_label, sizeof arm_label, "arm at %d instants", kInstants);
    entries.push_back({arm_label, kDark, {}, 3.0});
    entries.push_back({"end-effector path", kTrace, {}, 2.0});
    if (r.path.path->piecewise()) entries.push_back({"arm at a knot (pieces meet)", kKnotArm, {}, 2.0});
  } else {
    entries.push_back({"start and goal poses", kDark, {}, 3.0});
  }
  if (const Contact* c = deepest(s, r)) {
    char label[96];
    std::snprintf(label, sizeof label, "closest candidate at r = %.3f: link %d in obstacles[%d]", c->r, c->link,
                  c->obstacle);
    entries.push_back({label, kBlocked, {}, 2.5});
  }
  if (!s.world.empty()) entries.push_back({"obstacle", kObstacleFill, {}, 2.0, Key::square});
  *bottom = legend(head, left, 42, entries, right);
  return head;
}

}  // namespace

Figure motion_figure(const Problem& s, const Result& r) {
  const bool has_path = r.path.path && r.path.path->dof() == s.robot.dof();
  const JointPath* p = has_path ? &*r.path.path : nullptr;

  Box box = Box::empty();
  box.add(s.robot.base);
  for (int i = 0; i < kTraceSamples; ++i)
    for (const Vec2& v : pose(s, p, static_cast<double>(i) / (kTraceSamples - 1))) box.add(v);
  for (const Polygon& poly : s.world.polygons)
    for (const Vec2& v : poly.vertices) box.add(v);
  for (const Circle& c : s.world.circles) box.add(c.center, c.radius);
  if (const Contact* c = deepest(s, r))
    for (const Vec2& v : pose(s, &*r.path.obstruction->closest, c->r)) box.add(v);
  const double pad = 0.06 * std::max(box.width(), box.height());
  box.xlo -= pad, box.xhi += pad, box.ylo -= pad, box.yhi += pad;

  const double dx = box.width(), dy = box.height();
  const double px = std::min(600.0 / dx, 520.0 / dy);  // pixels per metre, the same on both axes
  const double left = 64, w = dx * px, h = dy * px;
  double legend_bottom = 0;
  Group head = header(s, r, has_path, left, left + w, &legend_bottom);
  const double top = legend_bottom + 16;
  Figure f;
  f.width = left + w + 24;
  f.height = top + h + 58;
  f.title = "Motion of " + s.name + " among its obstacles";
  Axes a = make_axes(left, top, w, h, box.xlo, box.xhi, box.ylo, box.yhi);
  const double step = nice_ticks(0, std::max(dx, dy), 6).step;  // one step on both axes
  a.xticks = nice_ticks(box.xlo, box.xhi, static_cast<int>(std::round(dx / step)));
  a.yticks = nice_ticks(box.ylo, box.yhi, static_cast<int>(std::round(dy / step)));
  a.xticks.step = a.yticks.step = step;
  a.xticks.values.clear(), a.yticks.values.clear();
  for (double k = std::ceil(box.xlo / step); k * step <= box.xhi; ++k) a.xticks.values.push_back(k * step);
  for (double k = std::ceil(box.ylo / step); k * step <= box.yhi; ++k) a.yticks.values.push_back(k * step);

  Group axes{"motion-axes", "axes", "", {}};
  draw_axes(axes, a);
  label_x(axes, a, "x (m)");
  label_y(axes, a, "y (m)");

  Group obstacles{"motion-obstacles", "obstacles", "", {}};
  for (const Polygon& poly : s.world.polygons) {
    PathMark m;
    for (const Vec2& v : poly.vertices) m.points.push_back(a.at(v.x(), v.y()));
    m.closed = true;
    m.fill = Fill{kObstacleFill};
    m.stroke = stroke(kObstacleEdge, 1.0);
    m.role = "obstacle";
    obstacles.marks.push_back(m);
  }
  for (const Circle& c : s.world.circles)
    obstacles.marks.push_back(DotMark{a.at(c.center.x(), c.center.y()), c.radius * px, stroke(kObstacleEdge, 1.0),
                                      Fill{kObstacleFill}, "obstacle"});

  Group arm{"motion-arm", "arm", "", {}};
  const int instants = has_path ? kInstants : 2;
  for (int i = 0; i < instants; ++i) {
    const double u = static_cast<double>(i) / (instants - 1);
    const bool end = i == 0 || i == instants - 1;
    draw_arm(arm, a, s, pose(s, p, u), mix(kLight, kDark, u), end ? 3.0 : 2.0, end ? "arm-end" : "arm");
  }
  if (p)
    for (double r_knot : p->knots()) draw_arm(arm, a, s, pose(s, p, r_knot), kKnotArm, 2.0, "arm-knot");
  const Point base = a.at(s.robot.base.x(), s.robot.base.y());
  arm.marks.push_back(PathMark{{{base.x - 7, base.y + 8}, {base.x + 7, base.y + 8}, {base.x, base.y}},
                               true,
                               stroke(kInk, 1.0),
                               Fill{kInk},
                               "base"});

  Group trace{"motion-trace", "trace", "", {}};
  std::vector<Point> tip;
  if (has_path)
    for (int i = 0; i < kTraceSamples; ++i) {
      const Vec2 v = pose(s, p, static_cast<double>(i) / (kTraceSamples - 1)).back();
      tip.push_back(a.at(v.x(), v.y()));
    }
  if (!tip.empty()) trace.marks.push_back(line(tip, kTrace, 1.8, "ee-trace"));
  for (const auto& [label, q] : {std::pair{"A", s.start}, std::pair{"B", s.goal}}) {
    const Vec2 v = joint_positions(s.robot, q).back();
    const Point c = a.at(v.x(), v.y());
    trace.marks.push_back(DotMark{c, 4.5, stroke(kInk, 1.5), Fill{rgb(0xffffff)}, "endpoint"});
    TextMark t = text({c.x + 8, c.y - 7}, label, 14, Anchor::start, kInk, "endpoint-label");
    t.bold = true;
    trace.marks.push_back(t);
  }

  // Scale bar under the plot's right end (inside it, it would hide what it covers).
  Group bar{"motion-scale-bar", "scale-bar", "", {}};
  const double length = nice_ticks(0, 0.22 * dx, 1).step, bx1 = a.right(), bx0 = bx1 - length * px,
               by = a.bottom() + 36;
  char metres[32];
  std::snprintf(metres, sizeof metres, "%g m", length);
  bar.marks.push_back(line({{bx0, by - 5}, {bx0, by}, {bx1, by}, {bx1, by - 5}}, kInk, 1.5, "scale"));
  bar.marks.push_back(text({bx0 - 6, by + 1}, metres, kSmall, Anchor::end, kInk, "scale-label"));

  f.groups = {std::move(axes), std::move(obstacles), std::move(arm), std::move(trace), std::move(bar), std::move(head)};
  if (deepest(s, r)) f.groups.insert(f.groups.begin() + 3, obstruction_group(s, r, a, px));
  return f;
}

}  // namespace heptaplan
