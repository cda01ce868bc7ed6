// Real polynomials of low degree on an interval: evaluation, derivatives, real roots and
// exact extrema. Coefficients are in ascending powers.
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace heptaplan::polynomial {

// p(x) by Horner's rule.
double evaluate(std::span<const double> coefficients, double x);

// Coefficients of the derivative (one fewer; a constant's derivative is {0}).
std::vector<double> derivative(std::span<const double> coefficients);

// The real roots of p in [lo, hi], ascending, each to machine precision. Roots of even
// multiplicity (touching zero without crossing) are found too. An identically zero
// polynomial has no isolated roots and returns none.
std::vector<double> real_roots(std::span<const double> coefficients, double lo, double hi);

// Exact minimum and maximum of p on [lo, hi]: the larger and smaller of the values at the
// ends and at the real roots of p'.
std::pair<double, double> extrema(std::span<const double> coefficients, double lo, double hi);

// extrema(p^(j), lo, hi) for j = first, ..., last (none unless 0 <= first <= last), p^(j) the
// j-th derivative by derivative(): the same values, with the roots of each derivative found
// once for all of them (the roots of p^(j+1) are found on the way to those of p^(j)).
std::vector<std::pair<double, double>> extrema_of_derivatives(std::span<const double> coefficients, int first, int last,
                                                              double lo, double hi);

}  // namespace heptaplan::polynomial
