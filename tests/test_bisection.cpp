// The best-first bisection behind the certificates and the duration search, on functions whose
// answers are known: each verdict, each limit, the deadline, and the order of examination.
#include "core/math/bisection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

using namespace heptaplan;

namespace {

// Claims f > 0 on [lo, hi] for f with |f'| <= slope: a leaf's key is the Lipschitz lower bound
// f(mid) - slope * half; a midpoint with f <= 0 violates the claim.
template <class F>
struct PositiveClaim {
  F f;
  double slope;
  std::vector<BisectionLeaf> settled = {};  // every leaf settle was asked about, in order

  auto examine() {
    return [this](double a, double b) -> std::optional<BisectionLeaf> {
      const double mid = 0.5 * (a + b);
      if (f(mid) <= 0) return std::nullopt;
      return BisectionLeaf{a, b, f(mid) - slope * 0.5 * (b - a)};
    };
  }
  auto settle() {
    return [this](const BisectionLeaf& weakest) {
      settled.push_back(weakest);
      return weakest.key > 0 ? Verdict::proven : Verdict::undecided;
    };
  }
  Bisection<BisectionLeaf> run(int pieces, const BisectionLimits& limits = {}) {
    return best_first_bisection<BisectionLeaf>(0.0, 1.0, pieces, limits, examine(), settle());
  }
};
template <class F>
PositiveClaim(F, double) -> PositiveClaim<F>;

// The leaves tile [0, 1] without gap or overlap.
void expect_partition(std::vector<BisectionLeaf> leaves) {
  std::sort(leaves.begin(), leaves.end(), [](auto& x, auto& y) { return x.a < y.a; });
  ASSERT_FALSE(leaves.empty());
  EXPECT_EQ(leaves.front().a, 0.0);
  EXPECT_EQ(leaves.back().b, 1.0);
  for (std::size_t i = 1; i < leaves.size(); ++i) EXPECT_EQ(leaves[i].a, leaves[i - 1].b);
}

TEST(Bisection, ProvesAPositiveFunction) {
  // min f = 0.01 at 0.3: proven only once the leaves near 0.3 are narrow enough.
  PositiveClaim claim{[](double x) { return (x - 0.3) * (x - 0.3) + 0.01; }, 1.4};
  const Bisection<BisectionLeaf> out = claim.run(4);
  EXPECT_EQ(out.verdict, Verdict::proven);
  expect_partition(out.leaves);
  for (const BisectionLeaf& leaf : out.leaves) EXPECT_GT(leaf.key, 0.0);
  // Each split replaces one leaf by two, and examines both.
  const long splits = static_cast<long>(out.leaves.size()) - 4;
  EXPECT_GT(splits, 0);
  EXPECT_EQ(out.examined, 4 + 2 * splits);
  EXPECT_EQ(static_cast<long>(claim.settled.size()), splits + 1);
  // The last leaf settled is the weakest left, and the heap's front.
  EXPECT_EQ(claim.settled.back().a, out.leaves.front().a);
  for (const BisectionLeaf& leaf : out.leaves) EXPECT_GE(leaf.key, out.leaves.front().key);
}

TEST(Bisection, StopsAtTheFirstViolation) {
  // Midpoints 1/8, 3/8, 5/8, 7/8: the fourth has f <= 0, and nothing after it is examined.
  PositiveClaim claim{[](double x) { return 0.7 - x; }, 1.0};
  const Bisection<BisectionLeaf> first = claim.run(4);
  EXPECT_EQ(first.verdict, Verdict::violated);
  EXPECT_EQ(first.examined, 4);
  EXPECT_TRUE(claim.settled.empty());
  // From one leaf, the violation is found by splitting: at the midpoint 3/4 of [1/2, 1].
  PositiveClaim split{[](double x) { return 0.7 - x; }, 1.0};
  const Bisection<BisectionLeaf> later = split.run(1);
  EXPECT_EQ(later.verdict, Verdict::violated);
  EXPECT_EQ(later.examined, 3);
}

TEST(Bisection, SettleCanRuleViolated) {
  auto examine = [](double a, double b) -> std::optional<BisectionLeaf> { return BisectionLeaf{a, b, a}; };
  auto settle = [](const BisectionLeaf& weakest) {
    return weakest.b - weakest.a < 0.1 ? Verdict::violated : Verdict::undecided;
  };
  const auto out = best_first_bisection<BisectionLeaf>(0.0, 1.0, 2, {}, examine, settle);
  EXPECT_EQ(out.verdict, Verdict::violated);
  EXPECT_EQ(out.leaves.front().a, 0.0);  // key a: the leftmost leaf is always the weakest
  EXPECT_EQ(out.leaves.front().b, 1.0 / 16);
}

// f touches 0 at 0.5: neither provable nor violated, so only a limit ends the search.
auto touching() {
  return PositiveClaim{[](double x) { return (x - 0.5) * (x - 0.5) + 1e-300; }, 1.0};
}

TEST(Bisection, UndecidedOnceOutOfLeaves) {
  auto claim = touching();
  const auto out = claim.run(4, {.max_leaves = 10});
  EXPECT_EQ(out.verdict, Verdict::undecided);
  EXPECT_EQ(out.examined, 10);
  // A split is not cut in half: one leaf short of the limit still splits, passing it by one.
  auto odd = touching();
  EXPECT_EQ(odd.run(4, {.max_leaves = 9}).examined, 10);
}

TEST(Bisection, UndecidedOnceTooNarrow) {
  auto claim = touching();
  const auto out = claim.run(4, {.min_width = 1.0 / 64});
  EXPECT_EQ(out.verdict, Verdict::undecided);
  EXPECT_EQ(claim.settled.back().b - claim.settled.back().a, 1.0 / 64);
  // Without a width limit, a leaf with no double strictly inside is not split either.
  auto examine = [](double a, double b) -> std::optional<BisectionLeaf> { return BisectionLeaf{a, b, 0.0}; };
  auto never = [](const BisectionLeaf&) { return Verdict::undecided; };
  const auto tiny =
      best_first_bisection<BisectionLeaf>(1.0, std::nextafter(1.0, 2.0), 1, {.max_leaves = 99}, examine, never);
  EXPECT_EQ(tiny.verdict, Verdict::undecided);
  EXPECT_EQ(tiny.examined, 1);
}

TEST(Bisection, DeadlineIsReadEvery256Leaves) {
  const Deadline expired(0.0), never;
  auto claim = touching();
  const auto cut = claim.run(4, {.max_leaves = 100'000, .deadline = &expired});
  EXPECT_EQ(cut.verdict, Verdict::undecided);
  EXPECT_EQ(cut.examined, 256);
  EXPECT_TRUE(expired.reached());
  // From one leaf the count is odd: the first read is at the first count past 256.
  auto one = touching();
  EXPECT_EQ(one.run(1, {.max_leaves = 100'000, .deadline = &expired}).examined, 257);
  auto uncut = touching();
  EXPECT_EQ(uncut.run(4, {.max_leaves = 5000, .deadline = &never}).examined, 5000);
  EXPECT_FALSE(never.reached());
}

TEST(Bisection, LowestKeyFirstLeftmostAmongEqual) {
  // A constant key: always the leftmost leaf; a key falling with x: always the rightmost.
  auto flat = [](double a, double b) -> std::optional<BisectionLeaf> { return BisectionLeaf{a, b, 1.0}; };
  auto falling = [](double a, double b) -> std::optional<BisectionLeaf> { return BisectionLeaf{a, b, -a}; };
  std::vector<double> seen;
  auto record = [&](const BisectionLeaf& weakest) {
    seen.push_back(weakest.a);
    return seen.size() == 6 ? Verdict::proven : Verdict::undecided;
  };
  best_first_bisection<BisectionLeaf>(0.0, 1.0, 3, {}, flat, record);
  EXPECT_EQ(seen, std::vector<double>(6, 0.0));
  seen.clear();
  best_first_bisection<BisectionLeaf>(0.0, 1.0, 2, {}, falling, record);
  EXPECT_EQ(seen, (std::vector<double>{0.5, 0.75, 0.875, 0.9375, 0.96875, 0.984375}));
}

TEST(Bisection, SplitHookSeesEachMidpointBeforeItsHalves) {
  std::vector<double> events;  // midpoints as given to the hook, then each half's left end
  auto examine = [&](double a, double b) -> std::optional<BisectionLeaf> {
    events.push_back(a);
    return BisectionLeaf{a, b, a};  // the leftmost first
  };
  int settled = 0;
  auto settle = [&](const BisectionLeaf&) { return ++settled == 3 ? Verdict::proven : Verdict::undecided; };
  auto hook = [&](double mid) { events.push_back(-mid); };
  auto by_key = [](const BisectionLeaf& x, const BisectionLeaf& y) { return x.key > y.key; };
  best_first_bisection<BisectionLeaf>(0.0, 1.0, 1, {}, examine, settle, by_key, hook);
  EXPECT_EQ(events, (std::vector<double>{0.0, -0.5, 0.0, 0.5, -0.25, 0.0, 0.25}));
}

}  // namespace
