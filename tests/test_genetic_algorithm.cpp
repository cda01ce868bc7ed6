// The Haupt & Haupt continuous GA: determinism, elitism, convergence, the escape record and
// the certification hook.
#include "core/path/genetic_algorithm.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace heptaplan;

namespace {

double peak_at(std::span<const double> x, double c) {
  double s = 0.0;
  for (double xi : x) s += (xi - c) * (xi - c);
  return 1.0 / (1.0 + s);
}

GaOptions options(std::uint64_t seed, int generations = 100) {
  GaOptions o;
  o.seed = seed;
  o.generations = generations;
  return o;
}

}  // namespace

TEST(GeneticAlgorithm, SameSeedSameRunDifferentSeedDifferentRun) {
  const Fitness f = [](std::span<const double> x) { return peak_at(x, 12.5); };
  const GaResult a = run_genetic_algorithm(4, options(42), f);
  const GaResult b = run_genetic_algorithm(4, options(42), f);
  const GaResult c = run_genetic_algorithm(4, options(43), f);
  EXPECT_EQ(a.best.genes, b.best.genes);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_NE(a.best.genes, c.best.genes);
}

TEST(GeneticAlgorithm, ElitismNeverLosesTheBestAndHistoryHasOneEntryPerGeneration) {
  const Fitness f = [](std::span<const double> x) { return peak_at(x, -30.0); };
  const GaResult r = run_genetic_algorithm(6, options(1, 57), f);
  ASSERT_EQ(r.history.size(), 57u);
  for (std::size_t g = 1; g < r.history.size(); ++g) EXPECT_GE(r.history[g], r.history[g - 1]);
  EXPECT_EQ(r.best.fitness, r.history.back());
  EXPECT_DOUBLE_EQ(r.best.fitness, f(r.best.genes));
}

TEST(GeneticAlgorithm, ConvergesOnASmoothPeak) {
  const Fitness f = [](std::span<const double> x) { return peak_at(x, 20.0); };
  int close = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const GaResult r = run_genetic_algorithm(2, options(seed, 300), f);
    close += r.best.genes[0] > 17.0 && r.best.genes[0] < 23.0 && r.best.genes[1] > 17.0 && r.best.genes[1] < 23.0;
    for (double g : r.best.genes) {
      EXPECT_GE(g, -100.0);
      EXPECT_LE(g, 100.0);
    }
  }
  EXPECT_GE(close, 9);
}

TEST(GeneticAlgorithm, RecordsTheEscapeFromZeroFitness) {
  // The death penalty: zero everywhere but a small corner.
  const Fitness f = [](std::span<const double> x) { return x[0] > 60.0 && x[1] > 60.0 ? x[0] + x[1] : 0.0; };
  const GaResult r = run_genetic_algorithm(2, options(5), f);
  ASSERT_TRUE(r.escape.has_value());
  const auto first = static_cast<std::size_t>(r.escape->generation - 1);
  EXPECT_GT(r.history[first], 0.0);
  for (std::size_t g = 0; g < first; ++g) EXPECT_EQ(r.history[g], 0.0);
  EXPECT_EQ(r.escape->fitness, r.history[first]);
  EXPECT_GT(f(r.escape->genes), 0.0);
  EXPECT_GE(r.best.fitness, r.escape->fitness);
}

TEST(GeneticAlgorithm, NeverEscapesWhenNothingIsFeasible) {
  const GaResult r = run_genetic_algorithm(3, options(2, 20), [](std::span<const double>) { return 0.0; });
  EXPECT_FALSE(r.escape.has_value());
  EXPECT_EQ(r.best.fitness, 0.0);
  EXPECT_EQ(r.history, std::vector<double>(20, 0.0));
}

TEST(GeneticAlgorithm, RejectedCandidatesNeverBecomeTheBest) {
  const Fitness f = [](std::span<const double> x) { return peak_at(x, 0.0); };
  const Certify certify = [](std::span<const double> x) { return x[0] < -5.0; };
  const GaResult r = run_genetic_algorithm(2, options(3), f, certify);
  EXPECT_GT(r.rejected, 0);
  ASSERT_GT(r.best.fitness, 0.0);
  EXPECT_LT(r.best.genes[0], -5.0);
}

TEST(GeneticAlgorithm, ReevaluatesOnlyNewOrMutatedIndividuals) {
  long calls = 0;
  const Fitness f = [&](std::span<const double> x) { return ++calls, peak_at(x, 1.0); };
  const GaResult r = run_genetic_algorithm(6, options(4, 10), f);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_GE(calls, 20 + 9 * 10);  // every child is new
  EXPECT_LE(calls, 20 + 9 * 19);  // the best is never mutated
}

TEST(GeneticAlgorithm, RefusesInvalidOptions) {
  const Fitness f = [](std::span<const double>) { return 1.0; };
  GaOptions o;
  o.genetic.population = 1;
  EXPECT_THROW(run_genetic_algorithm(2, o, f), std::invalid_argument);
  EXPECT_THROW(run_genetic_algorithm(0, GaOptions{}, f), std::invalid_argument);
}
