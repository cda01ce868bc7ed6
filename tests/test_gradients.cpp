// Every gradient the structured path search uses, against central finite differences at random
// configurations: link clearances to discs, convex and non-convex polygons (apart, nearly
// touching and overlapping), the arm's Jacobian, and Eq. 9's distance over the free coefficients;
// and the linear path families the searches read paths through (the chromosome's and a chain's),
// and the scaled genes phase 2 steps in (gene_scaling.hpp).
// A difference quotient straddling a kink of the function (where one-sided quotients disagree)
// is not a test of the gradient; such draws are counted and must stay rare.
#include "core/model/arm_jacobian.hpp"
#include "core/model/clearance_gradient.hpp"
#include "core/model/geometry_queries.hpp"
#include "core/path/gene_model.hpp"
#include "core/path/gene_scaling.hpp"
#include "core/path/linear_family.hpp"
#include "core/path/path_search.hpp"
#include "core/path/travel_gradient.hpp"
#include "core/pieces/chain_family.hpp"
#include "core/pieces/hermite_path.hpp"
#include "heptaplan/joint_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;  // relative, against max(1, |gradient|)

using Function = std::function<double(const std::vector<double>&)>;

// Compares gradient with central differences of f at x, Richardson-extrapolated from steps h
// and h / 2 (error of order h^4). Returns false (and checks nothing) when f is not smooth enough
// within the step for that to be trusted: a kink (one-sided quotients that disagree as much at a
// quarter of the step), or quotients at h and h / 2 that disagree by more than the tolerance (a
// jump of the curvature, e.g. where the nearest feature of a nearly touching obstacle changes
// from a vertex to an edge). Distances between nearly touching shapes curve sharply, so the step
// shrinks with `scale`, the distance between the shapes.
bool matches_differences(const Function& f, std::vector<double> x, const std::vector<double>& gradient,
                         const std::string& what, double scale = 1.0) {
  const double h = std::clamp(1e-3 * std::abs(scale), 1e-9, kStep);
  const double f0 = f(x);
  std::vector<double> central(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    auto at = [&](double offset) {
      x[i] = xi + offset;
      const double value = f(x);
      x[i] = xi;
      return value;
    };
    const double up = at(h), down = at(-h), up2 = at(h / 2), down2 = at(-h / 2);
    const double bend = (up - f0) / h - (f0 - down) / h;
    const double bend4 = (at(h / 4) - f0) / (h / 4) - (f0 - at(-h / 4)) / (h / 4);
    const double d1 = (up - down) / (2 * h), d2 = (up2 - down2) / h;
    const double tolerance = kTolerance * std::max(1.0, std::abs(d2));
    if (std::abs(bend) > 1e-3 * std::max(1.0, std::abs(d1)) && std::abs(bend4) > 0.5 * std::abs(bend)) return false;
    if (std::abs(d1 - d2) > tolerance) return false;
    central[i] = (4 * d2 - d1) / 3;
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(gradient[i], central[i], kTolerance * std::max(1.0, std::abs(central[i])))
        << what << " coordinate " << i << " at value " << f0;
  return true;
}

Segment segment_of(const std::vector<double>& x) { return {Vec2(x[0], x[1]), Vec2(x[2], x[3])}; }

std::vector<double> flat(const ClearanceGradient& g) { return {g.da.x(), g.da.y(), g.db.x(), g.db.y()}; }

// A random convex polygon: points on an ellipse at sorted angles, in either winding.
Polygon random_convex(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + static_cast<int>(u(rng) * 6);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * std::numbers::pi * u(rng));
  std::sort(angles.begin(), angles.end());
  const Vec2 centre(u(rng) - 0.5, u(rng) - 0.5);
  const double rx = 0.1 + 0.4 * u(rng), ry = 0.1 + 0.4 * u(rng);
  Polygon p;
  for (double a : angles) p.vertices.push_back(centre + Vec2(rx * std::cos(a), ry * std::sin(a)));
  if (u(rng) < 0.5) std::reverse(p.vertices.begin(), p.vertices.end());
  return p;
}

