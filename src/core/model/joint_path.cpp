#include "heptaplan/joint_path.hpp"

#include "core/math/polynomial.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace heptaplan {
namespace {

// kFalling[d][i] = i! / (i - d)!, the factor the d-th derivative puts on the x^i term.
constexpr auto kFalling = [] {
  std::array<std::array<double, 8>, 8> f{};
  for (int d = 0; d < 8; ++d)
    for (int i = d; i < 8; ++i) {
      f[d][i] = 1.0;
      for (int j = 0; j < d; ++j) f[d][i] *= i - j;
    }
  return f;
}();

// The d-th derivative of c at x, by Horner.
double horner(const Coefficients& c, double x, int d) {
  assert(d >= 0 && d <= 7);
  double y = 0.0;
  if (d == 0) {  // the factors are 1: the same bits without the products
    for (std::size_t i = 8; i-- > 0;) y = y * x + c[i];
    return y;
  }
  const auto& factor = kFalling[static_cast<std::size_t>(d)];
  for (int i = 7; i >= d; --i) y = y * x + factor[static_cast<std::size_t>(i)] * c[static_cast<std::size_t>(i)];
  return y;
}

// d/dr = d/du / length: the factor a d-th derivative in u takes.
double chain(const PathPiece& p, int d) { return std::pow(p.end - p.begin, -d); }

}  // namespace

Coefficients joint_polynomial(double start, double goal, double a6, double a7) {
  const double span = goal - start;
  // The quintic 10r^3 - 15r^4 + 6r^5 meets all six end conditions; r^3 (r-1)^3 and
  // r^3 (r-1)^3 (r+3) vanish to second order at both ends and carry r^6 and r^7.
  return {start,
          0.0,
          0.0,
          10.0 * span - a6 - 3.0 * a7,
          -15.0 * span + 3.0 * a6 + 8.0 * a7,
          6.0 * span - 3.0 * a6 - 6.0 * a7,
          a6,
          a7};
}

JointPath JointPath::single(std::vector<Coefficients> joints) {
  JointPath path;
  path.pieces.push_back({0.0, 1.0, std::move(joints)});
  return path;
}

JointPath JointPath::from_genes(std::span<const double> start, std::span<const double> goal,
                                std::span<const double> genes) {
  if (start.size() != goal.size() || genes.size() != 2 * start.size())
    throw std::invalid_argument("JointPath::from_genes: sizes do not match");
  std::vector<Coefficients> joints;
  joints.reserve(start.size());
  for (std::size_t k = 0; k < start.size(); ++k)
    joints.push_back(joint_polynomial(start[k], goal[k], genes[2 * k], genes[2 * k + 1]));
  return single(std::move(joints));
}

const std::vector<Coefficients>& JointPath::joints() const& {
  static const std::vector<Coefficients> none;
  assert(!piecewise());
  return pieces.empty() ? none : pieces.front().joints;
}

std::size_t JointPath::piece_at(double r) const {
  // The first piece whose end lies beyond r; the last one for r >= its end.
  const auto it =
      std::upper_bound(pieces.begin(), pieces.end() - 1, r, [](double x, const PathPiece& p) { return x < p.end; });
  return static_cast<std::size_t>(it - pieces.begin());
}

std::vector<double> JointPath::knots() const {
  std::vector<double> out;
  for (std::size_t p = 1; p < pieces.size(); ++p) out.push_back(pieces[p].begin);
  return out;
}

double JointPath::value(int joint, double r, int d) const {
  const auto k = static_cast<std::size_t>(joint);
  if (!piecewise()) return horner(pieces[0].joints[k], r, d);  // u = r
  const PathPiece& p = pieces[piece_at(r)];
  const double u = (r - p.begin) / (p.end - p.begin);
  return horner(p.joints[k], u, d) * chain(p, d);
}

void JointPath::evaluate(double r, int d, std::span<double> out) const {
  // value() for every joint, the piece and its chain factor found once.
  if (!piecewise()) {
    for (std::size_t k = 0; k < pieces[0].joints.size(); ++k) out[k] = horner(pieces[0].joints[k], r, d);
    return;
  }
  const PathPiece& p = pieces[piece_at(r)];
  const double u = (r - p.begin) / (p.end - p.begin), factor = chain(p, d);
  for (std::size_t k = 0; k < p.joints.size(); ++k) out[k] = horner(p.joints[k], u, d) * factor;
}

