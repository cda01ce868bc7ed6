// The torque certificate: interval arithmetic against point evaluations, the interval and
// dual-interval Newton-Euler against the double one (and its finite differences), the torque
// enclosure of a path, and certify_torque against dense sampling, closed forms and
// constructed cases.
#include "core/certify/torque_certificate.hpp"
#include "core/certify/torque_enclosure.hpp"

#include "core/math/dual.hpp"
#include "core/math/interval.hpp"
#include "core/model/dynamics.hpp"
#include "core/model/newton_euler.hpp"
#include "core/timing/time_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace heptaplan;
using dual::Dual;
using interval::Interval;

namespace {

constexpr double pi = std::numbers::pi;

Robot paper_robot(Vec2 gravity = Vec2::Zero()) {
  Robot r;
  r.gravity = gravity;
  const double torque[3] = {30, 25, 25}, length[3] = {0.3, 0.3, 0.2}, mass[3] = {3, 3, 2};
  for (int k = 0; k < 3; ++k)
    r.links.push_back(Link{.length = length[k],
                           .mass = mass[k],
                           .max_torque = torque[k],
                           .inertia = mass[k] * length[k] * length[k] / 12});
  return r;
}

JointPath random_path(std::mt19937_64& rng, int dof = 3) {
  std::uniform_real_distribution<double> gene(-60.0, 60.0), angle(0.5, 5.5);
  std::vector<double> start(dof), goal(dof), genes(2 * dof);
  for (double& x : start) x = angle(rng);
  for (double& x : goal) x = angle(rng);
  for (double& x : genes) x = gene(rng);
  return JointPath::from_genes(start, goal, genes);
}

// tau(r; T) by the ordinary inverse dynamics, gravity included.
std::vector<double> torque(const Robot& robot, const JointPath& path, double t, double r) {
  const std::size_t n = robot.links.size();
  std::vector<double> q(n), qd(n), qdd(n), tau(n);
  path.evaluate(r, 0, q);
  path.evaluate(r, 1, qd);
  path.evaluate(r, 2, qdd);
  for (std::size_t k = 0; k < n; ++k) qd[k] /= t, qdd[k] /= t * t;
  inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
  return tau;
}

struct Worst {
  double ratio = 0.0, r = 0.0;
  int joint = 0;
};

// max_k |tau_k| / max_torque_k over n + 1 evenly spaced points.
Worst dense_worst(const Robot& robot, const JointPath& path, double t, int n) {
  Worst w;
  for (int i = 0; i <= n; ++i) {
    const double r = double(i) / n;
    const std::vector<double> tau = torque(robot, path, t, r);
    for (std::size_t k = 0; k < tau.size(); ++k)
      if (const double x = std::abs(tau[k]) / robot.links[k].max_torque; x > w.ratio) w = {x, r, int(k)};
  }
  return w;
}

// The true max of |tau_k| per joint: dense samples, then every dense local maximum near the
// top refined by golden-section search on a bracket of two sample spacings.
std::vector<double> true_peaks(const Robot& robot, const JointPath& path, double t, int n = 200'000) {
  const std::size_t dof = robot.links.size();
  std::vector<std::vector<double>> f(dof, std::vector<double>(n + 1));
  for (int i = 0; i <= n; ++i) {
    const std::vector<double> tau = torque(robot, path, t, double(i) / n);
    for (std::size_t k = 0; k < dof; ++k) f[k][i] = std::abs(tau[k]);
  }
  std::vector<double> peak(dof, 0.0);
  for (std::size_t k = 0; k < dof; ++k) {
    const double top = *std::max_element(f[k].begin(), f[k].end());
    for (int i = 0; i <= n; ++i) {
      const bool local = (i == 0 || f[k][i] >= f[k][i - 1]) && (i == n || f[k][i] >= f[k][i + 1]);
      if (!local || f[k][i] < top * (1 - 1e-6)) continue;
      double lo = std::max(0.0, (i - 1.0) / n), hi = std::min(1.0, (i + 1.0) / n);
      auto g = [&](double r) { return std::abs(torque(robot, path, t, r)[k]); };
      peak[k] = std::max({peak[k], f[k][i], g(lo), g(hi)});
      const double phi = 0.5 * (std::sqrt(5.0) - 1);
      for (int it = 0; it < 100; ++it) {
        const double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        const double g1 = g(x1), g2 = g(x2);
        peak[k] = std::max({peak[k], g1, g2});
        (g1 >= g2 ? hi : lo) = g1 >= g2 ? x2 : x1;
      }
    }
  }
  return peak;
}

// The shortest T with |A u + G| <= max_torque (1 - kLimitMargin) at every point, u = 1/T^2:
// what the grid solver does, on any set of points.
double binding_duration(const Robot& robot, const JointPath& path, const std::vector<double>& points) {
  const std::size_t n = robot.links.size();
  std::vector<double> q(n), qd(n), qdd(n), zero(n, 0.0), a(n), g(n);
  double u = INFINITY;
  for (double r : points) {
    path.evaluate(r, 0, q);
    path.evaluate(r, 1, qd);
    path.evaluate(r, 2, qdd);
    inverse_dynamics(robot, q, qd, qdd, Vec2::Zero(), a);
    inverse_dynamics(robot, q, zero, zero, robot.gravity, g);
    for (std::size_t k = 0; k < n; ++k) {
      const double limit = robot.links[k].max_torque * (1 - kLimitMargin);
      if (a[k] != 0) u = std::min(u, ((a[k] > 0 ? limit : -limit) - g[k]) / a[k]);
    }
  }
  return 1 / std::sqrt(u);
}

std::vector<double> grid() {
  std::vector<double> r(kTorqueGrid);
  for (int j = 0; j < kTorqueGrid; ++j) r[j] = double(j) / (kTorqueGrid - 1);
  return r;
}

// Where the certificate says the limit fails, it must fail by the ordinary inverse dynamics.
void expect_real_violation(const Robot& robot, const JointPath& path, double t, double margin,
                           const TorqueCertificate& c) {
  ASSERT_EQ(c.verdict, Verdict::violated);
  const double tau = torque(robot, path, t, c.witness)[c.joint];
  EXPECT_GT(std::abs(tau), robot.links[c.joint].max_torque * (1 - margin)) << "witness r = " << c.witness;
}

Robot random_robot(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(0, 1);
  Robot robot;
  robot.gravity = u(rng) < 0.5 ? Vec2(0, -9.81) : Vec2(3 * u(rng) - 1.5, 2 * u(rng) - 1);
  for (std::size_t k = 0; k < n; ++k)
    robot.links.push_back(
        Link{.length = 0.1 + u(rng), .mass = 0.5 + 3 * u(rng), .com = u(rng), .inertia = 0.1 * u(rng)});
  return robot;
}

// The generic Newton-Euler on scalar S, with scratch of its own.
template <class S>
std::vector<S> torques(const Robot& robot, const std::vector<S>& q, const std::vector<S>& qd,
                       const std::vector<S>& qdd) {
  std::vector<S> tau(q.size());
  std::vector<NewtonEulerLink<S>> links(q.size());
  newton_euler<S>(robot, q, qd, qdd, robot.gravity, tau, links);
  return tau;
}

}  // namespace

