#include "core/certify/obstruction.hpp"

#include "core/model/geometry_queries.hpp"
#include "core/model/world_queries.hpp"
#include "heptaplan/kinematics.hpp"

#include <algorithm>
#include <cstdio>

namespace heptaplan {
namespace {

double scanned_r(std::size_t i) { return static_cast<double>(i) / (kObstructionScan - 1); }

// The r in [lo, hi] where f is largest, by golden-section search (f unimodal there: the
// bracket holds one scanned maximum and its two neighbours).
template <class F>
double argmax(const F& f, double lo, double hi) {
  constexpr double g = 0.6180339887498949;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
  for (int i = 0; i < 64 && b - a > 1e-13; ++i) {
    if (fc >= fd)
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    else
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
  }
  return fc >= fd ? c : d;
}

struct Worst {
  double value, r;
};

// Each run of scanned points where v > 0, at its largest f: the run's largest scanned value
// refined between that point's neighbours (v[i] = f(scanned_r(i))).
template <class F>
std::vector<Worst> worst_points(const std::vector<double>& v, const F& f) {
  std::vector<Worst> out;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n;) {
    if (!(v[i] > 0)) {
      ++i;
      continue;
    }
    std::size_t m = i;
    for (; i < n && v[i] > 0; ++i)
      if (v[i] > v[m]) m = i;
    const double r = argmax(f, scanned_r(m == 0 ? 0 : m - 1), scanned_r(std::min(m + 1, n - 1)));
    const double value = f(r);
    out.push_back(value > v[m] ? Worst{value, r} : Worst{v[m], scanned_r(m)});
  }
  return out;
}

// The arm along the path, and its links' signed clearances to each obstacle.
class Scan {
 public:
  Scan(const Problem& problem, const JointPath& path)
      : problem_(problem), path_(path), pieces_(convex_pieces(problem.world)), q_(path.dof()) {}

  std::vector<Vec2> arm(double r) const {
    path_.evaluate(r, 0, q_);
    return joint_positions(problem_.robot, q_);
  }
  // Signed distance of link k (0-based) at joint positions p to polygon or circle j, minus its radius.
  double clearance(const std::vector<Vec2>& p, std::size_t k, bool circle, std::size_t j) const {
    const Segment s{p[k], p[k + 1]};
    const double d = circle ? signed_distance(s, problem_.world.circles[j]) : signed_distance(s, std::span(pieces_[j]));
    return d - problem_.robot.links[k].radius;
  }