void JointPath::evaluate(double r, std::span<double> angle, std::span<double> velocity,
                         std::span<double> acceleration) const {
  // horner() for d = 0, 1, 2 in one loop over the coefficients, each with its own operations in
  // their order, and value()'s chain factors: the same bits as three calls of evaluate().
  const bool one = !piecewise();
  const PathPiece& p = one ? pieces[0] : pieces[piece_at(r)];
  const double u = one ? r : (r - p.begin) / (p.end - p.begin);
  for (std::size_t k = 0; k < p.joints.size(); ++k) {
    const Coefficients& c = p.joints[k];
    double y0 = 0.0, y1 = 0.0, y2 = 0.0;
    for (std::size_t i = 8; i-- > 2;) {
      y0 = y0 * u + kFalling[0][i] * c[i];
      y1 = y1 * u + kFalling[1][i] * c[i];
      y2 = y2 * u + kFalling[2][i] * c[i];
    }
    y0 = y0 * u + kFalling[0][1] * c[1];
    y1 = y1 * u + kFalling[1][1] * c[1];
    y0 = y0 * u + kFalling[0][0] * c[0];
    angle[k] = y0;  // chain(p, 0) is 1
    velocity[k] = one ? y1 : y1 * chain(p, 1);
    acceleration[k] = one ? y2 : y2 * chain(p, 2);
  }
}

double JointPath::peak(int joint, int d) const { return peaks(joint, d, d).front(); }

std::vector<double> JointPath::peaks(int joint, int first, int last) const {
  if (first < 0 || last < first) return {};
  std::vector<double> best(static_cast<std::size_t>(last - first + 1), 0.0);
  for (const PathPiece& p : pieces) {
    const Coefficients& c = p.joints[static_cast<std::size_t>(joint)];
    // A straight piece (each motion the waypoint search checks is one): its slope is c[1] and
    // every higher derivative 0 for all u, as the cascade finds them, without its allocations.
    if (first >= 1 && std::all_of(c.begin() + 2, c.end(), [](double x) { return x == 0.0; })) {
      if (first == 1) best[0] = std::max(best[0], std::abs(c[1]) * chain(p, 1));
      continue;
    }
    const auto extrema =
        polynomial::extrema_of_derivatives(std::vector<double>(c.begin(), c.end()), first, last, 0.0, 1.0);
    for (std::size_t i = 0; i < best.size(); ++i) {
      const auto [lo, hi] = extrema[i];
      // chain() is 1 exactly for [0, 1]
      best[i] = std::max(best[i], std::max(std::abs(lo), std::abs(hi)) * chain(p, first + static_cast<int>(i)));
    }
  }
  return best;
}

std::pair<double, double> JointPath::range(int joint) const {
  std::pair<double, double> out{INFINITY, -INFINITY};
  for (const PathPiece& p : pieces) {
    const Coefficients& c = p.joints[static_cast<std::size_t>(joint)];
    const auto [lo, hi] = polynomial::extrema(std::vector<double>(c.begin(), c.end()), 0.0, 1.0);
    out = {std::min(out.first, lo), std::max(out.second, hi)};
  }
  return out;
}

JointPath with_exact_tiling(JointPath path) {
  if (path.pieces.empty()) return path;
  path.pieces.front().begin = 0.0;
  for (std::size_t p = 1; p < path.pieces.size(); ++p) path.pieces[p].begin = path.pieces[p - 1].end;
  path.pieces.back().end = 1.0;
  return path;
}

std::string path_defect(const JointPath& path, int joints) {
  std::ostringstream why;
  if (path.pieces.empty()) return "the path has no pieces";
  for (std::size_t p = 0; p < path.pieces.size(); ++p) {
    const PathPiece& piece = path.pieces[p];
    const double expected_begin = p == 0 ? 0.0 : path.pieces[p - 1].end;
    if (!std::isfinite(piece.begin) || !std::isfinite(piece.end))
      why << "piece " << p << "'s interval is not finite";
    else if (std::abs(piece.begin - expected_begin) > 1e-12)
      why << "piece " << p << " begins at r = " << piece.begin << ", not where the path so far ends (" << expected_begin
          << ")";
    else if (!(piece.end > piece.begin))
      why << "piece " << p << " has no length";
    else if (p + 1 == path.pieces.size() && std::abs(piece.end - 1.0) > 1e-12)
      why << "the last piece ends at r = " << piece.end << ", not 1";
    else if (static_cast<int>(piece.joints.size()) != joints)
      why << "piece " << p << " has " << piece.joints.size() << " rows for " << joints << " joints";
    else
      for (const Coefficients& c : piece.joints)
        for (double a : c)
          if (!std::isfinite(a)) why << "piece " << p << " has a non-finite coefficient";
    if (!why.str().empty()) return why.str();
  }
  for (std::size_t p = 1; p < path.pieces.size(); ++p) {
    const PathPiece &a = path.pieces[p - 1], &b = path.pieces[p];
    for (int k = 0; k < joints; ++k)
      for (int d = 0; d <= 3; ++d) {
        const double left = horner(a.joints[static_cast<std::size_t>(k)], 1.0, d) * chain(a, d);
        const double right = horner(b.joints[static_cast<std::size_t>(k)], 0.0, d) * chain(b, d);
        if (std::abs(left - right) > 1e-9 * std::max({1.0, std::abs(left), std::abs(right)})) {
          why << "at the knot r = " << b.begin << ", joint " << k + 1 << "'s " << (d == 0 ? "angle" : "derivative ")
              << (d == 0 ? "" : std::to_string(d)) << " jumps from " << left << " to " << right;
          return why.str();
        }
      }
  }
  return {};
}

}  // namespace heptaplan
