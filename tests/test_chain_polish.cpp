// The polish of a chain of pieces (structured_polish over chain_family.hpp's family): from a
// chain through a needless detour it finds a shorter path, certified, with no derivative above
// its cap anywhere, and the same twice; where the caps bind, the polish without them exceeds
// them and with them keeps them, shorter than the chain yet.
#include "core/path/path_search.hpp"
#include "core/path/structured_search.hpp"
#include "core/pieces/chain_family.hpp"
#include "core/pieces/hermite_path.hpp"
#include "heptaplan/io/scene.hpp"
#include "test_texts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace heptaplan;

namespace {

double eq9(const JointPath& path, int samples) {
  double total = 0.0;
  for (int k = 0; k < path.dof(); ++k) total += travel_distance(path, k, simpson_intervals(samples));
  return total;
}

// Start, a detour by `off` from the straight quintic at r = 0.5 (crossed with the quintic's
// velocity, or the segment's, and the quintic's jerk), goal.
std::vector<Knot> detour(const Problem& p, double off, bool quintic) {
  std::vector<Knot> knots{{0.0, {}}, {0.5, {}}, {1.0, {}}};
  for (std::size_t k = 0; k < p.start.size(); ++k) {
    const double move = p.goal[k] - p.start[k];
    knots[0].joints.push_back({p.start[k], 0, 0, 0});
    knots[1].joints.push_back(
        {p.start[k] + 0.5 * move + (k == 1 ? off : -off), (quintic ? 1.875 : 1.0) * move, 0, quintic ? -30 * move : 0});
    knots[2].joints.push_back({p.goal[k], 0, 0, 0});
  }
  return knots;
}

// The chain's own peaks: caps it meets, bound where it reaches them.
DerivativeCaps own_peaks(const JointPath& path) {
  DerivativeCaps caps;
  for (int k = 0; k < path.dof(); ++k) caps.push_back({path.peak(k, 1), path.peak(k, 2), path.peak(k, 3)});
  return caps;
}

bool within(const JointPath& path, const DerivativeCaps& caps) {
  for (int k = 0; k < path.dof(); ++k)
    for (int d = 1; d <= 3; ++d)
      if (path.peak(k, d) > caps[static_cast<std::size_t>(k)][static_cast<std::size_t>(d - 1)] * (1 + 1e-9))
        return false;
  return true;
}

}  // namespace

TEST(ChainPolish, ShortensADetourCertifiedWithinEveryCapEverywhere) {
  const Scene scene = parse_scene(test_texts::kThreeLinks, "t.yaml");
  const Problem& problem = scene.problem;
  const Options& options = scene.options;
  const WorldIndex index(problem.world, problem.robot);
  int shortened = 0;
  for (double off : {0.3, 0.5, 0.7}) {
    const std::vector<Knot> knots = detour(problem, off, false);
    const JointPath chain = hermite_path(knots);
    ASSERT_TRUE(certify_candidate(problem, index, options, chain).certified) << off;
    const DerivativeCaps caps = own_peaks(chain);
    const PathSearchResult polished =
        structured_polish(problem, index, options, chain_family(knots, options.samples, 4), caps);
    ASSERT_TRUE(polished.found) << off;
    ASSERT_EQ(polished.path.pieces.size(), 2u);
    EXPECT_TRUE(certify_candidate(problem, index, options, polished.path).certified) << off;
    EXPECT_TRUE(within(polished.path, caps)) << off;
    shortened += eq9(polished.path, options.samples) < 0.95 * eq9(chain, options.samples);
    const PathSearchResult again =
        structured_polish(problem, index, options, chain_family(knots, options.samples, 4), caps);
    EXPECT_EQ(again.path.pieces[1].joints, polished.path.pieces[1].joints) << off;
  }
  EXPECT_EQ(shortened, 3);
}

TEST(ChainPolish, TheCapsBindWhereTheShortestPathIsFaster) {
  const Scene scene = parse_scene(test_texts::kThreeLinks, "t.yaml");
  const Problem& problem = scene.problem;
  const Options& options = scene.options;
  const WorldIndex index(problem.world, problem.robot);
  // Near the quintic: Eq. 9's shortest path starts and stops harder than the quintic does.
  const std::vector<Knot> knots = detour(problem, 0.05, true);
  const JointPath chain = hermite_path(knots);
  const DerivativeCaps caps = own_peaks(chain);
  const PathSearchResult free = structured_polish(problem, index, options, chain_family(knots, options.samples, 4));
  ASSERT_TRUE(free.found);
  EXPECT_FALSE(within(free.path, caps));
  const PathSearchResult capped =
      structured_polish(problem, index, options, chain_family(knots, options.samples, 4), caps);
  ASSERT_TRUE(capped.found);
  EXPECT_TRUE(within(capped.path, caps));
  EXPECT_TRUE(certify_candidate(problem, index, options, capped.path).certified);
  EXPECT_LT(eq9(capped.path, options.samples), eq9(chain, options.samples));
  EXPECT_LT(eq9(free.path, options.samples), eq9(capped.path, options.samples));
}
