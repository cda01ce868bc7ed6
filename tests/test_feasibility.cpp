// The feasibility rules: the ranking, its one-number encoding, the violation measure against
// the paper's death penalty and a plain re-computation, the margin and adaptive samples.
#include "core/path/feasibility.hpp"

#include "core/model/geometry_queries.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace heptaplan;

namespace {

Scene bundled(const std::string& name) {
  return load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
}

// Chromosomes from uniform ones to ones near the straight quintic (a6 = a7 = 0), so that every
// class occurs: out of range, colliding at the coarse points, at the fine ones, feasible.
std::vector<std::vector<double>> chromosomes(int dof, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < count; ++i) {
    std::uniform_real_distribution<double> gene(-1.0, 1.0);
    const double scale = std::pow(10.0, 2.0 - 3.0 * (i % 7) / 6.0);  // 100 down to 0.1
    std::vector<double> g(static_cast<std::size_t>(2 * dof));
    for (double& x : g) x = scale * gene(rng);
    out.push_back(g);
  }
  return out;
}

// The mean clearance deficit at the evenly spaced points, from forward kinematics written out
// and the geometry's signed distances (no pruning, no world.cpp).
double plain_deficit(const Scene& s, std::span<const double> genes, int every) {
  const JointPath p = JointPath::from_genes(s.problem.start, s.problem.goal, genes);
  std::vector<std::vector<Polygon>> pieces;
  for (const Polygon& poly : s.problem.world.polygons) pieces.push_back(triangulate(poly));
  double sum = 0.0;
  int points = 0;
  for (int i = 0; i < s.options.samples; i += every, ++points) {
    const double r = static_cast<double>(i) / (s.options.samples - 1);
    Vec2 a = s.problem.robot.base;
    double phi = 0.0;
    for (int k = 0; k < s.problem.robot.dof(); ++k) {
      phi += p.value(k, r);
      const Link& link = s.problem.robot.links[static_cast<std::size_t>(k)];
      const Segment seg{a, a + link.length * Vec2(std::cos(phi), std::sin(phi))};
      for (const auto& piece : pieces)
        sum += std::max(0.0, s.options.path.min_clearance - (signed_distance(seg, piece) - link.radius));
      for (const Circle& c : s.problem.world.circles)
        sum += std::max(0.0, s.options.path.min_clearance - (signed_distance(seg, c) - link.radius));
      a = seg.b;
    }
  }
  return sum / points;
}

}  // namespace

TEST(FeasibilityRules, FeasibleBeatsInfeasibleThenLessViolationThenShorter) {
  const PathEvaluation feasible_long{true, true, true, 0.0, 9.0}, feasible_short{true, true, true, 0.0, 3.0};
  const PathEvaluation fine_small{false, true, true, 0.01, 0.0}, fine_large{false, true, true, 5.0, 0.0};
  const PathEvaluation coarse{false, true, false, 0.001, 0.0}, out_of_range{false, false, false, 1e-6, 0.0};
  const PathEvaluation order[] = {feasible_short, feasible_long, fine_small, fine_large, coarse, out_of_range};
  for (std::size_t i = 0; i < std::size(order); ++i)
    for (std::size_t j = 0; j < std::size(order); ++j) EXPECT_EQ(better(order[i], order[j]), i < j) << i << " " << j;
  EXPECT_EQ(feasible_short.fitness(), 1.0 / 3.0);
  EXPECT_EQ(fine_small.fitness(), 0.0);
}

TEST(FeasibilityRules, TheObjectiveRanksAsTheRules) {
  for (const char* name : {"paper_case_1", "five_links"}) {
    const Scene s = bundled(name);
    const PathEvaluator evaluate(s.problem, s.options);
    std::vector<PathEvaluation> e;
    for (const auto& g : chromosomes(s.problem.robot.dof(), 3000, 3)) e.push_back(evaluate(g));
    int classes[4] = {};
    for (const PathEvaluation& x : e) ++classes[x.feasible ? 0 : x.fine ? 1 : x.in_range ? 2 : 3];
    for (int c : classes)
      EXPECT_GT(c, 0) << name << ": " << classes[0] << " feasible, " << classes[1] << " fine, " << classes[2]
                      << " coarse, " << classes[3] << " out of range";
    for (std::size_t i = 0; i < e.size(); ++i)
      for (std::size_t j = 0; j < e.size(); j += 29)
        ASSERT_EQ(better(e[i], e[j]), evaluate.objective(e[i]) < evaluate.objective(e[j]))
            << name << " " << i << " " << j;
  }
}