// A random star-shaped (generally non-convex) polygon about the origin.
Polygon random_star(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 5 + static_cast<int>(u(rng) * 8);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.3 * u(rng)) / n, r = 0.15 + 0.45 * u(rng);
    p.vertices.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// A random link near the origin: its ends within `spread` of the origin.
std::vector<double> random_link(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), u(rng), u(rng)};
}

struct Tally {
  int checked = 0, kinks = 0, overlapping = 0, near = 0, apart = 0;
  void count(double clearance, double radius) {
    const double signed_distance = clearance + radius;
    if (signed_distance < 0)
      ++overlapping;
    else if (signed_distance < 1e-2)
      ++near;
    else
      ++apart;
  }
  void expect_coverage(int trials) const {
    EXPECT_LE(kinks, trials / 50) << "too many draws at kinks";
    EXPECT_GE(checked, trials - trials / 50);
    EXPECT_GE(overlapping, trials / 20) << "overlapping links under-tested";
    EXPECT_GE(near, trials / 100) << "nearly touching links under-tested";
    EXPECT_GE(apart, trials / 20) << "separated links under-tested";
  }
};

// Moves the link x along its contact normal (from g, radius 0) to `gap` from the obstacle.
void slide_near(std::vector<double>& x, const ClearanceGradient& g, double gap) {
  const Vec2 shift = (gap - g.clearance) * (g.da + g.db).normalized();
  for (int i = 0; i < 4; i += 2) x[i] += shift.x(), x[i + 1] += shift.y();
}

// Checks the value against `reference` and the gradient against differences of `gradient_of`.
void check_clearance(const std::function<ClearanceGradient(const Segment&)>& gradient_of,
                     const std::function<double(const Segment&)>& reference, const std::vector<double>& x,
                     double radius, Tally& tally, const std::string& what) {
  const ClearanceGradient g = gradient_of(segment_of(x));
  ASSERT_NEAR(g.clearance, reference(segment_of(x)), 1e-12) << what;
  tally.count(g.clearance, radius);
  const Function f = [&](const std::vector<double>& y) { return gradient_of(segment_of(y)).clearance; };
  if (matches_differences(f, x, flat(g), what, g.clearance + radius))
    ++tally.checked;
  else
    ++tally.kinks;
}

TEST(ClearanceGradient, DiscMatchesSignedDistanceAndDifferences) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const int trials = 3000;
  for (int trial = 0; trial < trials; ++trial) {
    const Circle c{Vec2(u(rng) - 0.5, u(rng) - 0.5), 0.05 + 0.3 * u(rng)};
    const double radius = trial % 2 ? 0.0 : 0.02 * u(rng);
    std::vector<double> x = random_link(rng, 0.8);
    if (trial % 5 == 0) slide_near(x, clearance_gradient(segment_of(x), 0.0, c), 1e-3 * u(rng));  // nearly touching
    check_clearance([&](const Segment& s) { return clearance_gradient(s, radius, c); },
                    [&](const Segment& s) { return signed_distance(s, c) - radius; }, x, radius, tally, "disc");
  }
  tally.expect_coverage(trials);
}

TEST(ClearanceGradient, ConvexPolygonMatchesSignedDistanceAndDifferences) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const int trials = 3000;
  for (int trial = 0; trial < trials; ++trial) {
    const Polygon p = random_convex(rng);
    const double radius = trial % 2 ? 0.0 : 0.02 * u(rng);
    std::vector<double> x = random_link(rng, trial % 3 == 0 ? 0.3 : 0.9);  // a third mostly inside
    if (const ClearanceGradient g = clearance_gradient_convex(segment_of(x), 0.0, p); trial % 5 == 0 && g.clearance > 0)
      slide_near(x, g, 1e-3 * u(rng));  // nearly touching
    check_clearance([&](const Segment& s) { return clearance_gradient_convex(s, radius, p); },
                    [&](const Segment& s) { return signed_distance_convex(s, p) - radius; }, x, radius, tally,
                    "convex");
  }
  tally.expect_coverage(trials);
}