// ---- interval arithmetic ----

TEST(Interval, ArithmeticEnclosesPointEvaluations) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1), mag(-6, 3);
  auto random_interval = [&] {
    const double c = (u(rng) - 0.5) * std::pow(10.0, mag(rng)), w = u(rng) < 0.2 ? 0.0 : std::pow(10.0, mag(rng));
    return Interval(c - w * u(rng), c + w * u(rng));
  };
  auto inside = [&](Interval x) { return x.lo + (x.hi - x.lo) * u(rng); };
  for (int i = 0; i < 20000; ++i) {
    const Interval x = random_interval(), y = random_interval();
    const double s = (u(rng) - 0.5) * 10, p = u(rng) * 10 + 1e-3;
    for (int j = 0; j < 5; ++j) {
      const double a = j == 0 ? x.lo : j == 1 ? x.hi : inside(x), b = j == 0 ? y.hi : inside(y);
      EXPECT_TRUE((x + y).contains(a + b));
      EXPECT_TRUE((x - y).contains(a - b));
      EXPECT_TRUE((x * y).contains(a * b));
      EXPECT_TRUE((-x).contains(-a));
      EXPECT_TRUE((x - s).contains(a - s));
      EXPECT_TRUE((s * x).contains(s * a));
      EXPECT_TRUE((x / p).contains(a / p));
      EXPECT_TRUE(sqr(x).contains(a * a));
      // Outward rounding: the ends enclose the exact result, not just its rounded value
      // (long double carries 11 more bits, enough to see a rounding in the wrong direction).
      using L = long double;
      const L sum = L(a) + L(b), product = L(a) * L(b);
      EXPECT_TRUE(L((x + y).lo) <= sum && sum <= L((x + y).hi));
      EXPECT_TRUE(L((x * y).lo) <= product && product <= L((x * y).hi));
      EXPECT_TRUE(L(sqr(x).hi) >= L(a) * L(a));
    }
    // Tight: the ends of x * y are products of ends, up to the outward ulps.
    const double ends[4] = {x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi};
    const Interval xy = x * y;
    EXPECT_LE(xy.hi - *std::max_element(ends, ends + 4), 1e-15 * xy.mag() + 1e-300);
    EXPECT_GE(sqr(x).lo, 0.0);
  }
  EXPECT_EQ(sqr(Interval(-2, 1)).hi, interval::up(4.0));
  EXPECT_LT(sqr(Interval(-2, 1)).lo, 1e-300);
}

