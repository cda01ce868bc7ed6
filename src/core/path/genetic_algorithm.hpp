// The standard real-coded ("continuous") genetic algorithm of Haupt & Haupt, Practical
// Genetic Algorithms, the one the paper's parameters come from. Maximises a fitness >= 0.
#pragma once

#include "core/deadline.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/result.hpp"  // Individual

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace heptaplan {

struct GaOptions {
  GeneticOptions genetic;      // population, mutation rate, selection rate (elitist)
  int generations = 100;       // generation 1 is the random initial population
  Range genes{-100.0, 100.0};  // every gene's range
  std::uint64_t seed = 1;
  const Deadline* deadline = nullptr;  // checked before each generation after the first
};

struct GaResult {
  Individual best;                   // the best at the end (fitness 0 if none escaped)
  std::optional<Individual> escape;  // the first best with non-zero fitness
  std::vector<double> history;       // best fitness of each generation
  long evaluations = 0;              // fitness calls made
  long rejected = 0;                 // best candidates that failed `certify`
};

using Fitness = std::function<double(std::span<const double> genes)>;
// Called on a generation's best individual with non-zero fitness before it is accepted as
// the best; returning false marks it infeasible (fitness 0) and the next best is tried.
using Certify = std::function<bool(std::span<const double> genes)>;

// Runs the GA over `genes` genes. Deterministic for a given seed (its own uniform draws from
// std::mt19937_64, so the same on every standard library).
GaResult run_genetic_algorithm(int genes, const GaOptions& options, const Fitness& fitness,
                               const Certify& certify = {});

}  // namespace heptaplan