TEST(PathEvaluator, AgreesWithTheDeathPenaltyAndAPlainDeficit) {
  for (const char* name : {"paper_case_1", "paper_case_3", "five_links", "vertical_plane"}) {
    const Scene s = bundled(name);
    const PathEvaluator evaluate(s.problem, s.options);
    const PathFitness paper(s.problem, s.options);
    int feasible = 0, measured = 0;
    for (const auto& g : chromosomes(s.problem.robot.dof(), 2000, 5)) {
      const PathEvaluation e = evaluate(g);
      // Feasible exactly when the paper's death penalty spares it, with the same fitness.
      EXPECT_EQ(e.fitness(), paper(g)) << name;
      feasible += e.feasible;
      if (e.feasible) {
        EXPECT_EQ(e.violation, 0.0) << name;
      }
      if (!e.in_range) {
        EXPECT_GT(e.violation, 0.0) << name;
      }
      if (e.in_range && !e.feasible) {
        EXPECT_NEAR(e.violation, plain_deficit(s, g, e.fine ? 1 : 4), 1e-12) << name;
        ++measured;
      }
    }
    EXPECT_GT(feasible, 0) << name;
    EXPECT_GT(measured, 20) << name;
  }
}

TEST(PathEvaluator, TheMarginKeepsFeasiblePathsThatFarAway) {
  Scene s = bundled("paper_case_3");
  s.options.path.min_clearance = 0.02;
  const PathEvaluator evaluate(s.problem, s.options);
  Scene no_margin = s;
  no_margin.options.path.min_clearance = 0.0;
  const PathEvaluator loose(no_margin.problem, no_margin.options);
  int kept = 0, dropped = 0;
  for (const auto& g : chromosomes(3, 2000, 7)) {
    const PathEvaluation e = evaluate(g);
    if (loose(g).feasible) (e.feasible ? kept : dropped)++;
    if (!e.feasible) continue;
    const JointPath p = JointPath::from_genes(s.problem.start, s.problem.goal, g);
    std::vector<double> q(3);
    for (int i = 0; i < s.options.samples; ++i) {
      p.evaluate(static_cast<double>(i) / (s.options.samples - 1), 0, q);
      EXPECT_GE(arm_clearance(s.problem.robot, s.problem.world, q), 0.02);
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(dropped, 0);
}

TEST(PathEvaluator, AnAddedSampleCatchesAPathThatSlipsBetweenSamples) {
  // A path that passes the 101 samples but fails the continuous certificate, found by search.
  const Scene s = bundled("paper_case_1");
  for (const auto& g : chromosomes(3, 20000, 11)) {
    PathEvaluator evaluate(s.problem, s.options);
    if (!evaluate(g).feasible) continue;
    const JointPath path = JointPath::from_genes(s.problem.start, s.problem.goal, g);
    const CandidateCheck check = certify_candidate(s.problem, s.options, path);
    if (check.certified) continue;
    EXPECT_TRUE(evaluate.add_sample(check.witness));
    EXPECT_FALSE(evaluate.add_sample(check.witness));
    EXPECT_EQ(evaluate.checked_points(), s.options.samples + 1);
    EXPECT_FALSE(evaluate(g).feasible);
    return;
  }
  GTEST_SKIP() << "no chromosome slipped between the samples";
}

// The verdict alone (a coarse first partition, no witness) is certify_candidate's verdict: on
// random chromosomes of a bundled scene, certified and refused.
TEST(CandidateCertified, AgreesWithCertifyCandidate) {
  const Scene s = bundled("paper_case_1");
  const WorldIndex index(s.problem.world);
  int certified = 0, refused = 0;
  for (const auto& g : chromosomes(3, 3000, 13)) {
    const JointPath path = JointPath::from_genes(s.problem.start, s.problem.goal, g);
    const bool verdict = candidate_certified(s.problem, index, s.options, path);
    ASSERT_EQ(verdict, certify_candidate(s.problem, index, s.options, path).certified);
    ++(verdict ? certified : refused);
  }
  EXPECT_GT(certified, 20);
  EXPECT_GT(refused, 20);
}