TEST(Interval, SinAndCosHaveTheExactRangeAcrossMultiplesOfHalfPi) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = -12; k <= 12; ++k)
    for (double half : {0.0, 1e-12, 1e-6, 1e-3, 0.1, 0.7, 1.6, 3.0}) {
      const double c = k * pi / 2 + (u(rng) - 0.5) * half;
      const Interval x(c - half, c + half + half * u(rng));
      const Interval s = sin(x), co = cos(x);
      double smin = 2, smax = -2, cmin = 2, cmax = -2;
      for (int i = 0; i <= 2000; ++i) {
        const double r = i == 2000 ? k * pi / 2 : std::min(x.hi, x.lo + (x.hi - x.lo) * i / 1999.0);
        if (!x.contains(r)) continue;
        const double sr = std::sin(r), cr = std::cos(r);
        EXPECT_TRUE(s.contains(sr)) << "sin " << r << " in [" << x.lo << ", " << x.hi << "]";
        EXPECT_TRUE(co.contains(cr)) << "cos " << r << " in [" << x.lo << ", " << x.hi << "]";
        smin = std::min(smin, sr), smax = std::max(smax, sr), cmin = std::min(cmin, cr), cmax = std::max(cmax, cr);
      }
      // No wider than the sampled range plus the sampling gap (spacing^2 / 2 near an extreme).
      const double gap = std::pow((x.hi - x.lo) / 1999.0, 2) + 1e-15;
      EXPECT_LE(s.hi - smax, gap);
      EXPECT_LE(smin - s.lo, gap);
      EXPECT_LE(co.hi - cmax, gap);
      EXPECT_LE(cmin - co.lo, gap);
    }
  EXPECT_EQ(sin(Interval(0.0, 7.0)).lo, -1.0);
  EXPECT_EQ(cos(Interval(-0.1, 0.1)).hi, 1.0);
  EXPECT_EQ(cos(Interval(3.0, 3.3)).lo, -1.0);
  EXPECT_LT(sin(Interval(0.1, 0.2)).hi, std::sin(0.2) + 1e-15);
}

