// Best-first bisection of an interval [lo, hi]: a partition into leaves, each keyed by the
// caller's bound on it, in which the weakest leaf (the lowest key) is split at its midpoint
// until the caller settles the claim on it, or a limit leaves it undecided. The collision and
// torque certificates and the exact duration search are each this loop.
#pragma once

#include "core/deadline.hpp"
#include "core/math/verdict.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace heptaplan {

// A piece [a, b] of the interval and the caller's bound on it. A caller that keeps more per
// leaf derives from it.
struct BisectionLeaf {
  double a = 0.0, b = 0.0;
  double key = 0.0;  // the lowest is examined first
};

struct BisectionLimits {
  long max_leaves = std::numeric_limits<long>::max();  // no leaf is split once this many were examined
  double min_width = 0.0;                              // nor a leaf this narrow or without a midpoint strictly inside
  const Deadline* deadline = nullptr;                  // nor any once it expires (read every 256 leaves examined)
};

// The heap's "less": true when y is examined before x. Leaves of one partition never share a
// left end, so this order is total and the heap's layout cannot change it.
struct LeftmostOfTheLowest {
  bool operator()(const BisectionLeaf& x, const BisectionLeaf& y) const {
    return x.key != y.key ? x.key > y.key : x.a > y.a;
  }
};

struct NoSplitHook {
  void operator()(double) const {}
};

template <class Leaf>
struct Bisection {
  Verdict verdict = Verdict::undecided;
  long examined = 0;         // leaves examined, a violating one included
  std::vector<Leaf> leaves;  // as a heap: front() is the leaf settled last
};

// The edges of `pieces` (at least one) equal leaves of [lo, hi]: lo + (hi - lo) i / pieces, the
// ends exact.
inline std::vector<double> uniform_edges(double lo, double hi, int pieces) {
  pieces = std::max(1, pieces);
  std::vector<double> edges;
  for (int i = 0; i <= pieces; ++i)
    edges.push_back(i == 0 ? lo : i == pieces ? hi : lo + (hi - lo) * (static_cast<double>(i) / pieces));
  return edges;
}

// examine(a, b) -> std::optional<Leaf>: bounds [a, b]; nullopt when it proves the claim
// violated there, which ends the search at once. settle(weakest) -> Verdict: proven or
// violated end the search; undecided splits the leaf, first calling on_split(midpoint), then
// examining its left half, then its right. The first partition is [edges[i], edges[i + 1]]
// (at least two increasing edges); leaves only split, so none straddles an edge.
template <class Leaf, class Examine, class Settle, class Order = LeftmostOfTheLowest, class OnSplit = NoSplitHook>
Bisection<Leaf> best_first_bisection(std::span<const double> edges, const BisectionLimits& limits, Examine&& examine,
                                     Settle&& settle, Order later = {}, OnSplit&& on_split = {}) {
  constexpr long kPollEvery = 256;  // leaves between reads of the clock
  Bisection<Leaf> out;
  std::vector<Leaf>& heap = out.leaves;
  auto add = [&](double a, double b) {  // false once [a, b] violates the claim
    ++out.examined;
    std::optional<Leaf> leaf = examine(a, b);
    if (!leaf) {
      out.verdict = Verdict::violated;
      return false;
    }
    heap.push_back(*leaf);
    std::push_heap(heap.begin(), heap.end(), later);
    return true;
  };

  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (!add(edges[i], edges[i + 1])) return out;

  // The clock is read at the first count to reach each multiple of kPollEvery (from one first
  // leaf the count is odd and never lands on one).
  long next_poll = (out.examined + kPollEvery - 1) / kPollEvery * kPollEvery;
  auto out_of_time = [&] {
    if (!limits.deadline || out.examined < next_poll) return false;
    next_poll = (out.examined / kPollEvery + 1) * kPollEvery;
    return limits.deadline->expired();
  };

  for (;;) {
    const Leaf weakest = heap.front();
    out.verdict = settle(weakest);
    if (out.verdict != Verdict::undecided) return out;
    const double mid = 0.5 * (weakest.a + weakest.b);
    const bool splits = weakest.b - weakest.a > limits.min_width && weakest.a < mid && mid < weakest.b;
    if (!splits || out.examined >= limits.max_leaves || out_of_time()) return out;
    std::pop_heap(heap.begin(), heap.end(), later);
    heap.pop_back();
    on_split(mid);
    if (!add(weakest.a, mid) || !add(mid, weakest.b)) return out;
  }
}

// The same with a first partition of `pieces` equal leaves of [lo, hi].
template <class Leaf, class Examine, class Settle, class Order = LeftmostOfTheLowest, class OnSplit = NoSplitHook>
Bisection<Leaf> best_first_bisection(double lo, double hi, int pieces, const BisectionLimits& limits, Examine&& examine,
                                     Settle&& settle, Order later = {}, OnSplit&& on_split = {}) {
  return best_first_bisection<Leaf>(uniform_edges(lo, hi, pieces), limits, examine, settle, later, on_split);
}

}  // namespace heptaplan
