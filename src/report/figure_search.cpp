// search.svg: best fitness per step of both searches (per generation for the GAs and pagmo
// optimizers, per start for a multi-start search), the escape from zero fitness marked (the
// paper's Fig. 4).
#include "report/figures.hpp"

#include "report/plot.hpp"

#include <algorithm>
#include <cstdio>

namespace heptaplan {
namespace {

using namespace plot;

constexpr double kPanelWidth = 330, kPanelHeight = 210, kTop = 70, kLeft = 78, kGap = 96;

// One panel: the history as a step line from step 1 (`unit`: generation, start), the escape as a
// dashed line.
Group history_panel(const std::string& id, const std::string& title, double left, const std::vector<double>& history,
                    const std::string& unit, std::optional<int> escape, const std::vector<std::string>& empty_note,
                    const Rgb& color) {
  Group g{id, "panel", id, {}};
  g.marks.push_back(text({left, kTop - 12}, title, 13, Anchor::start, kInk, "panel-title"));
  std::get<TextMark>(g.marks.back()).bold = true;
  if (history.empty()) {  // no generations to plot: say why in a framed box instead of empty axes
    g.marks.push_back(PathMark{{{left, kTop},
                                {left + kPanelWidth, kTop},
                                {left + kPanelWidth, kTop + kPanelHeight},
                                {left, kTop + kPanelHeight}},
                               true,
                               stroke(kGrid, 1.0),
                               std::nullopt,
                               "frame",
                               0});
    double y = kTop + kPanelHeight / 2 - 10.0 * (static_cast<double>(empty_note.size()) - 1);
    for (const std::string& line : empty_note)
      g.marks.push_back(text({left + kPanelWidth / 2, y}, line, kFont, Anchor::middle, kMuted, "note")), y += 20;
    return g;
  }
  const int generations = std::max(static_cast<int>(history.size()), 1);
  const double top = history.empty() ? 1.0 : *std::max_element(history.begin(), history.end());
  const auto [y0, y1] = nice_range(0.0, top > 0 ? top * 1.08 : 1.0, 4);
  Axes a = make_axes(left, kTop, kPanelWidth, kPanelHeight, 0.0, generations, y0, y1, 5, 4);
  draw_axes(g, a);
  label_x(g, a, unit);
  label_y(g, a, "best fitness");
  std::vector<Point> pts;
  for (std::size_t i = 0; i < history.size(); ++i)  // step i + 1 spans [i, i + 1]; a corner per change
    if (i == 0 || history[i] != history[i - 1]) {
      if (i) pts.push_back(a.at(static_cast<double>(i), history[i - 1]));
      pts.push_back(a.at(static_cast<double>(i), history[i]));
    }
  pts.push_back(a.at(static_cast<double>(history.size()), history.back()));
  g.marks.push_back(line(std::move(pts), color, 2.0, "history"));
  if (escape) {
    const double x = a.x(*escape - 1);
    g.marks.push_back(line({{x, a.top}, {x, a.bottom()}}, kInk, 1.2, "escape", {5, 4}));
    if (*escape <= static_cast<int>(history.size()))  // the first non-zero best, ringed
      g.marks.push_back(DotMark{a.at(*escape - 1, history[static_cast<std::size_t>(*escape - 1)]), 4.0,
                                stroke(kInk, 1.5), Fill{rgb(0xffffff)}, "escape-point"});
    const bool room_right = x + 150 < a.right();
    g.marks.push_back(text({room_right ? x + 5 : x - 5, a.top + 14}, "escape: " + unit + " " + std::to_string(*escape),
                           kSmall, room_right ? Anchor::start : Anchor::end, kInk, "escape-label"));
  } else {
    g.marks.push_back(text({left + kPanelWidth / 2, kTop + kPanelHeight / 2}, "never escaped zero fitness", kFont,
                           Anchor::middle, kOkabeIto[1], "note"));
  }
  return g;
}

std::optional<int> duration_escape(const Result& r) {
  return r.duration.escape ? std::optional<int>(r.duration.escape->generation) : std::nullopt;
}

}  // namespace

Figure search_figure(const Result& r) {
  Figure f;
  f.width = kLeft + 2 * kPanelWidth + kGap + 24;
  f.height = kTop + kPanelHeight + 52;
  f.title = "Best fitness per " + r.path.history_unit + " of the path and duration searches";
  Group head{"search-legend", "legend", "", {}};
  TextMark t =
      text({kLeft, 22},
           "Search: " + (r.problem.empty() ? std::string("result") : r.problem) + ", " + to_string(r.status), 14);
  t.bold = true;
  head.marks.push_back(t);
  f.groups.push_back(std::move(head));
  f.groups.push_back(history_panel("path-search", "Step 1: path (Eq. 8)", kLeft, r.path.history, r.path.history_unit,
                                   r.path.escape_generation(), {"no history in the result"}, kOkabeIto[0]));
  std::vector<std::string> note = {"no history in the result"};
  char buffer[96];
  if (!r.path.path) {
    note = {"not reached: no path was found"};
  } else if (r.options.duration.search == DurationSearch::exact) {
    note = {"the exact solver: no generations"};
    if (r.trajectory) {
      std::snprintf(buffer, sizeof buffer, "T = %.4f s, F2 = %.4f,", r.trajectory->duration(), r.duration.fitness);
      note.push_back(buffer);
      std::snprintf(buffer, sizeof buffer, "the optimum over T in [%.4g, %.4g] s", r.duration.feasible.min,
                    r.duration.feasible.max);
      note.push_back(buffer);
    } else {
      note.push_back("no T meets every limit");
    }
  }
  f.groups.push_back(history_panel("duration-search", "Step 2: duration (Eq. 11)", kLeft + kPanelWidth + kGap,
                                   r.duration.history, "generation", duration_escape(r), note, kOkabeIto[2]));
  return f;
}

}  // namespace heptaplan
