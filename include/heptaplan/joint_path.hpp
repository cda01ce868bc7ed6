// The joint path: per joint, a 7th-degree polynomial of normalised time r in [0, 1] (the
// paper's path), or a chain of such polynomials over consecutive intervals of r joined with
// continuous angle, velocity, acceleration and jerk (a piecewise path through via points).
// Either way the angles are fixed at both ends with zero velocity and acceleration there.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

namespace heptaplan {

using Coefficients = std::array<double, 8>;  // a0 .. a7, ascending powers

// theta(r) = start + (goal - start)(10 r^3 - 15 r^4 + 6 r^5) + r^3 (r - 1)^3 (a6 + a7 (r + 3)):
// the unique 7th-degree polynomial with these ends, zero end velocity and acceleration, and
// the given r^6 and r^7 coefficients.
Coefficients joint_polynomial(double start, double goal, double a6, double a7);

// One interval of r and its polynomials, in the piece's own parameter
// u = (r - begin) / (end - begin) in [0, 1]: a short piece is as well conditioned as a long one.
struct PathPiece {
  double begin = 0.0, end = 1.0;
  std::vector<Coefficients> joints;  // one row per joint, ascending powers of u
};

struct JointPath {
  // Tile [0, 1] in order. The paper's path is the one piece [0, 1] exactly, where u = r.
  std::vector<PathPiece> pieces;

  // The one-piece path with these rows (ascending powers of r).
  static JointPath single(std::vector<Coefficients> joints);
  // Genes are (a6_1, a7_1, a6_2, a7_2, ...), the paper's chromosome.
  static JointPath from_genes(std::span<const double> start, std::span<const double> goal,
                              std::span<const double> genes);

  bool piecewise() const { return pieces.size() > 1; }
  int dof() const { return pieces.empty() ? 0 : static_cast<int>(pieces.front().joints.size()); }
  // The one-piece path's rows (powers of r); for a path that is not piecewise (none when empty).
  // Not of a temporary, whose rows would be gone before the caller read them.
  const std::vector<Coefficients>& joints() const&;
  const std::vector<Coefficients>& joints() const&& = delete;
  // The piece that holds r: a knot belongs to the piece that begins there (r = 1 to the last).
  std::size_t piece_at(double r) const;
  // The knots between pieces, in order (none for one piece).
  std::vector<double> knots() const;

  // d-th derivative with respect to r (0 <= d <= 7) of joint k at r.
  double value(int joint, double r, int derivative = 0) const;
  // All joints at r; out.size() == dof().
  void evaluate(double r, int derivative, std::span<double> out) const;
  // Angles, velocities and accelerations (derivatives 0, 1, 2) of all joints at r in one pass:
  // the same values as evaluate() with each derivative.
  void evaluate(double r, std::span<double> angle, std::span<double> velocity, std::span<double> acceleration) const;
  // Exact largest |d-th derivative| of joint k over r in [0, 1] (0 <= d).
  double peak(int joint, int derivative) const;
  // peak(joint, d) for d = first, ..., last (none unless 0 <= first <= last): the same values,
  // found together (each derivative's roots once).
  std::vector<double> peaks(int joint, int first, int last) const;
  // Exact minimum and maximum of joint k's angle over r in [0, 1].
  std::pair<double, double> range(int joint) const;
};

// Why `path` is not a valid path of `joints` joints (formats.md, "Piecewise paths"): pieces
// that do not tile [0, 1] in order (a gap or overlap above 1e-12, zero length), a row count
// other than `joints`, a non-finite coefficient, or a knot where theta or one of its first three
// derivatives in r jumps by more than 1e-9 relative to max(1, the larger magnitude). Empty when
// it is valid. The boundary conditions at r = 0 and 1 are the caller's to check.
std::string path_defect(const JointPath& path, int joints);

// `path` (one path_defect accepts) with its tiling made exact: the first piece begins at 0, each
// next one where the one before ends, the last ends at 1. A one-piece path is then the paper's
// form, whose rows are polynomials of r itself (what piecewise() == false means everywhere).
JointPath with_exact_tiling(JointPath path);

}  // namespace heptaplan