// sin_cos gives both of sin and cos to the bit, for intervals and for dual numbers over them
// (Newton-Euler's enclosures use it, and every certificate depends on those bits), wide, narrow,
// reversed (NaN) and exact intervals alike.
TEST(Interval, SinCosIsSinAndCosToTheBit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> centre(-40.0, 40.0), width(0.0, 1.0), deriv(-3.0, 3.0);
  auto same = [](Interval a, Interval b) { return a.lo == b.lo && a.hi == b.hi; };
  for (int i = 0; i < 20000; ++i) {
    const double c = centre(rng), w = i % 5 == 0 ? 0.0 : std::pow(width(rng), 4) * 8.0;
    const Interval x(c - w, c + w * width(rng));
    const auto [s, co] = interval::sin_cos(x);
    ASSERT_TRUE(same(s, sin(x)) && same(co, cos(x))) << "[" << x.lo << ", " << x.hi << "]";
    const dual::Dual<Interval> d{x, Interval(deriv(rng), deriv(rng) + 1.0)};
    const auto [ds, dc] = dual::sin_cos(d);
    const dual::Dual<Interval> es = sin(d), ec = cos(d);
    ASSERT_TRUE(same(ds.v, es.v) && same(ds.d, es.d) && same(dc.v, ec.v) && same(dc.d, ec.d)) << i;
  }
  const Interval nan(1.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(same(interval::sin_cos(nan).sin, sin(nan)) && same(interval::sin_cos(nan).cos, cos(nan)));
}

// ---- the generic Newton-Euler ----

TEST(GenericNewtonEuler, PointIntervalsEncloseInverseDynamicsTightly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = trial % 50 == 49 ? 20 : 1 + trial % 6;
    const Robot robot = random_robot(rng, n);
    std::vector<double> q(n), qd(n), qdd(n), tau(n);
    for (std::size_t k = 0; k < n; ++k) q[k] = 12 * u(rng) - 6, qd[k] = 6 * u(rng) - 3, qdd[k] = 20 * u(rng) - 10;
    inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
    std::vector<Interval> iq(n), iqd(n), iqdd(n);
    for (std::size_t k = 0; k < n; ++k) iq[k] = Interval(q[k]), iqd[k] = Interval(qd[k]), iqdd[k] = Interval(qdd[k]);
    const std::vector<Interval> itau = torques(robot, iq, iqd, iqdd);
    double scale = 1.0;
    for (double x : tau) scale = std::max(scale, std::abs(x));
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_TRUE(Interval(itau[k].lo - 1e-12 * scale, itau[k].hi + 1e-12 * scale).contains(tau[k]));
      EXPECT_LT(itau[k].hi - itau[k].lo, 1e-12 * scale * double(n));  // rounding grows with n
    }
  }
}

TEST(GenericNewtonEuler, IntervalAndDualEncloseTheDoubleOnASegmentOfStates) {
  // States x(t) = x0 + t dx, |t| <= h: the interval instantiation over the box around the
  // segment must contain the double one at every sampled t, the dual one (seeded with dx)
  // its t-derivative as well.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  using interval::down, interval::up;
  const double range[3] = {6.0, 3.0, 10.0};  // angles, rates, accelerations
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + trial % 7;
    const Robot robot = random_robot(rng, n);
    const double h = std::pow(10.0, -6 + 5 * u(rng));
    std::vector<double> x0[3], dx[3];
    std::vector<Interval> box[3];
    std::vector<Dual<Interval>> seeded[3];
    for (int j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < n; ++k) {
        x0[j].push_back(range[j] * (2 * u(rng) - 1));
        dx[j].push_back(range[j] * (2 * u(rng) - 1));
        const double reach = up(h * std::abs(dx[j][k]));
        box[j].emplace_back(down(x0[j][k] - reach), up(x0[j][k] + reach));
        seeded[j].push_back({box[j][k], Interval(dx[j][k])});
      }
    auto torques_at = [&](double t) {
      std::vector<double> x[3];
      for (int j = 0; j < 3; ++j)
        for (std::size_t k = 0; k < n; ++k) x[j].push_back(x0[j][k] + t * dx[j][k]);
      return torques(robot, x[0], x[1], x[2]);
    };
    const std::vector<Interval> value = torques(robot, box[0], box[1], box[2]);
    const std::vector<Dual<Interval>> both = torques(robot, seeded[0], seeded[1], seeded[2]);
    for (int i = 0; i <= 20; ++i) {
      const double t = h * (i / 10.0 - 1), e = 1e-4;
      const std::vector<double> tau = torques_at(t), ahead = torques_at(t + e), behind = torques_at(t - e);
      for (std::size_t k = 0; k < n; ++k) {
        const double fd = (ahead[k] - behind[k]) / (2 * e);
        const double slack = 1e-12 * (1 + std::abs(tau[k])), fd_slack = 1e-6 * (1 + std::abs(fd) + std::abs(tau[k]));
        EXPECT_TRUE(Interval(value[k].lo - slack, value[k].hi + slack).contains(tau[k])) << "trial " << trial;
        EXPECT_TRUE(Interval(both[k].v.lo - slack, both[k].v.hi + slack).contains(tau[k])) << "trial " << trial;
        EXPECT_TRUE(Interval(both[k].d.lo - fd_slack, both[k].d.hi + fd_slack).contains(fd)) << "trial " << trial;
      }
    }
  }
}

