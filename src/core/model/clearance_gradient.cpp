#include "core/model/clearance_gradient.hpp"

#include "core/model/geometry_queries.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace heptaplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The point of s nearest to p, as its parameter t in [0, 1] and the point itself.
struct Nearest {
  double t = 0.0;
  Vec2 point;
};

Nearest nearest_on(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return {t, s.a + t * d};
}

// A unit normal of the link: the direction a contact at a point of it has when the obstacle's
// point lies on the link itself (any unit vector is a subgradient there).
Vec2 link_normal(const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len = d.norm();
  return len > 0 ? Vec2(-d.y(), d.x()) / len : Vec2(1.0, 0.0);
}

// The clearance of the link point at parameter t moving along unit normal n.
ClearanceGradient at_point(double clearance, double t, const Vec2& n) { return {clearance, (1 - t) * n, t * n}; }

// Separated from p's nearest point q of the obstacle: distance |p - q| along n = (p - q) / |p - q|.
// Candidates are compared by their squares, which decide as the distances do except within a
// relative 1e-9 of a tie, where the distances themselves decide: the first of equal distances
// stays. Only the winner's distance and normal are computed.
struct Contact {
  double distance2 = kInf;
  double t = 0.0;  // the link's parameter of p
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
};

void consider(Contact& best, double t, const Vec2& from, const Vec2& to) {
  const double d2 = (to - from).squaredNorm();
  if (!(d2 < best.distance2)) return;  // no nearer: sqrt is monotonic
  if (!(d2 < best.distance2 * (1 - 1e-9)) && !(std::sqrt(d2) < std::sqrt(best.distance2))) return;
  best = {d2, t, from, to};
}

ClearanceGradient at_contact(const Contact& best, double radius, const Segment& link) {
  const double distance = std::sqrt(best.distance2);  // (to - from).norm(), to the bit
  return at_point(distance - radius, best.t, distance > 0 ? Vec2((best.to - best.from) / distance) : link_normal(link));
}

// One edge line of a convex piece along the link: value + t * slope, with its outward normal.
struct Line {
  double value = 0.0, slope = 0.0;
  Vec2 normal = Vec2::Zero();
  double at(double t) const { return value + t * slope; }
};

// Inside the piece. The minimum over t of max_e line_e(t) lies at an end or where two lines
// cross. At a crossing t* of lines i and j (slopes m_i > 0 > m_j, say) the value is
// v = (c_j m_i - c_i m_j) / (m_i - m_j), smooth in the lines' data; differentiating gives
// dv = w_i d(line_i)(t*) + w_j d(line_j)(t*) with w_i = -m_j / (m_i - m_j), w_j = m_i / (m_i - m_j),
// which are >= 0 and sum to 1. Each line's value at a fixed t is n_e . ((1 - t) a + t b) - c_e,
// so the gradient is that of the link point at t* along w_i n_i + w_j n_j.
// Returns that minimum (> 0 when the link is outside the piece) with its gradient.
ClearanceGradient inside(std::span<const Line> lines) {
  auto max_at = [&](double t) {
    double m = -kInf;
    for (const Line& l : lines) m = std::max(m, l.at(t));
    return m;
  };
  double best_t = 0.0, best = max_at(0.0);
  if (const double v = max_at(1.0); v < best) best = v, best_t = 1.0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const double ds = lines[i].slope - lines[j].slope;
      if (ds == 0) continue;
      const double t = (lines[j].value - lines[i].value) / ds;
      if (!(t > 0 && t < 1)) continue;
      if (const double v = max_at(t); v < best) best = v, best_t = t;
    }
  // The lines active at best_t (ties within rounding); at an interior minimum one falls and one
  // rises, and the steepest of each side make the valley.
  const double scale = 1e-12 * (1.0 + std::abs(best));
  const Line *falling = nullptr, *rising = nullptr;
  for (const Line& l : lines) {
    if (std::abs(l.at(best_t) - best) > scale) continue;
    if (l.slope < 0 && (!falling || l.slope < falling->slope)) falling = &l;
    if (l.slope > 0 && (!rising || l.slope > rising->slope)) rising = &l;
  }
  if (best_t > 0 && best_t < 1 && falling && rising) {
    const double wf = rising->slope / (rising->slope - falling->slope), wr = 1.0 - wf;
    return at_point(best, best_t, wf * falling->normal + wr * rising->normal);
  }
  // An end, or a flat stretch of one line: the active line's normal (a subgradient at ties).
  const Line* active = &lines[0];
  for (const Line& l : lines)
    if (l.at(best_t) > active->at(best_t)) active = &l;
  return at_point(best, best_t, active->normal);
}

}  // namespace

