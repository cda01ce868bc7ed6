#include "core/pieces/fastest_knots.hpp"

#include "core/timing/time_scaling.hpp"

#include <nlopt.h>

#include <cmath>
#include <limits>
#include <memory>

namespace heptaplan {
namespace {

// The knots whose piece p has length proportional to e^{y_p} (y_0 = 0: lengths are relative).
std::vector<double> knots_at(const std::vector<double>& log_shares) {
  std::vector<double> r{0.0, 1.0};  // cumulative lengths: 1, 1 + e^{y_1}, ...
  for (double y : log_shares) r.push_back(r.back() + std::exp(y));
  for (double& x : r) x /= r.back();
  r.back() = 1.0;
  return r;
}

struct Search {
  const ChainAt& chain_at;
  const Robot& robot;
  const Options& options;
  const Deadline& deadline;
  double worse;  // the value of a spacing without a chain or a feasible T
  nlopt_opt opt = nullptr;
  KnotMove best;

  double duration(const std::vector<double>& log_shares) {
    ++best.chains;
    if (deadline.expired()) nlopt_force_stop(opt);
    const std::vector<double> r = knots_at(log_shares);
    const std::optional<JointPath> path = chain_at(r);
    const double t = path ? least_duration(robot, *path, options, deadline) : worse;
    if (t < best.duration) best.r = r, best.duration = t;
    return std::isfinite(t) ? t : worse;
  }
};

}  // namespace

KnotMove fastest_knots(const ChainAt& chain_at, std::vector<double> r, const Robot& robot, const Options& options,
                       const Deadline& deadline) {
  KnotMove out{r, std::numeric_limits<double>::infinity(), 0};
  const std::optional<JointPath> given = chain_at(r);
  if (!given) return out;
  out.duration = least_duration(robot, *given, options, deadline);
  ++out.chains;
  const std::size_t pieces = r.size() - 1;
  if (pieces < 2 || !std::isfinite(out.duration)) return out;

  std::vector<double> y;  // log of piece p's length over piece 0's, p >= 1
  for (std::size_t p = 1; p < pieces; ++p) y.push_back(std::log((r[p + 1] - r[p]) / (r[1] - r[0])));
  Search search{chain_at, robot, options, deadline, 2 * out.duration, nullptr, out};
  const auto n = static_cast<unsigned>(y.size());
  const std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> solver(nlopt_create(NLOPT_LN_BOBYQA, n), nlopt_destroy);
  search.opt = solver.get();
  std::vector<double> lo(y), hi(y);
  for (std::size_t i = 0; i < y.size(); ++i) lo[i] -= kShareRange, hi[i] += kShareRange;
  nlopt_set_lower_bounds(search.opt, lo.data());
  nlopt_set_upper_bounds(search.opt, hi.data());
  nlopt_set_min_objective(
      search.opt,
      [](unsigned count, const double* x, double*, void* data) {
        return static_cast<Search*>(data)->duration(std::vector<double>(x, x + count));
      },
      &search);
  nlopt_set_maxeval(search.opt, static_cast<int>(kKnotEvaluations - 1));
  // 0.01% of a piece's length: T is a max over limits and pieces, kinked at its least, where
  // a looser tolerance stopped 0.7% above it (tests/test_fastest_knots.cpp)
  nlopt_set_xtol_abs1(search.opt, 1e-4);
  nlopt_set_initial_step1(search.opt, 0.25);
  double value = 0.0;
  nlopt_optimize(search.opt, y.data(), &value);
  return search.best;
}

}  // namespace heptaplan