TEST(ClearanceGradient, ACutoffHidesOnlyPiecesAtLeastThatClear) {
  // With a cutoff the result is the same bits, or +infinity where the clearance is >= cutoff;
  // cutoffs below zero too (the least over pieces, once one of them is entered).
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hidden = 0, inside_kept = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Polygon p = random_convex(rng);
    const double radius = trial % 2 ? 0.0 : 0.02 * u(rng), cutoff = 0.15 * u(rng) - 0.05;
    const Segment link = segment_of(random_link(rng, trial % 3 == 0 ? 0.3 : 0.9));
    const ClearanceGradient full = clearance_gradient_convex(link, radius, p);
    const ClearanceGradient cut = clearance_gradient_convex(link, radius, p, cutoff);
    if (std::isinf(cut.clearance)) {
      EXPECT_GE(full.clearance, cutoff) << trial;
      ++hidden;
    } else {
      EXPECT_EQ(cut.clearance, full.clearance) << trial;
      EXPECT_EQ(flat(cut), flat(full)) << trial;
      inside_kept += full.clearance < std::min(cutoff, 0.0);
    }
  }
  EXPECT_GT(hidden, 2000);
  EXPECT_GT(inside_kept, 500) << "links inside the piece with a cutoff below zero went untested";
}

TEST(ClearanceGradient, NonConvexPolygonIsTheLeastOverItsPieces) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  const int trials = 2000;
  const Polygon ell{{{0.42, 0.30}, {0.58, 0.30}, {0.58, 0.36}, {0.48, 0.36}, {0.48, 0.52}, {0.42, 0.52}}};
  for (int trial = 0; trial < trials; ++trial) {
    const Polygon p = trial % 4 == 0 ? ell : random_star(rng);
    const std::vector<Polygon> pieces = triangulate(p);
    const double radius = trial % 2 ? 0.0 : 0.02 * u(rng);
    std::vector<double> x = random_link(rng, 0.7);
    if (trial % 4 == 0)
      for (int i = 0; i < 4; i += 2) x[i] = 0.5 + 0.25 * x[i], x[i + 1] = 0.4 + 0.25 * x[i + 1];
    check_clearance([&](const Segment& s) { return clearance_gradient(s, radius, pieces); },
                    [&](const Segment& s) { return signed_distance(s, pieces) - radius; }, x, radius, tally,
                    "non-convex");
  }
  tally.expect_coverage(trials);
}

// A wrong normal or a wrong weight at a crossing must be caught: the crossing case alone.
TEST(ClearanceGradient, DeepestPointAtACrossingOfTwoEdges) {
  const Polygon square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  // A link entering through the bottom and leaving through the right side, cutting the corner:
  // its deepest point is where the bottom's and the right side's lines cross along it.
  const std::vector<double> x = {0.6, -0.2, 1.3, 0.5};
  const ClearanceGradient g = clearance_gradient_convex(segment_of(x), 0.0, square);
  EXPECT_LT(g.clearance, 0);
  EXPECT_NEAR(g.clearance, signed_distance_convex(segment_of(x), square), 1e-15);
  const Function f = [&](const std::vector<double>& y) {
    return clearance_gradient_convex(segment_of(y), 0.0, square).clearance;
  };
  EXPECT_TRUE(matches_differences(f, x, flat(g), "crossing"));
}

Robot random_robot(std::mt19937_64& rng, int links) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Robot robot;
  robot.base = Vec2(u(rng) - 0.5, u(rng) - 0.5);
  for (int k = 0; k < links; ++k) {
    Link link;
    link.length = 0.05 + 0.3 * u(rng);
    robot.links.push_back(link);
  }
  return robot;
}

TEST(ArmJacobian, PointDerivativesMatchDifferences) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 9;
    const Robot robot = random_robot(rng, n);
    std::vector<double> theta(static_cast<std::size_t>(n));
    for (double& t : theta) t = u(rng);
    std::vector<Vec2> points(theta.size() + 1);
    joint_points(robot, theta, points);
    for (std::size_t j = 0; j <= theta.size(); ++j)
      for (int axis = 0; axis < 2; ++axis) {
        const Function f = [&](const std::vector<double>& t) {
          std::vector<Vec2> p(t.size() + 1);
          joint_points(robot, t, p);
          return p[j][axis];
        };
        std::vector<double> gradient;
        for (std::size_t m = 1; m <= theta.size(); ++m) gradient.push_back(point_derivative(points, j, m)[axis]);
        EXPECT_TRUE(matches_differences(f, theta, gradient, "point " + std::to_string(j)));
      }
  }
}

