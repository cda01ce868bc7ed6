// joints.svg: the paper's panels (b)-(f) of Figs. 5-7 stacked on one time axis, every limit dashed.
#include "core/certify/torque_certificate.hpp"
#include "core/model/dynamics.hpp"
#include "report/figures.hpp"

#include "report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace heptaplan {
namespace {

using namespace plot;

constexpr int kSamples = 241;  // per curve, 2.6 px apart: the curves are smooth polynomials in t

struct Quantity {
  const char* name;
  const char* label;
  double Link::*limit;  // symmetric limit; nullptr for the angle (joint range)
};
constexpr Quantity kQuantities[] = {
    {"angle", "angle (rad)", nullptr},
    {"velocity", "velocity (rad/s)", &Link::max_velocity},
    {"acceleration", "acceleration (rad/s\u00b2)", &Link::max_acceleration},
    {"jerk", "jerk (rad/s\u00b3)", &Link::max_jerk},
    {"torque", "torque (N\u00b7m)", &Link::max_torque},
};

// values[q][k][i]: quantity q of joint k at sample i.
using Curves = std::vector<std::vector<std::vector<double>>>;

Curves sample(const Trajectory& trajectory) {
  const auto n = static_cast<std::size_t>(trajectory.dof());
  Curves c(5, std::vector<std::vector<double>>(n, std::vector<double>(kSamples)));
  State state;
  for (int i = 0; i < kSamples; ++i) {
    trajectory.state_at(static_cast<double>(i) / (kSamples - 1), state);
    const std::vector<double>* q[5] = {&state.angle, &state.velocity, &state.acceleration, &state.jerk, &state.torque};
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t order = 0; order < 5; ++order) c[order][k][static_cast<std::size_t>(i)] = (*q[order])[k];
  }
  return c;
}

std::string percent(double share) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", 100.0 * share);
  return buffer;
}

// Peaks against limits, given the sampled curves c (the torque's largest sample is refined).
std::vector<LimitShare> shares(const Problem& s, const JointPath& path, double t, const Curves& c) {
  std::vector<LimitShare> out;
  for (int q = 1; q < 5; ++q)
    for (int k = 0; k < s.robot.dof(); ++k) {
      const Link& link = s.robot.links[static_cast<std::size_t>(k)];
      double peak;
      if (q < 4) {
        peak = path.peak(k, q) / std::pow(t, q);  // exact polynomial extremum
      } else {
        const auto& v = c[4][static_cast<std::size_t>(k)];
        const auto best =
            std::max_element(v.begin(), v.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
        const double r0 = static_cast<double>(best - v.begin()) / (kSamples - 1);
        peak = local_torque_peak(s.robot, path, t, k, r0, 1.0 / (kSamples - 1));
      }
      out.push_back({kQuantities[q].name, k + 1, peak, link.*kQuantities[q].limit});
    }
  return out;
}

}  // namespace

std::vector<LimitShare> limit_shares(const Problem& s, const Result& r) {
  if (!r.trajectory || r.trajectory->dof() != s.robot.dof()) return {};
  const Trajectory& trajectory = *r.trajectory;
  return shares(s, trajectory.path(), trajectory.duration(), sample(trajectory));
}

