// study.svg: escape generation and final fitness of every run of a study (Table 2 as a picture).
#include "heptaplan/report.hpp"

#include "plot.hpp"

#include <algorithm>

namespace heptaplan {
namespace {

using namespace plot;

constexpr double kWidth = 330, kHeight = 210, kTop = 84, kLeft = 78, kGap = 96;

}  // namespace

Figure study_figure(const std::vector<StudyRun>& runs) {
  Figure f;
  f.width = kLeft + 2 * kWidth + kGap + 24;
  f.height = kTop + kHeight + 52;
  f.title = "Escape generation and final fitness across the runs of a study";
  const double first = runs.empty() ? 1.0 : static_cast<double>(runs.front().seed);
  const double last = runs.empty() ? 1.0 : static_cast<double>(runs.back().seed);
  int generations = 1, successes = 0;
  double best = 0.0;
  for (const StudyRun& run : runs) {
    generations = std::max(generations, run.result.settings.path_generations);
    best = std::max({best, run.result.path_fitness, run.result.trajectory_fitness});
    successes += run.result.success();
  }
  Group head{"study-legend", "legend", "", {}};
  TextMark t = text({kLeft, 22}, "Study: " + std::to_string(successes) + " of " + std::to_string(runs.size()) +
                                     " runs succeeded", 14);
  t.bold = true;
  head.marks.push_back(t);
  legend(head, kLeft, 46, {{"success", kOkabeIto[0], {}, 6.0}, {"no path (never escaped)", kOkabeIto[1], {}, 6.0},
                           {"no feasible duration", kOkabeIto[4], {}, 6.0}});
  f.groups.push_back(std::move(head));

  const double x0 = first - 0.5, x1 = last + 0.5;
  auto color = [](const Result& r) {
    return r.success() ? kOkabeIto[0] : r.status == Status::no_collision_free_path ? kOkabeIto[1] : kOkabeIto[4];
  };

  Group escape{"study-escape", "panel", "escape", {}};
  escape.marks.push_back(text({kLeft, kTop - 12}, "Path search: escape generation", 13, Anchor::start, kInk, "panel-title"));
  Axes a = make_axes(kLeft, kTop, kWidth, kHeight, x0, x1, 0.0, nice_range(0, generations, 4).second, 6, 4);
  draw_axes(escape, a);
  label_x(escape, a, "seed");
  label_y(escape, a, "escape generation");
  for (const StudyRun& run : runs) {
    const auto g = run.result.escape_generation();
    const Point p = a.at(static_cast<double>(run.seed), g ? *g : a.y.d1);
    if (g) escape.marks.push_back(DotMark{p, 4.0, stroke(rgb(0xffffff), 1.0), Fill{color(run.result)}, "run"});
    else  // a cross on the top edge: never escaped within the generations
      escape.marks.push_back(line({{p.x - 4, p.y - 4}, {p.x + 4, p.y + 4}, {p.x, p.y}, {p.x - 4, p.y + 4}, {p.x + 4, p.y - 4}},
                                  kOkabeIto[1], 2.0, "run-failed"));
  }

  Group fitness{"study-fitness", "panel", "fitness", {}};
  const double left2 = kLeft + kWidth + kGap;
  fitness.marks.push_back(text({left2, kTop - 12}, "Final fitness", 13, Anchor::start, kInk, "panel-title"));
  Axes b = make_axes(left2, kTop, kWidth, kHeight, x0, x1, 0.0, nice_range(0, best > 0 ? best * 1.08 : 1, 4).second, 6, 4);
  draw_axes(fitness, b);
  label_x(fitness, b, "seed");
  label_y(fitness, b, "fitness");
  for (const StudyRun& run : runs) {
    if (!run.result.path) continue;
    const double x = static_cast<double>(run.seed);
    fitness.marks.push_back(DotMark{b.at(x, run.result.path_fitness), 4.0, stroke(rgb(0xffffff), 1.0), Fill{kOkabeIto[0]}, "path-fitness"});
    if (run.result.success()) {  // a square, so the two series differ in shape as well as colour
      const Point p = b.at(x, run.result.trajectory_fitness);
      fitness.marks.push_back(PathMark{{{p.x - 4, p.y - 4}, {p.x + 4, p.y - 4}, {p.x + 4, p.y + 4}, {p.x - 4, p.y + 4}},
                                       true, stroke(rgb(0xffffff), 1.0), Fill{kOkabeIto[2]}, "trajectory-fitness", 0});
    }
  }
  legend(fitness, left2 + 8, kTop + 16, {{"path (Eq. 8)", kOkabeIto[0], {}, 6.0}, {"trajectory F2 (Eq. 11)", kOkabeIto[2], {}, 6.0}});
  f.groups.push_back(std::move(escape));
  f.groups.push_back(std::move(fitness));
  return f;
}

}  // namespace heptaplan
