#include "core/path/genetic_algorithm.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace heptaplan {
namespace {

struct Member {
  std::vector<double> genes;
  double fitness = 0.0;
  bool evaluated = false;
  bool certified = false;
};

// Uniform draws defined by the bits of mt19937_64 alone, so every platform gets the same.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return std::min(n - 1, static_cast<int>(uniform() * n)); }

 private:
  std::mt19937_64 engine_;
};

class Ga {
 public:
  Ga(int genes, const GaOptions& o, const Fitness& f, const Certify& c)
      : genes_(genes),
        options_(o),
        fitness_(f),
        certify_(c),
        random_(o.seed),
        keep_(std::clamp(static_cast<int>(std::lround(o.genetic.selection_rate * o.genetic.population)), 1,
                         o.genetic.population - 1)) {}

  GaResult run() {
    population_.resize(static_cast<std::size_t>(options_.genetic.population));
    for (Member& m : population_) {
      m.genes.resize(static_cast<std::size_t>(genes_));
      for (double& g : m.genes) g = random_.uniform(options_.genes.min, options_.genes.max);
    }
    for (int generation = 1; generation <= options_.generations; ++generation) {
      if (generation > 1 && options_.deadline && options_.deadline->expired()) break;
      if (generation > 1) breed();
      evaluate();
      rank();
      record(generation);
    }
    return std::move(result_);
  }

 private:
  // Children of rank-weighted parent pairs replace everyone below the kept elite.
  void breed() {
    const int n = options_.genetic.population;
    std::vector<Member> next(population_.begin(), population_.begin() + keep_);
    while (static_cast<int>(next.size()) < n) {
      const Member& mother = population_[static_cast<std::size_t>(pick_parent())];
      const Member& father = population_[static_cast<std::size_t>(pick_parent())];
      auto [first, second] = crossover(mother.genes, father.genes);
      next.push_back({std::move(first), 0.0, false, false});
      if (static_cast<int>(next.size()) < n) next.push_back({std::move(second), 0.0, false, false});
    }
    population_ = std::move(next);
    mutate();
  }

  // Rank weighting: the n-th best of the kept is chosen with probability (keep - n + 1) / sum.
  int pick_parent() {
    const double total = keep_ * (keep_ + 1) / 2.0;
    double u = random_.uniform() * total;
    for (int rank = 0; rank < keep_; ++rank) {
      u -= keep_ - rank;
      if (u < 0.0) return rank;
    }
    return keep_ - 1;
  }

  // Single-point blend crossover at gene a; the genes after a are swapped.
  std::pair<std::vector<double>, std::vector<double>> crossover(const std::vector<double>& m,
                                                                const std::vector<double>& d) {
    const auto a = static_cast<std::size_t>(random_.below(genes_));
    const double beta = random_.uniform();
    std::vector<double> first = m, second = d;
    first[a] = m[a] - beta * (m[a] - d[a]);
    second[a] = d[a] + beta * (m[a] - d[a]);
    for (std::size_t j = a + 1; j < m.size(); ++j) std::swap(first[j], second[j]);
    return {std::move(first), std::move(second)};
  }

  // Uniform re-draws of randomly chosen genes of anyone but the best.
  void mutate() {
    const int n = options_.genetic.population;
    const auto count = static_cast<long>(std::ceil(options_.genetic.mutation_rate * (n - 1) * genes_ - 1e-9));
    for (long i = 0; i < count; ++i) {
      Member& m = population_[static_cast<std::size_t>(1 + random_.below(n - 1))];
      m.genes[static_cast<std::size_t>(random_.below(genes_))] =
          random_.uniform(options_.genes.min, options_.genes.max);
      m.evaluated = m.certified = false;
    }
  }

  void evaluate() {
    for (Member& m : population_) {
      if (m.evaluated) continue;
      const double f = fitness_(m.genes);
      m.fitness = std::isfinite(f) && f > 0.0 ? f : 0.0;
      m.evaluated = true;
      ++result_.evaluations;
    }
  }

  // Sorts best first; the best with non-zero fitness must pass `certify`, else it is
  // marked infeasible and the next is tried.
  void rank() {
    auto by_fitness = [](const Member& a, const Member& b) { return a.fitness > b.fitness; };
    std::stable_sort(population_.begin(), population_.end(), by_fitness);
    while (certify_ && population_[0].fitness > 0.0 && !population_[0].certified) {
      if (certify_(population_[0].genes)) {
        population_[0].certified = true;
      } else {
        population_[0].fitness = 0.0;
        ++result_.rejected;
        std::stable_sort(population_.begin(), population_.end(), by_fitness);
      }
    }
  }

  void record(int generation) {
    const Member& top = population_[0];
    result_.history.push_back(top.fitness);
    if (generation == 1 || top.fitness > result_.best.fitness) result_.best = {top.genes, top.fitness, generation};
    if (!result_.escape && top.fitness > 0.0) result_.escape = result_.best;
  }

  int genes_;
  GaOptions options_;
  const Fitness& fitness_;
  const Certify& certify_;
  Random random_;
  int keep_;
  std::vector<Member> population_;
  GaResult result_;
};

}  // namespace

GaResult run_genetic_algorithm(int genes, const GaOptions& options, const Fitness& fitness, const Certify& certify) {
  if (genes < 1 || options.genetic.population < 2 || options.generations < 1 ||
      !(options.genes.min < options.genes.max))
    throw std::invalid_argument("run_genetic_algorithm: invalid options");
  return Ga(genes, options, fitness, certify).run();
}

}  // namespace heptaplan
