#include "core/path/travel_gradient.hpp"

#include <cmath>

namespace heptaplan {

TravelGradient travel_distance_gradient(const Coefficients& c, int intervals) {
  const int m = intervals + intervals % 2;
  const double h = 1.0 / m;
  TravelGradient out;
  auto add = [&](double r, double weight) {
    double d = 0.0;  // dtheta/dr by Horner, as travel_distance
    for (int i = 7; i >= 1; --i) d = d * r + i * c[static_cast<std::size_t>(i)];
    const double root = std::sqrt(1.0 + d * d);
    // s6 = r^6 - 3r^5 + 3r^4 - r^3 and s7 = r^7 - 6r^5 + 8r^4 - 3r^3 (joint_polynomial).
    const double r2 = r * r;
    const double s6 = r2 * (-3.0 + r * (12.0 + r * (-15.0 + 6.0 * r)));
    const double s7 = r2 * (-9.0 + r * (32.0 + r * (-30.0 + r * r * 7.0)));
    out.distance += weight * root;
    out.d_a6 += weight * d / root * s6;
    out.d_a7 += weight * d / root * s7;
  };
  // In travel_distance's order of summation, so that the distance is the same to the last bit.
  add(0.0, 1.0);
  add(1.0, 1.0);
  for (int i = 1; i < m; ++i) add(i * h, i % 2 ? 4.0 : 2.0);
  out.distance = out.distance * h / 3.0;  // as travel_distance rounds it
  out.d_a6 *= h / 3.0;
  out.d_a7 *= h / 3.0;
  return out;
}

}  // namespace heptaplan