// The chain rule through the arm: a link's clearance to a disc as a function of all angles.
TEST(ArmJacobian, LinkClearanceOverTheAnglesMatchesDifferences) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi), v(0.0, 1.0);
  int checked = 0;
  const int trials = 500;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 10;
    const Robot robot = random_robot(rng, n);
    const std::size_t k = 1 + static_cast<std::size_t>(trial / 10) % static_cast<std::size_t>(n);  // the link
    const Polygon piece = random_convex(rng);
    std::vector<double> theta(static_cast<std::size_t>(n));
    for (double& t : theta) t = u(rng);
    const Function f = [&](const std::vector<double>& t) {
      std::vector<Vec2> p(t.size() + 1);
      joint_points(robot, t, p);
      return clearance_gradient_convex({p[k - 1], p[k]}, 0.01, piece).clearance;
    };
    std::vector<Vec2> points(theta.size() + 1);
    joint_points(robot, theta, points);
    const ClearanceGradient g = clearance_gradient_convex({points[k - 1], points[k]}, 0.01, piece);
    std::vector<double> gradient(theta.size());
    angle_gradient(points, k, g.da, g.db, gradient);
    if (matches_differences(f, theta, gradient, "link " + std::to_string(k))) ++checked;
  }
  EXPECT_GE(checked, trials - trials / 50);
}

TEST(TravelGradient, DistanceIsTravelDistanceAndGradientMatchesDifferences) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> genes(-100.0, 100.0), angle(-3.0, 3.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double start = angle(rng), goal = angle(rng);
    const double scale = trial % 3 == 0 ? 0.01 : trial % 3 == 1 ? 0.1 : 1.0;
    const std::vector<double> x = {scale * genes(rng), scale * genes(rng)};
    const int intervals = simpson_intervals(trial % 2 ? 101 : 1001);
    const TravelGradient g = travel_distance_gradient(joint_polynomial(start, goal, x[0], x[1]), intervals);
    ASSERT_EQ(g.distance, travel_distance(joint_polynomial(start, goal, x[0], x[1]), intervals));
    const Function f = [&](const std::vector<double>& y) {
      return travel_distance(joint_polynomial(start, goal, y[0], y[1]), intervals);
    };
    EXPECT_TRUE(matches_differences(f, x, {g.d_a6, g.d_a7}, "Eq. 9"));
  }
}

// The search's functions of the genes: the chain rule from the clearances through the arm and
// theta_k(r) = q_k(r) + s6(r) a6_k + s7(r) a7_k, the penalty and Eq. 9's total.
Problem crowded_problem(int links) {
  Problem p;
  std::mt19937_64 rng(7);
  p.robot = random_robot(rng, links);
  p.robot.base = Vec2::Zero();
  for (Link& link : p.robot.links) link.radius = 0.01, link.joint_min = -1.0, link.joint_max = 2.5;
  p.world.circles = {{Vec2(0.3, 0.4), 0.08}, {Vec2(-0.4, 0.2), 0.05}, {Vec2(0.1, -0.5), 0.1}};
  p.world.polygons = {{{{0.42, 0.30}, {0.58, 0.30}, {0.58, 0.36}, {0.48, 0.36}, {0.48, 0.52}, {0.42, 0.52}}},
                      {{{-0.62, 0.45}, {-0.50, 0.40}, {-0.52, 0.55}}},
                      random_star(rng)};
  for (int k = 0; k < links; ++k) p.start.push_back(0.2 + 0.1 * k), p.goal.push_back(1.4 - 0.15 * k);
  return p;
}

struct ContactTally {
  int total = 0, checked = 0, overlapping = 0;
};

