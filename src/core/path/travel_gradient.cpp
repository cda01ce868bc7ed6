#include "core/path/travel_gradient.hpp"

#include <cmath>
#include <vector>

namespace heptaplan {
namespace {

// Simpson's nodes of [0, 1] in travel_distance's order of summation (0, 1, then h, ..., (m-1)h),
// with their weights and the slopes of the shapes there, which do not depend on the coefficients.
struct SimpsonNodes {
  int intervals = -1;
  std::vector<double> r, weight, slope6, slope7;  // slope6 = s6'(r), slope7 = s7'(r)
};

const SimpsonNodes& nodes(int m) {
  thread_local SimpsonNodes t;
  if (t.intervals == m) return t;
  t = SimpsonNodes{m, {}, {}, {}, {}};
  const double h = 1.0 / m;
  auto add = [&](double r, double weight) {
    // The derivatives of s6 = r^6 - 3r^5 + 3r^4 - r^3 and s7 = r^7 - 6r^5 + 8r^4 - 3r^3
    // (joint_polynomial).
    const double r2 = r * r;
    t.r.push_back(r), t.weight.push_back(weight);
    t.slope6.push_back(r2 * (-3.0 + r * (12.0 + r * (-15.0 + 6.0 * r))));
    t.slope7.push_back(r2 * (-9.0 + r * (32.0 + r * (-30.0 + r * r * 7.0))));
  };
  add(0.0, 1.0);
  add(1.0, 1.0);
  for (int i = 1; i < m; ++i) add(i * h, i % 2 ? 4.0 : 2.0);
  return t;
}

}  // namespace

TravelGradient travel_distance_gradient(const Coefficients& c, int intervals) {
  const int m = intervals + intervals % 2;
  const double h = 1.0 / m;
  const SimpsonNodes& t = nodes(m);
  const std::size_t n = t.r.size();
  // The integrand and its slope factor at every node first, in a loop the compiler vectorises
  // (this file is built without errno for sqrt), then the sums in travel_distance's order, so
  // that the distance is the same to the last bit.
  thread_local std::vector<double> root, slope;
  root.resize(n), slope.resize(n);
  const double b1 = c[1], b2 = 2 * c[2], b3 = 3 * c[3], b4 = 4 * c[4], b5 = 5 * c[5], b6 = 6 * c[6], b7 = 7 * c[7];
  for (std::size_t j = 0; j < n; ++j) {
    const double r = t.r[j];
    const double d = ((((((b7 * r + b6) * r + b5) * r + b4) * r + b3) * r + b2) * r + b1);  // dtheta/dr
    root[j] = std::sqrt(1.0 + d * d);
    slope[j] = t.weight[j] * d / root[j];
  }
  TravelGradient out;
  for (std::size_t j = 0; j < n; ++j) {
    out.distance += t.weight[j] * root[j];
    out.d_a6 += slope[j] * t.slope6[j];
    out.d_a7 += slope[j] * t.slope7[j];
  }
  out.distance = out.distance * h / 3.0;  // as travel_distance rounds it
  out.d_a6 *= h / 3.0;
  out.d_a7 *= h / 3.0;
  return out;
}

}  // namespace heptaplan