ClearanceGradient clearance_gradient(const Segment& link, double radius, const Circle& circle) {
  const Nearest p = nearest_on(link, circle.center);
  const Vec2 v = p.point - circle.center;
  const double d = v.norm();
  return at_point(d - circle.radius - radius, p.t, d > 0 ? Vec2(v / d) : link_normal(link));
}

PreparedConvex::PreparedConvex(Polygon convex) : polygon(std::move(convex)) {
  const auto& v = polygon.vertices;
  const double turn = signed_area(polygon) > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    const double length = e.norm();
    outward.push_back(length == 0 ? Vec2::Zero() : Vec2(turn * Vec2(e.y(), -e.x()) / length));
  }
}

ClearanceGradient clearance_gradient_convex(const Segment& link, double radius, const Polygon& convex, double cutoff) {
  return clearance_gradient_convex(link, radius, PreparedConvex(convex), cutoff);
}

ClearanceGradient clearance_gradient_convex(const Segment& link, double radius, const PreparedConvex& convex,
                                            double cutoff) {
  const auto& v = convex.polygon.vertices;
  constexpr std::size_t kStack = 16;  // on the stack for small pieces: this is the search's inner loop
  std::array<Line, kStack> small;
  std::vector<Line> large(v.size() > kStack ? v.size() : 0);
  Line* lines = v.size() > kStack ? large.data() : small.data();
  std::size_t count = 0;
  // How far both ends are beyond one edge's line, the most for any edge: > 0, outside the piece.
  double apart = -kInf;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& outward = convex.outward[i];
    if (outward.x() == 0 && outward.y() == 0) continue;
    const Line& line = lines[count++] = {outward.dot(link.a - v[i]), outward.dot(link.b - link.a), outward};
    apart = std::max(apart, std::min(line.at(0.0), line.at(1.0)));
  }
  if (count == 0 || apart - radius >= cutoff) return {kInf, Vec2::Zero(), Vec2::Zero()};
  // Some point of the link lies in the piece iff min over t of max_e line_e(t) <= 0, which that
  // one line keeps above zero: the O(n^3) search for the minimum is needed only without one.
  if (!(apart > 0)) {
    ClearanceGradient in = inside(std::span<const Line>(lines, count));
    if (in.clearance <= 0) {
      in.clearance -= radius;
      return in;
    }
  }
  // Apart: the closest pair has a vertex of the piece or an end of the link.
  Contact best;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Nearest p = nearest_on(link, v[i]);
    consider(best, p.t, v[i], p.point);
    const Segment edge{v[i], v[(i + 1) % n]};
    for (const double t : {0.0, 1.0}) {
      const Vec2& end = t == 0.0 ? link.a : link.b;
      consider(best, t, nearest_on(edge, end).point, end);
    }
  }
  return at_contact(best, radius, link);
}

ClearanceGradient clearance_gradient(const Segment& link, double radius, std::span<const Polygon> pieces) {
  ClearanceGradient best{kInf, Vec2::Zero(), Vec2::Zero()};
  for (const Polygon& piece : pieces) {
    const ClearanceGradient g = clearance_gradient_convex(link, radius, piece);
    if (g.clearance < best.clearance) best = g;
  }
  return best;
}

}  // namespace heptaplan