// Every stride-th triple nearer than 0.2 at genes: its clearance as contacts() found it, and its
// gradient against differences.
void check_contacts(const GeneModel& model, const std::vector<double>& genes, std::size_t stride, ContactTally& tally) {
  std::vector<GeneModel::Contact> near;
  model.contacts(genes, 0.2, near);
  for (std::size_t c = 0; c < near.size(); c += stride) {
    const GeneModel::Triple t = near[c].triple;
    std::vector<double> gradient(genes.size());
    const double value = model.clearance(genes, t, gradient);
    EXPECT_EQ(value, near[c].clearance);
    const Function f = [&](const std::vector<double>& y) {
      std::vector<double> unused(y.size());
      return model.clearance(y, t, unused);
    };
    ++tally.total;
    tally.overlapping += value < 0;
    tally.checked += matches_differences(f, genes, gradient, "triple", value + 0.01);
  }
}

TEST(GeneModel, ClearancesOverTheGenesMatchDifferences) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  ContactTally tally;
  for (int links : {1, 3, 6}) {
    const Problem problem = crowded_problem(links);
    Options options;
    options.samples = 21;
    const GeneModel model(problem, options, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> genes(2 * problem.start.size());
      for (double& g : genes) g = u(rng);
      check_contacts(model, genes, 7, tally);
    }
  }
  EXPECT_GE(tally.total, 100);
  EXPECT_GE(tally.overlapping, 10);
  EXPECT_GE(tally.checked, tally.total - tally.total / 50);
}

TEST(GeneModel, PenaltyAndDistanceOverTheGenesMatchDifferences) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  int checked = 0, positive = 0;
  const int trials = 60;
  for (int trial = 0; trial < trials; ++trial) {
    const Problem problem = crowded_problem(1 + trial % 6);
    Options options;
    options.samples = 11 + trial % 3;
    const GeneModel model(problem, options, 1.0);
    std::vector<double> genes(2 * problem.start.size());
    for (double& g : genes) g = u(rng);
    std::vector<double> gradient(genes.size());
    double worst = 0.0;
    const double value = model.penalty(genes, 0.05, 0.02, worst, gradient);
    positive += value > 0;
    const Function penalty = [&](const std::vector<double>& y) {
      double unused = 0.0;
      return model.penalty(y, 0.05, 0.02, unused, {});
    };
    checked += matches_differences(penalty, genes, gradient, "penalty");
    const double distance = model.distance(genes, gradient);
    double sum = 0.0;
    const JointPath path = chromosome::decode(problem, genes);
    for (const Coefficients& c : path.joints()) sum += travel_distance(c, simpson_intervals(options.samples));
    EXPECT_EQ(distance, sum);
    const Function eq9 = [&](const std::vector<double>& y) { return model.distance(y, {}); };
    EXPECT_TRUE(matches_differences(eq9, genes, gradient, "Eq. 9"));
  }
  EXPECT_GE(positive, trials / 2);
  EXPECT_GE(checked, trials - trials / 10);
}

TEST(GeneModel, APenaltyThatGivesUpAnswersOnlyWhetherItIsBelowTheBound) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-20.0, 20.0), share(0.0, 1.5);
  int cut = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Problem problem = crowded_problem(1 + trial % 6);
    Options options;
    options.samples = 21;
    const GeneModel model(problem, options, 1.0);
    std::vector<double> genes(2 * problem.start.size());
    for (double& g : genes) g = u(rng);
    double worst = 0.0;
    const double full = model.penalty(genes, 0.05, 0.02, worst, {});
    if (full == 0.0) continue;
    const double bound = share(rng) * full;
    const double early = model.penalty(genes, 0.05, 0.02, worst, {}, bound);
    EXPECT_EQ(early < bound, full < bound) << "trial " << trial;
    EXPECT_LE(early, full);
    if (bound >= full) {
      EXPECT_EQ(early, full) << "below the bound it is the whole sum, to the bit";
    }
    cut += early < full;
    // With a gradient it never gives up.
    std::vector<double> gradient(genes.size());
    EXPECT_EQ(model.penalty(genes, 0.05, 0.02, worst, gradient, 0.0), full);
  }
  EXPECT_GT(cut, 10) << "the bound ended some sums early";
}

