#include "core/math/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace heptaplan::polynomial {
namespace {

// Drops trailing exact zeros so the degree is the true one.
std::vector<double> trimmed(std::span<const double> c) {
  std::size_t n = c.size();
  while (n > 1 && c[n - 1] == 0.0) --n;
  return {c.begin(), c.begin() + static_cast<std::ptrdiff_t>(n)};
}

// Sum of |c_i x^i|: the size of the rounding error of evaluate() at x, up to a few ulps.
double magnitude(std::span<const double> c, double x) {
  double sum = 0.0, power = 1.0;
  for (double ci : c) {
    sum += std::abs(ci) * power;
    power *= std::abs(x);
  }
  return sum;
}

// A root of p in [a, b] where p(a) and p(b) have opposite signs, by bisection to the last bit.
double bisect(std::span<const double> p, double a, double b, double fa) {
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const double fm = evaluate(p, m);
    if (fm == 0.0) return m;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double evaluate(std::span<const double> c, double x) {
  double y = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) y = y * x + c[i];
  return y;
}

std::vector<double> derivative(std::span<const double> c) {
  if (c.size() <= 1) return {0.0};
  std::vector<double> d(c.size() - 1);
  for (std::size_t i = 1; i < c.size(); ++i) d[i - 1] = static_cast<double>(i) * c[i];
  return d;
}

namespace {

// Derivative cascade: between consecutive roots of p' (and the interval's ends) p is
// monotone, so each such piece holds at most one root, found by bisection. A root of even
// multiplicity is a root of p' where p vanishes to rounding error.
//
// real_roots(coefficients, lo, hi); when `levels` is given, it also receives the roots of each
// derivative the cascade finds on the way: (*levels)[j] = real_roots(p^(j), lo, hi), for as
// many j as the cascade goes down (it stops at a line).
std::vector<double> roots_of(std::span<const double> coefficients, double lo, double hi,
                             std::vector<std::vector<double>>* levels, std::size_t depth) {
  const std::vector<double> p = trimmed(coefficients);
  std::vector<double> roots;
  const auto done = [&]() -> std::vector<double> {
    if (levels) {
      if (levels->size() <= depth) levels->resize(depth + 1);
      (*levels)[depth] = roots;
    }
    return roots;
  };
  if (p.size() <= 1) return done();
  if (p.size() == 2) {
    const double x = -p[0] / p[1];
    if (x >= lo && x <= hi) roots.push_back(x);
    return done();
  }
  const std::vector<double> dp = derivative(p);
  std::vector<double> knots{lo};
  for (double c : roots_of(dp, lo, hi, levels, depth + 1)) knots.push_back(c);
  knots.push_back(hi);

  constexpr double eps = std::numeric_limits<double>::epsilon();
  auto is_zero = [&](double x, double fx) { return std::abs(fx) <= 16 * eps * magnitude(p, x); };
  auto add = [&](double x) {
    if (roots.empty() || x > roots.back()) roots.push_back(x);
  };
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double a = knots[i], b = knots[i + 1];
    const double fa = evaluate(p, a), fb = evaluate(p, b);
    if (is_zero(a, fa)) {
      add(a);
    } else if (!is_zero(b, fb) && (fa < 0.0) != (fb < 0.0)) {
      add(bisect(p, a, b, fa));
    }
  }
  if (is_zero(hi, evaluate(p, hi))) add(hi);
  return done();
}

// The least and greatest of p at lo, hi and the given points.
std::pair<double, double> extrema_at(std::span<const double> p, std::span<const double> at, double lo, double hi) {
  double min = std::min(evaluate(p, lo), evaluate(p, hi));
  double max = std::max(evaluate(p, lo), evaluate(p, hi));
  for (double x : at) {
    const double y = evaluate(p, x);
    min = std::min(min, y);
    max = std::max(max, y);
  }
  return {min, max};
}

}  // namespace

std::vector<double> real_roots(std::span<const double> coefficients, double lo, double hi) {
  return roots_of(coefficients, lo, hi, nullptr, 0);
}

std::pair<double, double> extrema(std::span<const double> coefficients, double lo, double hi) {
  return extrema_at(coefficients, real_roots(derivative(coefficients), lo, hi), lo, hi);
}

std::vector<std::pair<double, double>> extrema_of_derivatives(std::span<const double> coefficients, int first, int last,
                                                              double lo, double hi) {
  if (first < 0 || last < first) return {};
  std::vector<std::vector<double>> rows{std::vector<double>(coefficients.begin(), coefficients.end())};
  for (int j = 1; j <= last + 1; ++j) rows.push_back(derivative(rows.back()));
  // levels[i] = the roots of rows[first + 1 + i], as extrema(rows[first + i]) would find them.
  std::vector<std::vector<double>> levels;
  roots_of(rows[static_cast<std::size_t>(first + 1)], lo, hi, &levels, 0);
  std::vector<std::pair<double, double>> out;
  for (int j = first; j <= last; ++j) {
    const auto level = static_cast<std::size_t>(j - first);
    const std::vector<double> roots =
        level < levels.size() ? levels[level] : real_roots(rows[static_cast<std::size_t>(j + 1)], lo, hi);
    out.push_back(extrema_at(rows[static_cast<std::size_t>(j)], roots, lo, hi));
  }
  return out;
}

}  // namespace heptaplan::polynomial