namespace {

constexpr double kLeft = 92, kWidth = 620, kHeader = 18, kHeight = 112, kGap = 12;

// The limits drawn in panel q: (value, 0-based joint), both signs, or the joint range.
std::vector<std::pair<double, int>> panel_limits(const Robot& robot, const Quantity& quantity) {
  std::vector<std::pair<double, int>> limits;
  for (int k = 0; k < robot.dof(); ++k) {
    const Link& link = robot.links[static_cast<std::size_t>(k)];
    if (quantity.limit)
      limits.push_back({link.*quantity.limit, k}), limits.push_back({-(link.*quantity.limit), k});
    else
      limits.push_back({link.joint_min, k}), limits.push_back({link.joint_max, k});
  }
  return limits;
}

// Over the panel, right-aligned: the worst peak as a share of its limit.
TextMark peak_note(const std::vector<LimitShare>& peaks, const Quantity& quantity, double y) {
  const LimitShare* worst = nullptr;
  for (const LimitShare& l : peaks)
    if (l.quantity == quantity.name && (!worst || l.share() > worst->share())) worst = &l;
  if (!worst) return text({kLeft + kWidth, y}, "limits: the joint ranges", kSmall, Anchor::end, kMuted, "panel-peak");
  const double share = worst->share();
  return text({kLeft + kWidth, y},
              "peak " + percent(share) + " of its limit (joint " + std::to_string(worst->joint) + ")" +
                  (share > 1.0      ? ": OVER"
                   : share > 0.9995 ? ", within it"
                                    : ""),
              kSmall, Anchor::end, share <= 1.0 ? kMuted : kOkabeIto[1], "panel-peak");
}

constexpr Rgb kKnot = kMuted;
const std::vector<double> kKnotDash{2, 3};

// A piecewise path's knots: a thin dashed vertical line across the panel at each t = r T.
void draw_knots(Group& g, const Axes& a, const std::vector<double>& knots, double t) {
  for (double r : knots)
    g.marks.push_back(line({{a.x(r * t), a.top}, {a.x(r * t), a.bottom()}}, kKnot, 0.9, "knot", kKnotDash));
}

Group panel(const Robot& robot, int q, const Curves& c, const std::vector<LimitShare>& peaks, double t, double top,
            const std::vector<double>& knots) {
  const Quantity& quantity = kQuantities[q];
  const int n = robot.dof();
  // The range holds every curve and every limit, so a glance shows how close each comes.
  const auto limits = panel_limits(robot, quantity);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& joint : c[static_cast<std::size_t>(q)])
    for (double v : joint) lo = std::min(lo, v), hi = std::max(hi, v);
  for (const auto& [v, k] : limits) lo = std::min(lo, v), hi = std::max(hi, v);
  const double span = hi - lo > 0 ? hi - lo : 1.0;
  const Axes a = make_axes(kLeft, top, kWidth, kHeight, 0.0, t, lo - 0.06 * span, hi + 0.06 * span, 8, 4);

  Group g{"joints-" + std::string(quantity.name), "panel", quantity.name, {}};
  draw_axes(g, a, q == 4);  // one shared time axis, labelled under the last panel
  label_y(g, a, quantity.label);
  if (q == 4) label_x(g, a, "time (s)");
  g.marks.push_back(peak_note(peaks, quantity, top - 7));
  draw_knots(g, a, knots, t);
  // Limits first, so the curves are drawn over them. Each joint's dashes are shifted by one
  // dash, so limits that coincide (often the same for every joint) show every colour in turn.
  for (const auto& [v, k] : limits) {
    PathMark m = line({a.at(0.0, v), a.at(t, v)}, joint_color(k), 1.4, "limit",
                      n == 1 ? std::vector<double>{6, 4} : std::vector<double>{6, 6.0 * (n - 1)}, k + 1);
    m.stroke->dash_offset = -6.0 * k;
    g.marks.push_back(std::move(m));
  }
  for (int k = 0; k < n; ++k) {
    std::vector<Point> pts;
    const auto& v = c[static_cast<std::size_t>(q)][static_cast<std::size_t>(k)];
    for (int i = 0; i < kSamples; ++i) pts.push_back(a.at(t * i / (kSamples - 1), v[static_cast<std::size_t>(i)]));
    g.marks.push_back(line(std::move(pts), joint_color(k), 1.8, "curve", {}, k + 1));
  }
  return g;
}

}  // namespace

Figure joints_figure(const Problem& s, const Result& r) {
  if (!r.trajectory || r.trajectory->dof() != s.robot.dof())
    throw std::invalid_argument("joints_figure: the result has no trajectory");
  const JointPath& path = r.trajectory->path();
  const double t = r.trajectory->duration();
  const Curves c = sample(*r.trajectory);

  Figure f;
  f.title = "Joint angle, velocity, acceleration, jerk and torque of " + s.name;
  Group head{"joints-legend", "legend", "", {}};
  char title[160];
  std::snprintf(title, sizeof title, "Joints: %s, T = %.3f s", s.name.c_str(), t);
  TextMark tm = text({kLeft, 20}, title, 14);
  tm.bold = true;
  head.marks.push_back(tm);
  std::vector<LegendEntry> entries;
  for (int k = 0; k < s.robot.dof(); ++k)
    entries.push_back({"joint " + std::to_string(k + 1), joint_color(k), {}, 2.0});
  entries.push_back({"limit (\u00b1)", kMuted, {6, 4}, 1.5});
  if (path.piecewise()) entries.push_back({"knot", kKnot, kKnotDash, 0.9});
  const double top = legend(head, kLeft, 42, entries, kLeft + kWidth) + 10;
  f.groups.push_back(std::move(head));

  const std::vector<LimitShare> peaks = shares(s, path, t, c);
  for (int q = 0; q < 5; ++q)
    f.groups.push_back(panel(s.robot, q, c, peaks, t, top + q * (kHeader + kHeight + kGap) + kHeader, path.knots()));
  f.width = kLeft + kWidth + 28;
  f.height = top + 5 * (kHeader + kHeight) + 4 * kGap + 52;
  return f;
}

}  // namespace heptaplan