// A chain of pieces through random interior knots between problem's start and goal (at rest).
std::vector<Knot> random_chain(const Problem& problem, std::mt19937_64& rng, int interior) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> r{0.0};
  for (int i = 0; i < interior; ++i) r.push_back(r.back() + 0.3 + u(rng));
  r.push_back(r.back() + 0.3 + u(rng));
  for (double& x : r) x /= r.back();
  r.back() = 1.0;
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < r.size(); ++i) {
    Knot knot{r[i], {}};
    for (std::size_t k = 0; k < problem.start.size(); ++k) {
      const bool end = i == 0 || i + 1 == r.size();
      const double angle = i == 0 ? problem.start[k] : i + 1 == r.size() ? problem.goal[k] : -0.5 + 2.5 * u(rng);
      knot.joints.push_back({angle, end ? 0.0 : 4 * u(rng) - 2, end ? 0.0 : 20 * u(rng) - 10, 100 * u(rng) - 50});
    }
    knots.push_back(std::move(knot));
  }
  return knots;
}

// base + sum of genes x shapes, the family's own reading of a path, against the path it decodes.
void expect_rebuilds_decoded_path(const LinearFamily& family, const std::vector<double>& genes, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const JointPath path = family.decode(genes);
  const std::size_t m = family.genes_per_joint();
  for (int trial = 0; trial < 40; ++trial) {
    const double r = trial == 0 ? 0.0 : trial == 1 ? 1.0 : u(rng);
    for (int d = 0; d <= 3; ++d) {
      const ShapeRow shapes = family.shapes(r, d);
      ASSERT_LE(shapes.first + shapes.count, m);
      for (std::size_t k = 0; k < family.dof(); ++k) {
        double value = family.base(k, r, d);
        for (std::size_t j = 0; j < shapes.count; ++j) value += genes[k * m + shapes.first + j] * shapes.value[j];
        const double expected = path.value(static_cast<int>(k), r, d);
        EXPECT_NEAR(value, expected, 1e-9 * std::max(1.0, std::abs(expected))) << "r " << r << " d " << d;
      }
    }
  }
}

TEST(LinearFamily, ChromosomeRebuildsItsPathAndItsAnglesToTheBit) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  const Problem problem = crowded_problem(4);
  const Options options;
  const auto family = chromosome_family(problem, options);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> genes(family->genes());
    for (double& g : genes) g = u(rng);
    expect_rebuilds_decoded_path(*family, genes, rng);
    const GeneModel model(problem, options, 1.0);
    for (std::size_t i = 0; i < model.samples(); i += 7)
      for (std::size_t k = 0; k < 4; ++k) {
        const double r = static_cast<double>(i) / (model.samples() - 1);
        EXPECT_EQ(model.angle(genes, i, k), chromosome::angle(chromosome::basis_at(r), problem, genes, k));
      }
  }
}

TEST(LinearFamily, ChainRebuildsItsPathAndMovesItsKnotsByTheGenes) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t free = 1; free <= 4; ++free) {
    const Problem problem = crowded_problem(static_cast<int>(free) + 1);
    const std::vector<Knot> knots = random_chain(problem, rng, static_cast<int>(free));
    const auto family = chain_family(knots, 101, free);
    ASSERT_EQ(family->genes_per_joint(), free * (knots.size() - 2));
    std::vector<double> genes(family->genes(), 0.0);
    const JointPath chain = hermite_path(knots);
    for (int k = 0; k < chain.dof(); ++k)
      for (double r : {0.1, 0.5, 0.9}) EXPECT_EQ(family->decode(genes).value(k, r), chain.value(k, r));
    for (double& g : genes) g = u(rng);
    expect_rebuilds_decoded_path(*family, genes, rng);
    // Gene (knot i, derivative d) moves that derivative at the knot by gene / unit^d, where
    // unit is the mean length of the knot's pieces; the others stay.
    const JointPath moved = family->decode(genes);
    const std::size_t m = family->genes_per_joint();
    for (std::size_t i = 1; i + 1 < knots.size(); ++i) {
      const double unit = 0.5 * (knots[i + 1].r - knots[i - 1].r);
      for (std::size_t k = 0; k < problem.start.size(); ++k)
        for (std::size_t d = 0; d < 4; ++d) {
          const double change =
              d < free ? genes[k * m + free * (i - 1) + d] / std::pow(unit, static_cast<double>(d)) : 0.0;
          const double expected = knots[i].joints[k][d] + change;
          EXPECT_NEAR(moved.value(static_cast<int>(k), knots[i].r, static_cast<int>(d)), expected,
                      1e-8 * std::max(1.0, std::abs(expected)));
        }
    }
  }
}