 private:
  const Problem& problem_;
  const JointPath& path_;
  std::vector<std::vector<Polygon>> pieces_;
  mutable std::vector<double> q_;
};

std::vector<Contact> contacts(const Problem& problem, const Options& options, const Scan& scan) {
  std::vector<std::vector<Vec2>> arms;
  for (std::size_t i = 0; i < kObstructionScan; ++i) arms.push_back(scan.arm(scanned_r(i)));
  const double margin = options.path.min_clearance;
  std::vector<Contact> out;
  std::vector<double> v(kObstructionScan);
  for (std::size_t k = 0; k < problem.robot.links.size(); ++k)
    for (const bool circle : {false, true}) {
      const std::size_t count = circle ? problem.world.circles.size() : problem.world.polygons.size();
      for (std::size_t j = 0; j < count; ++j) {
        for (std::size_t i = 0; i < kObstructionScan; ++i) v[i] = margin - scan.clearance(arms[i], k, circle, j);
        const auto deficit = [&](double r) { return margin - scan.clearance(scan.arm(r), k, circle, j); };
        for (const Worst& w : worst_points(v, deficit))
          out.push_back({static_cast<int>(k) + 1, problem.world.listed(circle, j), circle, w.value - margin, w.r});
      }
    }
  return out;
}

std::vector<JointExcursion> excursions(const Robot& robot, const JointPath& path) {
  std::vector<JointExcursion> out;
  std::vector<double> v(kObstructionScan);
  for (int k = 0; k < path.dof(); ++k) {
    const Link& link = robot.links[static_cast<std::size_t>(k)];
    const auto excess = [&](double r) {
      const double q = path.value(k, r);
      return std::max(link.joint_min - q, q - link.joint_max);
    };
    for (std::size_t i = 0; i < kObstructionScan; ++i) v[i] = excess(scanned_r(i));
    for (const Worst& w : worst_points(v, excess))
      out.push_back({k + 1, w.value, path.value(k, w.r) > link.joint_max, w.r});
  }
  return out;
}

template <class T, class Key>
void keep_worst(std::vector<T>& items, Key key) {
  std::stable_sort(items.begin(), items.end(), [&](const T& a, const T& b) { return key(a) > key(b); });
  if (items.size() > kObstructionKept) items.resize(kObstructionKept);
}

std::string format(const char* pattern, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

}  // namespace

std::string describe(const Contact& c) {
  const char* kind = c.circle ? "circle" : "polygon";
  if (c.depth > 0)
    return format("link %d enters obstacles[%d] (%s) by %.1f mm at r = %.3f", c.link, c.obstacle, kind, 1e3 * c.depth,
                  c.r);
  return format("link %d comes within %.1f mm of obstacles[%d] (%s) at r = %.3f", c.link, -1e3 * c.depth, c.obstacle,
                kind, c.r);
}

std::string describe(const JointExcursion& e) {
  return format("joint %d leaves its range by %.2g rad %s at r = %.3f", e.joint, e.excess,
                e.above ? "above joint_max" : "below joint_min", e.r);
}

Obstruction find_obstruction(const Problem& problem, const Options& options, const JointPath& path) {
  Obstruction out;
  out.closest = path;
  if (!problem.world.empty()) out.contacts = contacts(problem, options, Scan(problem, path));
  out.excursions = excursions(problem.robot, path);
  keep_worst(out.contacts, [](const Contact& c) { return c.depth; });
  keep_worst(out.excursions, [](const JointExcursion& e) { return e.excess; });
  return out;
}

std::vector<std::string> obstruction_advice(const Options& options, const Obstruction& found, bool time_limit_reached) {
  std::vector<std::string> out;
  const double margin = options.path.min_clearance;
  if (!found.contacts.empty()) {
    const Contact& c = found.contacts.front();
    out.push_back(describe(c) +
                  (c.depth > 0 ? ": one polynomial per joint may not get around it; try `planner.path: pieces`, or a "
                                 "`via:` pose beside the obstacle"
                               : format(", inside planner.min_clearance (%.1f mm): lower it, or try `planner.path: "
                                        "pieces` or a `via:` pose",
                                        1e3 * margin)));
  }
  if (!found.excursions.empty()) {
    const JointExcursion& e = found.excursions.front();
    out.push_back(describe(e) + format(": widen robot.links[%d].joint_limits if the arm allows, or add a `via:` pose "
                                       "that keeps it in range",
                                       e.joint - 1));
  }
  if (found.closest && found.contacts.empty() && found.excursions.empty())
    out.push_back(
        format("the closest candidate shows no contact on %d points of r, but the certificate did not prove "
               "it: its contact is briefer than the scan's step, or the proof ran out of time",
               kObstructionScan));
  if (time_limit_reached)
    out.push_back(format("planner.time_limit (%g s) cut the search short: raise it", options.time_limit));
  else if (options.path.optimizer == Optimizer::paper_ga)
    out.push_back("raise planner.path_generations or planner.population, or try `planner.optimizer: structured`");
  else
    out.push_back("raise planner.evaluations, or try another planner.seed or planner.optimizer");
  return out;
}

Obstruction explain_failure(const Problem& problem, const Options& options,
                            const std::optional<std::vector<double>>& closest, bool time_limit_reached) {
  Obstruction out;
  if (closest && closest->size() == 2 * problem.start.size())
    out = find_obstruction(problem, options, JointPath::from_genes(problem.start, problem.goal, *closest));
  out.advice = obstruction_advice(options, out, time_limit_reached);
  return out;
}

}  // namespace heptaplan
