// {sin x, cos x} for any scalar: by its own sin_cos where it has one (an interval's shares the
// libm calls at its ends, a dual number's those of its value), else by sin and cos.
#pragma once

#include <cmath>
#include <utility>

namespace heptaplan {

template <class S>
std::pair<S, S> sine_cosine(const S& x) {
  using std::cos, std::sin;
  if constexpr (requires { sin_cos(x); }) {
    const auto both = sin_cos(x);
    return {both.sin, both.cos};
  } else {
    return {sin(x), cos(x)};
  }
}

}  // namespace heptaplan
