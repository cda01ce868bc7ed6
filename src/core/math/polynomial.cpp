#include "core/math/polynomial.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace heptaplan::polynomial {
namespace {

// Coefficients or roots, in place up to kInPlace of them (a joint's polynomial has 8), on the
// heap beyond: the cascade below made and freed a handful of vectors per level, 15-25% of its
// instructions.
class Small {
 public:
  static constexpr std::size_t kInPlace = 16;

  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  const double* data() const { return n_ <= kInPlace ? place_.data() : heap_.data(); }
  const double* begin() const { return data(); }
  const double* end() const { return data() + n_; }
  double operator[](std::size_t i) const { return data()[i]; }
  double back() const { return data()[n_ - 1]; }

  void clear() { n_ = 0, heap_.clear(); }
  void push_back(double x) {
    if (n_ < kInPlace) {
      place_[n_++] = x;
      return;
    }
    if (n_ == kInPlace) heap_.assign(place_.begin(), place_.end());
    heap_.push_back(x), ++n_;
  }
  template <class It>
  void assign(It first, It last) {
    clear();
    for (; first != last; ++first) push_back(*first);
  }

 private:
  std::array<double, kInPlace> place_{};  // zeroed: a Small is copied whole (vector growth)
  std::vector<double> heap_;
  std::size_t n_ = 0;
};

std::span<const double> view(const Small& s) { return {s.data(), s.size()}; }

// Without trailing exact zeros, so the degree is the true one.
std::span<const double> trimmed(std::span<const double> c) {
  std::size_t n = c.size();
  while (n > 1 && c[n - 1] == 0.0) --n;
  return c.first(n);
}

// The derivative's coefficients into d (a constant's derivative is {0}).
void derivative_of(std::span<const double> c, Small& d) {
  d.clear();
  for (std::size_t i = 1; i < c.size(); ++i) d.push_back(static_cast<double>(i) * c[i]);
  if (d.empty()) d.push_back(0.0);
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

// Derivative cascade: between consecutive roots of p' (and the interval's ends) p is
// monotone, so each such piece holds at most one root, found by bisection. A root of even
// multiplicity is a root of p' where p vanishes to rounding error.
//
// roots_of(coefficients, lo, hi) = real_roots(coefficients, lo, hi); when `levels` is given, it
// also receives the roots of each derivative the cascade finds on the way: (*levels)[j] =
// real_roots(p^(j), lo, hi), for as many j as the cascade goes down (it stops at a line).
void roots_of(std::span<const double> coefficients, double lo, double hi, std::vector<Small>* levels, std::size_t depth,
              Small& roots) {
  const std::span<const double> p = trimmed(coefficients);
  roots.clear();
  const auto done = [&] {
    if (!levels) return;
    if (levels->size() <= depth) levels->resize(depth + 1);
    (*levels)[depth].assign(roots.begin(), roots.end());
  };
  if (p.size() <= 1) return done();
  if (p.size() == 2) {
    const double x = -p[0] / p[1];
    if (x >= lo && x <= hi) roots.push_back(x);
    return done();
  }
  Small dp, critical;
  derivative_of(p, dp);
  roots_of(view(dp), lo, hi, levels, depth + 1, critical);

  constexpr double eps = std::numeric_limits<double>::epsilon();
  auto is_zero = [&](double x, double fx) { return std::abs(fx) <= 16 * eps * magnitude(p, x); };
  auto add = [&](double x) {
    if (roots.empty() || x > roots.back()) roots.push_back(x);
  };
  // The pieces [lo, c_1], [c_1, c_2], ..., [c_m, hi].
  for (std::size_t i = 0; i <= critical.size(); ++i) {
    const double a = i == 0 ? lo : critical[i - 1], b = i == critical.size() ? hi : critical[i];
    const double fa = evaluate(p, a), fb = evaluate(p, b);
    if (is_zero(a, fa)) {
      add(a);
    } else if (!is_zero(b, fb) && (fa < 0.0) != (fb < 0.0)) {
      add(bisect(p, a, b, fa));
    }
  }
  if (is_zero(hi, evaluate(p, hi))) add(hi);
  done();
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

double evaluate(std::span<const double> c, double x) {
  double y = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) y = y * x + c[i];
  return y;
}

std::vector<double> derivative(std::span<const double> c) {
  Small d;
  derivative_of(c, d);
  return {d.begin(), d.end()};
}

std::vector<double> real_roots(std::span<const double> coefficients, double lo, double hi) {
  Small roots;
  roots_of(coefficients, lo, hi, nullptr, 0, roots);
  return {roots.begin(), roots.end()};
}

std::pair<double, double> extrema(std::span<const double> coefficients, double lo, double hi) {
  Small d, roots;
  derivative_of(coefficients, d);
  roots_of(view(d), lo, hi, nullptr, 0, roots);
  return extrema_at(coefficients, view(roots), lo, hi);
}

std::vector<std::pair<double, double>> extrema_of_derivatives(std::span<const double> coefficients, int first, int last,
                                                              double lo, double hi) {
  if (first < 0 || last < first) return {};
  std::vector<Small> rows(static_cast<std::size_t>(last) + 2);
  rows[0].assign(coefficients.begin(), coefficients.end());
  for (std::size_t j = 1; j < rows.size(); ++j) derivative_of(view(rows[j - 1]), rows[j]);
  // levels[i] = the roots of rows[first + 1 + i], as extrema(rows[first + i]) would find them.
  std::vector<Small> levels;
  Small roots;
  roots_of(view(rows[static_cast<std::size_t>(first + 1)]), lo, hi, &levels, 0, roots);
  std::vector<std::pair<double, double>> out;
  for (int j = first; j <= last; ++j) {
    const auto level = static_cast<std::size_t>(j - first);
    const auto row = static_cast<std::size_t>(j);
    if (level >= levels.size()) roots_of(view(rows[row + 1]), lo, hi, nullptr, 0, roots);
    out.push_back(extrema_at(view(rows[row]), view(level < levels.size() ? levels[level] : roots), lo, hi));
  }
  return out;
}

}  // namespace heptaplan::polynomial