TEST(EncloseTorque, RateAtADegenerateIntervalMatchesFiniteDifferences) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = 0.5 + 3 * u(rng), r = 0.01 + 0.98 * u(rng), d = 1e-3;
    std::vector<Interval> mid(3), rate(3), value(3);
    TorqueEncloser(robot, path, t).enclose(r, r, mid, rate, value);
    const auto f2 = torque(robot, path, t, r + 2 * d), f1 = torque(robot, path, t, r + d),
               b1 = torque(robot, path, t, r - d), b2 = torque(robot, path, t, r - 2 * d),
               f0 = torque(robot, path, t, r);
    for (int k = 0; k < 3; ++k) {
      const double fd = (-f2[k] + 8 * f1[k] - 8 * b1[k] + b2[k]) / (12 * d);  // O(d^4)
      const double scale = std::abs(fd) + std::abs(f0[k]) + 1;
      EXPECT_NEAR(0.5 * (rate[k].lo + rate[k].hi), fd, 1e-6 * scale) << "trial " << trial << " joint " << k;
      EXPECT_LT(rate[k].hi - rate[k].lo, 1e-10 * scale);
      EXPECT_NEAR(0.5 * (mid[k].lo + mid[k].hi), f0[k], 1e-12 * scale);
      EXPECT_TRUE(Interval(mid[k].lo - 1e-13 * scale, mid[k].hi + 1e-13 * scale).contains(f0[k]));
    }
  }
}

TEST(EncloseTorque, ContainsTorqueAndRateSamplesOverAnInterval) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 80; ++trial) {
    const Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = 0.5 + 3 * u(rng), width = std::pow(10.0, -1 - 5 * u(rng));
    const double a = (1 - width) * u(rng), b = a + width, m = 0.5 * (a + b);
    std::vector<Interval> mid(3), rate(3), value(3);
    TorqueEncloser(robot, path, t).enclose(a, b, mid, rate, value);
    const Interval s(a - m, b - m);
    for (int i = 0; i <= 50; ++i) {
      const double r = a + (b - a) * i / 50, d = 1e-4;
      const auto f = torque(robot, path, t, r), fp = torque(robot, path, t, r + d), fm = torque(robot, path, t, r - d);
      for (int k = 0; k < 3; ++k) {
        const double fd = (fp[k] - fm[k]) / (2 * d), slack = 1e-6 * (std::abs(fd) + std::abs(f[k]) + 1);
        EXPECT_TRUE(value[k].contains(f[k])) << "trial " << trial << " r " << r;
        EXPECT_TRUE((mid[k] + rate[k] * s).contains(f[k])) << "trial " << trial << " r " << r;
        EXPECT_TRUE(Interval(rate[k].lo - slack, rate[k].hi + slack).contains(fd)) << "trial " << trial << " r " << r;
      }
    }
  }
}