TEST(LinearFamily, AChainsPinnedKnotsStayWhereTheyAre) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Problem problem = crowded_problem(3);
  for (std::size_t free = 1; free <= 4; ++free) {
    const std::vector<Knot> knots = random_chain(problem, rng, 3);
    const auto family = chain_family(knots, 101, free, {false, false, true});
    ASSERT_EQ(family->genes_per_joint(), 2 * free);
    std::vector<double> genes(family->genes());
    for (double& g : genes) g = u(rng);
    expect_rebuilds_decoded_path(*family, genes, rng);
    const JointPath moved = family->decode(genes);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(moved.value(k, knots[2].r), knots[2].joints[static_cast<std::size_t>(k)][0]);
      EXPECT_NE(moved.value(k, knots[1].r), knots[1].joints[static_cast<std::size_t>(k)][0]);
    }
  }
}

TEST(LinearFamily, ChainDistanceIsEq9OfItsPathAndMatchesDifferences) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 12; ++trial) {
    const Problem problem = crowded_problem(1 + trial % 4);
    const int samples = 21 + 10 * (trial % 3);
    const auto family = chain_family(random_chain(problem, rng, 1 + trial % 3), samples, 1 + trial % 4);
    std::vector<double> genes(family->genes());
    for (double& g : genes) g = u(rng);
    std::vector<double> gradient(genes.size());
    const double value = family->distance(genes, gradient);
    const JointPath path = family->decode(genes);
    double eq9 = 0.0;
    for (int k = 0; k < path.dof(); ++k) eq9 += travel_distance(path, k, simpson_intervals(samples));
    EXPECT_NEAR(value, eq9, 1e-12 * eq9);
    const Function f = [&](const std::vector<double>& y) { return family->distance(y, {}); };
    EXPECT_TRUE(matches_differences(f, genes, gradient, "chain Eq. 9"));
  }
}

TEST(GeneModel, ChainClearancesAndPenaltyMatchDifferences) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  ContactTally tally;
  int penalties = 0;
  for (int links : {2, 3, 5}) {
    const Problem problem = crowded_problem(links);
    Options options;
    options.samples = 21;
    for (int trial = 0; trial < 6; ++trial) {
      const GeneModel model(problem, options, 1.0, chain_family(random_chain(problem, rng, 2), 21, 1 + trial % 4));
      std::vector<double> genes(model.genes());
      for (double& g : genes) g = u(rng);
      check_contacts(model, genes, 5, tally);
      std::vector<double> gradient(genes.size());
      double worst = 0.0;
      if (model.penalty(genes, 0.05, 0.02, worst, gradient) > 0) {
        const Function penalty = [&](const std::vector<double>& y) {
          double unused = 0.0;
          return model.penalty(y, 0.05, 0.02, unused, {});
        };
        penalties += matches_differences(penalty, genes, gradient, "chain penalty");
      }
    }
  }
  EXPECT_GE(tally.total, 50);
  EXPECT_GE(tally.overlapping, 5);
  EXPECT_GE(tally.checked, tally.total - tally.total / 20);
  EXPECT_GE(penalties, 10);
}

}  // namespace

