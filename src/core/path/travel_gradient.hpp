// Eq. 9's joint travelling distance with its exact gradient with respect to the joint's two free
// coefficients (a6, a7): the integrand sqrt(1 + theta'^2) has derivative
// theta' / sqrt(1 + theta'^2) * dtheta'/da, with dtheta'/da6 = s6'(r) and dtheta'/da7 = s7'(r)
// (chromosome.hpp's shapes), under the same composite Simpson's rule as travel_distance.
#pragma once

#include "heptaplan/joint_path.hpp"

namespace heptaplan {

struct TravelGradient {
  double distance = 0.0;          // travel_distance(c, intervals), to the last bit
  double d_a6 = 0.0, d_a7 = 0.0;  // its partial derivatives
};

TravelGradient travel_distance_gradient(const Coefficients& joint, int intervals);

}  // namespace heptaplan