// ---- the certificate ----

TEST(CertifyTorque, WorstUpperBracketsTheDenseMaximum) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 16; ++trial) {
    const Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = binding_duration(robot, path, grid()) * (0.9 + 0.6 * u(rng));
    const Worst dense = dense_worst(robot, path, t, 200'000);
    TorqueCertificateOptions options;
    options.tolerance = 1e-7;
    const TorqueCertificate c = certify_torque(robot, path, t, kLimitMargin, options);
    EXPECT_GE(c.worst_upper, dense.ratio * (1 - 1e-15)) << "trial " << trial;
    EXPECT_LE(c.worst_upper, dense.ratio + 1e-6) << "trial " << trial;
    EXPECT_LE(c.worst_sampled, c.worst_upper);
    EXPECT_GE(c.worst_sampled, dense.ratio - 1e-6);
    EXPECT_NE(c.verdict, Verdict::undecided);
    if (c.verdict == Verdict::proven)
      EXPECT_LE(dense.ratio, (1 - kLimitMargin) * (1 + 1e-15));
    else
      expect_real_violation(robot, path, t, kLimitMargin, c);
    // Without a tolerance the answer is the same.
    const TorqueCertificate quick = certify_torque(robot, path, t, kLimitMargin);
    EXPECT_EQ(quick.verdict, c.verdict) << "trial " << trial;
    EXPECT_GE(quick.worst_upper, dense.ratio * (1 - 1e-15));
    if (quick.verdict != Verdict::proven) expect_real_violation(robot, path, t, kLimitMargin, quick);
  }
}

TEST(CertifyTorque, CatchesAPeakBetweenGridPoints) {
  // Search for a path whose true torque peak rises > 2e-7 (relative) above every grid
  // point, then put the limit in between: the grid passes, the certificate must not.
  std::mt19937_64 rng(7);
  const double margin = kLimitMargin;
  int found = 0;
  for (int trial = 0; trial < 40 && found < 4; ++trial) {
    Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = binding_duration(robot, path, grid());
    std::vector<double> grid_max(3, 0.0);
    for (double r : grid()) {
      const auto tau = torque(robot, path, t, r);
      for (int k = 0; k < 3; ++k) grid_max[k] = std::max(grid_max[k], std::abs(tau[k]));
    }
    int joint = -1;
    double peak_r = 0;
    for (int k = 0; k < 3 && joint < 0; ++k)
      for (double r : grid()) {
        if (std::abs(torque(robot, path, t, r)[k]) < grid_max[k] * (1 - 1e-6)) continue;
        double at = r;
        if (local_torque_peak(robot, path, t, k, r, 1.0 / (kTorqueGrid - 1), &at) > grid_max[k] * (1 + 2e-7)) {
          joint = k, peak_r = at;
          break;
        }
      }
    if (joint < 0) continue;
    ++found;
    for (int k = 0; k < 3; ++k) robot.links[k].max_torque = grid_max[k] * (1 + 1e-7) / (1 - margin);
    for (double r : grid()) {  // the grid check passes
      const auto tau = torque(robot, path, t, r);
      for (int k = 0; k < 3; ++k) ASSERT_LE(std::abs(tau[k]), robot.links[k].max_torque * (1 - margin));
    }
    EXPECT_GT(std::abs(torque(robot, path, t, peak_r)[joint]), robot.links[joint].max_torque * (1 - margin));
    const TorqueCertificate c = certify_torque(robot, path, t, margin);
    expect_real_violation(robot, path, t, margin, c);
    EXPECT_GT(c.worst_sampled, 1 - margin);
    EXPECT_GE(c.worst_upper, c.worst_sampled);
  }
  EXPECT_GE(found, 2) << "no path with a peak between grid points: the test proves nothing";
}

