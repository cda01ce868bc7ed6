// study.svg: escape (generation, or start of a multi-start search) and final fitness of every
// run of a study (Table 2 as a picture).
#include "report/figures.hpp"

#include "report/plot.hpp"

#include <algorithm>
#include <cmath>

namespace heptaplan {
namespace {

using namespace plot;

constexpr double kWidth = 330, kHeight = 210, kTop = 88, kLeft = 78, kGap = 96, kLeft2 = kLeft + kWidth + kGap;

// Seeds are integers: a tick on every seed when there are few.
void integer_ticks(Axes& a) {
  if (a.xticks.step >= 1.0) return;
  a.xticks = {{}, 1.0};
  for (double v = std::ceil(a.x.d0); v <= a.x.d1; ++v) a.xticks.values.push_back(v);
}

}  // namespace

Figure study_figure(const std::vector<StudyRun>& runs) {
  Figure f;
  f.width = kLeft + 2 * kWidth + kGap + 24;
  f.height = kTop + kHeight + 52;
  const std::string unit = runs.empty() ? PathReport{}.history_unit : runs.front().result.path.history_unit;
  f.title = "Escape " + unit + " and final fitness across the runs of a study";
  const double first = runs.empty() ? 1.0 : static_cast<double>(runs.front().seed);
  const double last = runs.empty() ? 1.0 : static_cast<double>(runs.back().seed);
  int steps = 0, successes = 0;  // the most steps any run's path search took
  double best = 0.0;
  for (const StudyRun& run : runs) {
    steps = std::max(steps, static_cast<int>(run.result.path.history.size()));
    if (const auto g = run.result.path.escape_generation()) steps = std::max(steps, *g);
    best = std::max({best, run.result.path.fitness, run.result.duration.fitness});
    successes += run.result.success();
  }
  Group head{"study-legend", "legend", "", {}};
  TextMark t = text({kLeft, 22},
                    "Study: " + (runs.empty() ? std::string() : runs.front().result.problem + ", ") +
                        std::to_string(successes) + " of " + std::to_string(runs.size()) + " runs succeeded",
                    14);
  t.bold = true;
  head.marks.push_back(t);
  legend(head, kLeft, 48, {{"escaped", kInk, {}, 2, Key::dot}, {"never escaped", kOkabeIto[1], {}, 2, Key::cross}});
  legend(
      head, kLeft2, 48,
      {{"path (Eq. 8)", kOkabeIto[0], {}, 2, Key::dot}, {"trajectory F2 (Eq. 11)", kOkabeIto[2], {}, 2, Key::square}});
  f.groups.push_back(std::move(head));

  const double x0 = first - 0.5, x1 = last + 0.5;

  Group escape{"study-escape", "panel", "escape", {}};
  escape.marks.push_back(
      text({kLeft, kTop - 12}, "Path search: escape " + unit, 13, Anchor::start, kInk, "panel-title"));
  std::get<TextMark>(escape.marks.back()).bold = true;
  if (steps == 0) steps = runs.empty() ? 1 : std::max(1, runs.front().result.options.path.generations);
  Axes a = make_axes(kLeft, kTop, kWidth, kHeight, x0, x1, 0.0, nice_range(0, steps, 4).second, 6, 4);
  integer_ticks(a);
  draw_axes(escape, a);
  label_x(escape, a, "seed");
  label_y(escape, a, "escape " + unit);
  for (const StudyRun& run : runs) {  // a cross on the top edge: never escaped within its steps
    const auto g = run.result.path.escape_generation();
    if (!g && run.result.path.path) continue;  // a path, but no record of when: nothing to mark
    const Point p = a.at(static_cast<double>(run.seed), g ? *g : a.y.d1);
    escape.marks.push_back(g ? marker(Key::dot, p, kInk, "run") : marker(Key::cross, p, kOkabeIto[1], "run-failed"));
  }

  Group fitness{"study-fitness", "panel", "fitness", {}};
  fitness.marks.push_back(text({kLeft2, kTop - 12}, "Final fitness", 13, Anchor::start, kInk, "panel-title"));
  std::get<TextMark>(fitness.marks.back()).bold = true;
  Axes b =
      make_axes(kLeft2, kTop, kWidth, kHeight, x0, x1, 0.0, nice_range(0, best > 0 ? best * 1.08 : 1, 4).second, 6, 4);
  integer_ticks(b);
  draw_axes(fitness, b);
  label_x(fitness, b, "seed");
  label_y(fitness, b, "fitness");
  for (const StudyRun& run : runs) {
    if (!run.result.path.path) continue;
    const double x = static_cast<double>(run.seed);
    fitness.marks.push_back(marker(Key::dot, b.at(x, run.result.path.fitness), kOkabeIto[0], "path-fitness"));
    if (run.result.success())  // a square, so the two series differ in shape as well as colour
      fitness.marks.push_back(
          marker(Key::square, b.at(x, run.result.duration.fitness), kOkabeIto[2], "trajectory-fitness"));
  }
  f.groups.push_back(std::move(escape));
  f.groups.push_back(std::move(fitness));
  return f;
}

}  // namespace heptaplan