namespace {

// Eq. 9's Hessian over the scaled genes u (g = M u), by second differences of the family's own
// distance, where every joint stands still (start = goal, genes zero): the identity.
void expect_identity_hessian_where_still(const LinearFamily& family) {
  const GeneScaling scaling(family);
  const std::size_t n = family.genes();
  auto f = [&](const std::vector<double>& u) {
    std::vector<double> g(n);
    scaling.to_genes(u, g);
    return family.distance(g, {});
  };
  const double h = 1e-3;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> pp(n, 0.0), pm(n, 0.0), mp(n, 0.0), mm(n, 0.0);
      pp[i] += h, pp[j] += h, pm[i] += h, pm[j] -= h, mp[i] -= h, mp[j] += h, mm[i] -= h, mm[j] -= h;
      const double second = (f(pp) - f(pm) - f(mp) + f(mm)) / (4 * h * h);
      EXPECT_NEAR(second, i == j ? 1.0 : 0.0, 2e-3) << "u " << i << ", " << j;
    }
}

}  // namespace

TEST(GeneScaling, MakesEq9sHessianTheIdentityWhereTheJointsStandStill) {
  Problem problem = crowded_problem(3);
  problem.goal = problem.start;
  Options options;
  expect_identity_hessian_where_still(*chromosome_family(problem, options));
  // A chain standing still, every knot at the same two angles: its genes move the two interior
  // knots' angles and derivatives.
  for (std::size_t free = 1; free <= 4; ++free) {
    std::vector<Knot> knots;
    for (double r : {0.0, 0.3, 0.55, 1.0}) knots.push_back({r, {{0.4, 0, 0, 0}, {1.1, 0, 0, 0}}});
    expect_identity_hessian_where_still(*chain_family(knots, 201, free));
  }
}

// The structured search works the chromosome's scaling out once per process and reuses it for
// every problem (structured_search.cpp): that holds only while it does not depend on the problem.
TEST(GeneScaling, TheChromosomesScalingIsTheSameForEveryProblem) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Options options;
  const Problem first = crowded_problem(3);
  const GeneScaling once(*chromosome_family(first, options));
  for (int links : {1, 3, 6}) {
    Problem problem = crowded_problem(links);
    for (double& q : problem.goal) q += 0.7 * u(rng);
    const auto family = chromosome_family(problem, options);
    const GeneScaling fresh(*family), reused = once.with_dof(static_cast<std::size_t>(links));
    ASSERT_EQ(reused.genes(), fresh.genes());
    std::vector<double> x(fresh.genes()), a(fresh.genes()), b(fresh.genes());
    for (double& v : x) v = u(rng);
    fresh.to_genes(x, a), reused.to_genes(x, b);
    EXPECT_EQ(a, b) << links;
    fresh.to_scaled(x, a), reused.to_scaled(x, b);
    EXPECT_EQ(a, b) << links;
  }
}

TEST(GeneScaling, MapsGenesRowsAndTheGeneRangeAsOneLinearMap) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Problem problem = crowded_problem(3);
  const Options options;
  const auto chromosome = chromosome_family(problem, options);
  const auto chain = chain_family(random_chain(problem, rng, 2), 101, 3);
  for (const LinearFamily* family : {chromosome.get(), chain.get()}) {
    const GeneScaling scaling(*family);
    const std::size_t n = family->genes();
    ASSERT_EQ(scaling.genes(), n);
    std::vector<double> x(n), g(n), back(n), a(n), du(n);
    for (double& v : x) v = u(rng);
    for (double& v : a) v = u(rng);
    scaling.to_genes(x, g);
    scaling.to_scaled(g, back);
    for (std::size_t j = 0; j < n; ++j) EXPECT_NEAR(back[j], x[j], 1e-9 * (1 + std::abs(x[j])));
    // A linear function a . g of the genes, read over u: (a M) . u.
    scaling.row_to_scaled(a, du);
    double over_g = 0.0, over_u = 0.0;
    for (std::size_t j = 0; j < n; ++j) over_g += a[j] * g[j], over_u += du[j] * x[j];
    EXPECT_NEAR(over_u, over_g, 1e-9 * (1 + std::abs(over_g)));
    for (std::size_t j = 0; j < n; ++j) {
      scaling.gene_row(j, du);
      double gj = 0.0;
      for (std::size_t c = 0; c < n; ++c) gj += du[c] * x[c];
      EXPECT_NEAR(gj, g[j], 1e-9 * (1 + std::abs(g[j])));
    }
  }
}