TEST(CertifyTorque, DecidesALimitWithin1e8OfTheTrueMaximum) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 6; ++trial) {
    Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = binding_duration(robot, path, grid());
    const std::vector<double> peak = true_peaks(robot, path, t);
    const double margin = kLimitMargin;
    for (int k = 0; k < 3; ++k) robot.links[k].max_torque = peak[k] * (1 + 1e-8) / (1 - margin);
    const TorqueCertificate above = certify_torque(robot, path, t, margin);
    EXPECT_EQ(above.verdict, Verdict::proven) << "trial " << trial << " upper " << above.worst_upper;
    EXPECT_LT(above.intervals, 5000);
    EXPECT_LE(above.worst_upper, (1 - margin) * (1 + 1e-15));
    // The same with one joint's limit just below its peak: a real violation.
    const int worst = trial % 3;
    robot.links[worst].max_torque = peak[worst] * (1 - 1e-8) / (1 - margin);
    const TorqueCertificate below = certify_torque(robot, path, t, margin);
    expect_real_violation(robot, path, t, margin, below);
    EXPECT_EQ(below.joint, worst);
    EXPECT_LT(below.intervals, 5000);
  }
}

TEST(CertifyTorque, PendulumWithGravityAgainstTheClosedForm) {
  // One link under gravity: tau = (I + m c^2) theta'' + m g c cos(theta), c = com * length.
  Robot robot;
  robot.gravity = Vec2(0, -9.81);
  robot.links.push_back(Link{.length = 0.8, .mass = 2.0, .com = 0.4, .inertia = 0.05});
  const double c = 0.4 * 0.8, m = 2.0, inertia = 0.05 + m * c * c, t = 1.7;
  const JointPath path = JointPath::single({joint_polynomial(-0.4, 2.2, 3.0, -2.0)});
  auto closed = [&](double r) {
    return inertia * path.value(0, r, 2) / (t * t) + m * 9.81 * c * std::cos(path.value(0, r));
  };
  double peak = 0;
  for (int i = 0; i <= 100'000; ++i) {
    const double r = i / 1e5;
    ASSERT_NEAR(torque(robot, path, t, r)[0], closed(r), 1e-12);
    peak = std::max(peak, std::abs(closed(r)));
  }
  // Refine the dense maximum on the closed form by ternary search.
  double lo = 0, hi = 1;
  for (int i = 0; i <= 100'000; ++i)
    if (std::abs(closed(i / 1e5)) == peak) lo = std::max(0.0, (i - 1) / 1e5), hi = std::min(1.0, (i + 1) / 1e5);
  for (int i = 0; i < 200; ++i) {
    const double x1 = lo + (hi - lo) / 3, x2 = hi - (hi - lo) / 3;
    (std::abs(closed(x1)) < std::abs(closed(x2)) ? lo : hi) = std::abs(closed(x1)) < std::abs(closed(x2)) ? x1 : x2;
    peak = std::max({peak, std::abs(closed(x1)), std::abs(closed(x2))});
  }
  robot.links[0].max_torque = peak * (1 + 1e-8);
  const TorqueCertificate ok = certify_torque(robot, path, t, 0.0);
  EXPECT_EQ(ok.verdict, Verdict::proven);
  EXPECT_NEAR(ok.worst_sampled, 1 / (1 + 1e-8), 1e-12);
  robot.links[0].max_torque = peak * (1 - 1e-8);
  const TorqueCertificate bad = certify_torque(robot, path, t, 0.0);
  expect_real_violation(robot, path, t, 0.0, bad);
  EXPECT_GT(std::abs(closed(bad.witness)), robot.links[0].max_torque);
}

TEST(CertifyTorque, HoldingStillAgainstGravity) {
  // A path that does not move: tau = m g c cos(theta0) for every r and every T.
  Robot robot;
  robot.gravity = Vec2(0, -9.81);
  robot.links.push_back(Link{.length = 1.0, .mass = 1.5, .com = 0.5});
  const JointPath path = JointPath::single({joint_polynomial(0.3, 0.3, 0.0, 0.0)});
  const double held = std::abs(torque(robot, path, 1.0, 0.5)[0]);
  EXPECT_NEAR(held, 1.5 * 9.81 * 0.5 * std::cos(0.3), 1e-12);
  robot.links[0].max_torque = held * (1 + 1e-12);
  const TorqueCertificate above = certify_torque(robot, path, 1.0, 0.0);
  EXPECT_EQ(above.verdict, Verdict::proven);
  EXPECT_EQ(above.intervals, TorqueCertificateOptions{}.initial_intervals);
  robot.links[0].max_torque = held * (1 - 1e-12);
  expect_real_violation(robot, path, 1.0, 0.0, certify_torque(robot, path, 1.0, 0.0));
  // Exactly at the limit nothing can be proven either way: undecided, within the budget.
  robot.links[0].max_torque = held;
  TorqueCertificateOptions options;
  options.max_intervals = 5000;
  const TorqueCertificate tie = certify_torque(robot, path, 1.0, 0.0, options);
  EXPECT_EQ(tie.verdict, Verdict::undecided);
  EXPECT_LE(tie.intervals, 5000);
}

TEST(CertifyTorque, CuttingPlaneLoopClosesInFewRounds) {
  // The integration the duration solver needs: T from the grid (+ extra points), certify at T
  // with half the solver's margin, add the witness (a local peak) as a point, repeat.
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    std::vector<double> points = grid();
    TorqueCertificate c;
    int rounds = 0;
    double t = 0;
    while (rounds < 5) {
      t = binding_duration(robot, path, points);
      c = certify_torque(robot, path, t, 0.5 * kLimitMargin);
      ++rounds;
      if (c.verdict != Verdict::violated) break;
      points.push_back(c.witness);
    }
    EXPECT_EQ(c.verdict, Verdict::proven) << "trial " << trial;
    EXPECT_LE(rounds, 3) << "trial " << trial;
    EXPECT_LE(dense_worst(robot, path, t, 200'000).ratio, 1 - 0.5 * kLimitMargin);
  }
}

TEST(CertifyTorque, TypicalPathsCloseInAFewPieces) {
  // Well below the limit a few dozen pieces suffice: the ~0.06 ms case.
  std::mt19937_64 rng(10);
  for (int trial = 0; trial < 10; ++trial) {
    const Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    const JointPath path = random_path(rng);
    const double t = 1.5 * binding_duration(robot, path, grid());
    const TorqueCertificate c = certify_torque(robot, path, t, kLimitMargin);
    EXPECT_EQ(c.verdict, Verdict::proven);
    EXPECT_LE(c.intervals, 100) << "trial " << trial;
  }
}

TEST(LocalTorquePeak, FindsTheMaximumOfItsWindow) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Robot robot = paper_robot(Vec2(0, -9.81));
    const JointPath path = random_path(rng);
    const double t = 1 + u(rng), r0 = u(rng), h = 1e-3;
    const int joint = trial % 3;
    double at = -1;
    const double peak = local_torque_peak(robot, path, t, joint, r0, h, &at);
    EXPECT_GE(at, std::max(0.0, r0 - h));
    EXPECT_LE(at, std::min(1.0, r0 + h));
    EXPECT_DOUBLE_EQ(peak, std::abs(torque(robot, path, t, at)[joint]));
    // |tau| on a window of 2e-3 is unimodal or monotone for these paths: no sample beats it.
    for (int i = 0; i <= 2000; ++i) {
      const double r = std::clamp(r0 - h + 2 * h * i / 2000, 0.0, 1.0);
      EXPECT_LE(std::abs(torque(robot, path, t, r)[joint]), peak * (1 + 1e-13)) << "trial " << trial;
    }
  }
}

TEST(CertifyTorque, RejectsBadInputs) {
  const Robot robot = paper_robot();
  std::mt19937_64 rng(12);
  const JointPath path = random_path(rng), short_path = random_path(rng, 2);
  EXPECT_THROW(certify_torque(robot, short_path, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(certify_torque(robot, path, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(certify_torque(robot, path, -1.0, 0.0), std::invalid_argument);
  EXPECT_EQ(certify_torque(Robot{}, JointPath{}, 1.0, 0.0).verdict, Verdict::proven);
}
