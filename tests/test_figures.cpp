// The figures: nice ticks, both backends, and each figure checked against what it must show —
// the curves read back through the figure's own tick labels agree with an independent
// derivation (finite differences of the plotted angle; the trajectory's rows).
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "report/figures.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

using namespace heptaplan;
namespace fs = std::filesystem;

namespace {

struct Saved {
  Scene scene;
  Result result;  // as planned
  Result file;    // read back from its result.json, as `heptaplan report` draws it
};

Saved saved(const std::string& name, std::optional<std::uint64_t> seed = std::nullopt) {
  Saved s{load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml"), {}, {}};
  if (seed) s.scene.options.seed = *seed;
  // The paper's mode: both searches are GAs with histories (Fig. 4), and seed 1 fails.
  s.scene.options.path.optimizer = Optimizer::paper_ga;
  s.scene.options.duration.search = DurationSearch::ga;
  s.result = plan(s.scene.problem, s.scene.options);
  s.file = from_json(to_json(s.result), s.scene.problem);
  return s;
}

const Saved& case1() {
  static const Saved s = saved("paper_case_1");
  return s;
}

const Group& group(const Figure& f, const std::string& id) {
  for (const Group& g : f.groups)
    if (g.id == id) return g;
  throw std::runtime_error("no group " + id);
}

template <class T>
std::vector<const T*> marks(const Group& g, const std::string& role) {
  std::vector<const T*> out;
  for (const Mark& m : g.marks)
    if (const T* x = std::get_if<T>(&m); x && x->role == role) out.push_back(x);
  return out;
}

double parse_label(std::string s) {
  const std::string minus = "\u2212";
  if (s.rfind(minus, 0) == 0) s = "-" + s.substr(minus.size());
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  EXPECT_EQ(used, s.size()) << "tick label '" << s << "'";
  return v;
}

// The panel's data <- pixel map, recovered from its y tick labels alone: value = a + b * y_px.
std::pair<double, double> y_axis_from_labels(const Group& g) {
  const auto labels = marks<TextMark>(g, "ytick");
  EXPECT_GE(labels.size(), 3u);
  const TextMark& first = *labels.front();
  const TextMark& last = *labels.back();
  // Labels sit 4 px below their tick (baseline offset), the same for every label.
  const double b = (parse_label(last.text) - parse_label(first.text)) / (last.at.y - first.at.y);
  return {parse_label(first.text) - b * (first.at.y - 4), b};
}

void expect_finite_inside(const Figure& f) {
  auto inside = [&](const Point& p, const std::string& what) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << what;
    EXPECT_TRUE(p.x >= -1 && p.x <= f.width + 1 && p.y >= -1 && p.y <= f.height + 1)
        << what << " at " << p.x << ", " << p.y;
  };
  for (const Group& g : f.groups)
    for (const Mark& m : g.marks) {
      if (const auto* p = std::get_if<PathMark>(&m))
        for (const Point& q : p->points) inside(q, g.id + " " + p->role);
      if (const auto* d = std::get_if<DotMark>(&m)) inside(d->center, g.id + " " + d->role);
      if (const auto* t = std::get_if<TextMark>(&m)) inside(t->at, g.id + " '" + t->text + "'");
    }
}

// A PNG read back through cairo: width, height and the ARGB pixels.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;
};
Image decode_png(const std::string& png) {
  struct Reader {
    const std::string* data;
    std::size_t at = 0;
  } reader{&png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* out, unsigned int n) {
        auto* r = static_cast<Reader*>(closure);
        if (r->at + n > r->data->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->data->data() + r->at, n, out);
        r->at += n;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  Image img;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        img.pixels.push_back(*reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x));
  }
  cairo_surface_destroy(s);
  return img;
}

}  // namespace

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTenAndCoverTheRange) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-6, 6), unit(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const double span = std::pow(10.0, exponent(rng)), lo = (unit(rng) - 0.5) * 10 * span, hi = lo + span;
    const int target = 3 + i % 6;
    const Ticks t = nice_ticks(lo, hi, target);
    const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << t.step;
    ASSERT_GE(t.values.size(), 2u) << lo << " " << hi;
    EXPECT_LE(t.values.size(), static_cast<std::size_t>(2 * target + 1));
    EXPECT_GE(t.values.front(), lo - 1e-9 * t.step);
    EXPECT_LE(t.values.back(), hi + 1e-9 * t.step);
    EXPECT_LT(t.values.front() - lo, t.step);  // no room for another tick at either end
    EXPECT_LT(hi - t.values.back(), t.step);
    for (std::size_t k = 1; k < t.values.size(); ++k) EXPECT_NEAR(t.values[k] - t.values[k - 1], t.step, 1e-9 * t.step);
  }
}

TEST(NiceTicks, LabelsReadAsTheirValue) {
  EXPECT_EQ(tick_label(0.1 * 3, 0.1), "0.3");
  EXPECT_EQ(tick_label(-1e-17, 0.5), "0.0");  // never "-0.0"
  EXPECT_EQ(tick_label(-1.5, 0.5), "\u22121.5");
  EXPECT_EQ(tick_label(20, 5), "20");
  EXPECT_EQ(tick_label(0.004, 0.002), "0.004");
  const Ticks t = nice_ticks(-0.37, 0.52, 5);
  for (double v : t.values) EXPECT_NEAR(parse_label(tick_label(v, t.step)), v, 1e-12);
  EXPECT_EQ(nice_range(0.03, 0.97, 5), std::make_pair(0.0, 1.0));
}

TEST(Svg, EscapesTextAndWritesEveryMark) {
  Figure f;
  f.width = 100, f.height = 50;
  f.title = "a < b & c";
  Group g{"g1", "panel", "velocity", {}};
  PathMark p;
  p.points = {{1, 2}, {3.26, -0.0001}};
  p.closed = true;
  p.stroke = Stroke{rgb(0x0072B2), 1.5, 0.5, {6, 4}, -6};
  p.role = "curve";
  p.joint = 2;
  g.marks.push_back(p);
  g.marks.push_back(DotMark{{5, 6}, 2, std::nullopt, Fill{rgb(0xff0000)}, "dot"});
  TextMark t;
  t.at = {10, 20};
  t.text = "x\"<y>";
  t.rotate = 90;
  t.anchor = Anchor::middle;
  g.marks.push_back(t);
  f.groups.push_back(g);
  const std::string svg = to_svg(f);
  EXPECT_NE(svg.find("<title>a &lt; b &amp; c</title>"), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"g1\" class=\"panel\" data-quantity=\"velocity\">"), std::string::npos);
  EXPECT_NE(svg.find("class=\"curve\" data-joint=\"2\" d=\"M1 2 L3.3 0 Z\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("stroke=\"#0072b2\" stroke-width=\"1.5\" stroke-opacity=\"0.5\" stroke-dasharray=\"6 4\" "
                     "stroke-dashoffset=\"-6\""),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<circle class=\"dot\" cx=\"5\" cy=\"6\" r=\"2\" fill=\"#ff0000\"/>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"middle\" transform=\"rotate(-90 10 20)\">x&quot;&lt;y&gt;</text>"),
            std::string::npos)
      << svg;
}

TEST(Png, DrawsTheMarksAtTheRequestedScale) {
  Figure f;
  f.width = 60, f.height = 40;
  Group g;
  g.marks.push_back(PathMark{{{10, 10}, {30, 10}, {30, 30}, {10, 30}}, true, std::nullopt, Fill{rgb(0x000000)}, "", 0});
  TextMark t;
  t.at = {35, 20};
  t.text = "Ag";
  g.marks.push_back(t);
  f.groups.push_back(g);
  const Image img = decode_png(to_png(f, 2.0));
  ASSERT_EQ(img.width, 120);
  ASSERT_EQ(img.height, 80);
  const auto at = [&](int x, int y) { return img.pixels[static_cast<std::size_t>(y * img.width + x)] & 0xffffff; };
  EXPECT_EQ(at(40, 40), 0x000000u);  // inside the square
  EXPECT_EQ(at(2, 2), 0xffffffu);    // the white background
  int inked = 0;                     // the text left some ink right of the square
  for (int y = 20; y < 45; ++y)
    for (int x = 70; x < 110; ++x) inked += at(x, y) != 0xffffff;
  EXPECT_GT(inked, 20);
}

TEST(Png, TheJointsFigureIsNotBlank) {
  const Figure f = joints_figure(case1().scene.problem, case1().file);
  const Image img = decode_png(to_png(f, 1.0));
  ASSERT_EQ(img.width, static_cast<int>(std::lround(f.width)));
  ASSERT_EQ(img.height, static_cast<int>(std::lround(f.height)));
  std::map<std::uint32_t, int> colours;
  for (std::uint32_t p : img.pixels) ++colours[p & 0xffffff];
  EXPECT_GT(colours.size(), 50u);  // anti-aliased curves in five colours, grey grid, text
  for (const Rgb& c : {kOkabeIto[0], kOkabeIto[1], kOkabeIto[2]})
    EXPECT_GT(colours[(std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b], 100) << "joint colour missing";
}

TEST(JointsFigure, OneCurvePerJointAndTwoLimitsPerJointInEveryPanel) {
  const Figure f = joints_figure(case1().scene.problem, case1().file);
  expect_finite_inside(f);
  for (const char* q : {"angle", "velocity", "acceleration", "jerk", "torque"}) {
    const Group& g = group(f, std::string("joints-") + q);
    EXPECT_EQ(g.data, q);
    const auto curves = marks<PathMark>(g, "curve"), limits = marks<PathMark>(g, "limit");
    ASSERT_EQ(curves.size(), 3u) << q;
    ASSERT_EQ(limits.size(), 6u) << q;
    for (int k = 1; k <= 3; ++k) {
      EXPECT_EQ(curves[static_cast<std::size_t>(k - 1)]->joint, k);
      EXPECT_EQ(std::count_if(limits.begin(), limits.end(), [&](const PathMark* m) { return m->joint == k; }), 2);
    }
    for (const PathMark* m : limits) EXPECT_FALSE(m->stroke->dash.empty()) << "limits are dashed";
    EXPECT_FALSE(marks<TextMark>(g, "ylabel").empty());
  }
  EXPECT_EQ(marks<TextMark>(group(f, "joints-torque"), "xlabel").front()->text, "time (s)");
  EXPECT_TRUE(marks<TextMark>(group(f, "joints-velocity"), "xtick").empty()) << "one shared time axis, labelled once";
}

TEST(JointsFigure, LimitLinesSitAtTheLimitsReadThroughTheTickLabels) {
  const Figure f = joints_figure(case1().scene.problem, case1().file);
  const Robot& robot = case1().scene.problem.robot;
  for (const auto& [q, limit] : {std::pair{"velocity", &Link::max_velocity}, std::pair{"jerk", &Link::max_jerk},
                                 std::pair{"torque", &Link::max_torque}}) {
    const Group& g = group(f, std::string("joints-") + q);
    const auto [a, b] = y_axis_from_labels(g);
    for (const PathMark* m : marks<PathMark>(g, "limit")) {
      const double value = a + b * m->points.front().y;
      EXPECT_NEAR(std::abs(value), robot.links[static_cast<std::size_t>(m->joint - 1)].*limit,
                  0.01 * robot.links[0].*limit)
          << q;
    }
  }
}

TEST(JointsFigure, EachCurveIsTheTimeDerivativeOfTheOneAbove) {
  // Read every curve back through its panel's tick labels, differentiate the plotted angle
  // numerically, and compare with the plotted velocity, and so on down to jerk.
  const Figure f = joints_figure(case1().scene.problem, case1().file);
  const double T = case1().file.trajectory->duration();
  const char* order[] = {"angle", "velocity", "acceleration", "jerk"};
  for (int d = 0; d + 1 < 4; ++d) {
    const Group& upper = group(f, std::string("joints-") + order[d]);
    const Group& lower = group(f, std::string("joints-") + order[d + 1]);
    const auto [a0, b0] = y_axis_from_labels(upper);
    const auto [a1, b1] = y_axis_from_labels(lower);
    double scale = 0.0;
    for (int k = 0; k < 3; ++k) {
      const auto& p = marks<PathMark>(upper, "curve")[static_cast<std::size_t>(k)]->points;
      const auto& v = marks<PathMark>(lower, "curve")[static_cast<std::size_t>(k)]->points;
      ASSERT_EQ(p.size(), v.size());
      const double dt = T / static_cast<double>(p.size() - 1);
      for (std::size_t i = 1; i + 1 < p.size(); i += 7) {
        const double derivative = ((a0 + b0 * p[i + 1].y) - (a0 + b0 * p[i - 1].y)) / (2 * dt);
        const double plotted = a1 + b1 * v[i].y;
        scale = std::max(scale, std::abs(plotted));
        // Pixel rounding (0.1 px) of two neighbours 2.6 px apart limits the agreement.
        EXPECT_NEAR(derivative, plotted, 0.15 * std::abs(b0) / dt + 0.02 * std::abs(plotted))
            << order[d + 1] << " joint " << k + 1;
      }
    }
    EXPECT_GT(scale, 0.0);
  }
}

TEST(JointsFigure, TorqueCurvesAgreeWithTheTrajectoryRows) {
  const Figure f = joints_figure(case1().scene.problem, case1().file);
  const Group& g = group(f, "joints-torque");
  const auto [a, b] = y_axis_from_labels(g);
  const auto curves = marks<PathMark>(g, "curve");
  const int rows = static_cast<int>(curves[0]->points.size());
  std::istringstream csv(trajectory_csv(*case1().result.trajectory, rows));
  std::string line;
  std::getline(csv, line);
  for (int i = 0; std::getline(csv, line); ++i) {
    std::vector<double> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(a + b * curves[k]->points[static_cast<std::size_t>(i)].y, cells[1 + 12 + k], 0.06) << "row " << i;
  }
}

TEST(LimitShares, AreThePlannersPeaksAgainstTheLinksLimits) {
  const auto shares = limit_shares(case1().scene.problem, case1().file);
  ASSERT_EQ(shares.size(), 12u);
  const Peaks& p = *case1().result.duration.peak;
  for (const LimitShare& s : shares) {
    const auto k = static_cast<std::size_t>(s.joint - 1);
    const Link& link = case1().scene.problem.robot.links[k];
    const auto [claimed, limit] = s.quantity == "velocity"       ? std::pair{p.velocity[k], link.max_velocity}
                                  : s.quantity == "acceleration" ? std::pair{p.acceleration[k], link.max_acceleration}
                                  : s.quantity == "jerk"         ? std::pair{p.jerk[k], link.max_jerk}
                                                                 : std::pair{p.torque[k], link.max_torque};
    EXPECT_NEAR(s.peak, claimed, 1e-9 * claimed) << s.quantity << " " << s.joint;
    EXPECT_EQ(s.limit, limit);
    EXPECT_LE(s.share(), 1.0);
  }
}

TEST(MotionFigure, EqualAspectTenInstantsAndTheEndPoints) {
  const Figure f = motion_figure(case1().scene.problem, case1().file);
  expect_finite_inside(f);
  const Group& axes = group(f, "motion-axes");
  const auto xt = marks<TextMark>(axes, "xtick"), yt = marks<TextMark>(axes, "ytick");
  ASSERT_GE(xt.size(), 2u);
  ASSERT_GE(yt.size(), 2u);
  const double px_per_m_x = (xt[1]->at.x - xt[0]->at.x) / (parse_label(xt[1]->text) - parse_label(xt[0]->text));
  const double px_per_m_y = (yt[0]->at.y - yt[1]->at.y) / (parse_label(yt[1]->text) - parse_label(yt[0]->text));
  EXPECT_NEAR(px_per_m_x, px_per_m_y, 1e-6 * px_per_m_x);
  const Group& arm = group(f, "motion-arm");
  EXPECT_EQ(marks<PathMark>(arm, "arm").size() + marks<PathMark>(arm, "arm-end").size(), 10u * 3u);
  EXPECT_EQ(marks<PathMark>(arm, "arm-end").size(), 2u * 3u);
  const Group& trace = group(f, "motion-trace");
  ASSERT_EQ(marks<PathMark>(trace, "ee-trace").size(), 1u);
  EXPECT_EQ(marks<TextMark>(trace, "endpoint-label").size(), 2u);
  // The trace ends at B: the goal's tip, through the same pixel map as the ticks.
  const Vec2 tip = joint_positions(case1().scene.problem.robot, case1().scene.problem.goal).back();
  const Point end = marks<PathMark>(trace, "ee-trace").front()->points.back();
  const double x0 = xt[0]->at.x - px_per_m_x * parse_label(xt[0]->text);
  EXPECT_NEAR(end.x, x0 + px_per_m_x * tip.x(), 0.1);
  const auto obstacles = group(f, "motion-obstacles").marks.size();
  EXPECT_EQ(obstacles, case1().scene.problem.world.polygons.size() + case1().scene.problem.world.circles.size());
  EXPECT_EQ(marks<TextMark>(group(f, "motion-scale-bar"), "scale-label").front()->text, "0.2 m");
}

TEST(MotionFigure, AFailedSearchShowsTheStartAndTheGoal) {
  const Saved failed = saved("paper_case_1", 1);
  ASSERT_EQ(failed.file.status, Status::no_collision_free_path);
  const Figure f = motion_figure(failed.scene.problem, failed.file);
  expect_finite_inside(f);
  EXPECT_EQ(marks<PathMark>(group(f, "motion-arm"), "arm-end").size(), 2u * 3u);
  EXPECT_TRUE(marks<PathMark>(group(f, "motion-trace"), "ee-trace").empty());
  EXPECT_THROW(joints_figure(failed.scene.problem, failed.file), std::invalid_argument);
  const Figure s = search_figure(failed.file);
  EXPECT_EQ(marks<TextMark>(group(s, "path-search"), "note").front()->text, "never escaped zero fitness");
  EXPECT_TRUE(marks<PathMark>(group(s, "path-search"), "escape").empty());
}

TEST(SearchFigure, HistoriesAsStepsWithTheEscapeMarked) {
  const Figure f = search_figure(case1().file);
  expect_finite_inside(f);
  const Group& g = group(f, "path-search");
  const auto history = marks<PathMark>(g, "history");
  ASSERT_EQ(history.size(), 1u);
  const auto escape = marks<PathMark>(g, "escape");
  ASSERT_EQ(escape.size(), 1u);
  const int generation = *case1().file.path.escape_generation();
  EXPECT_EQ(marks<TextMark>(g, "escape-label").front()->text, "escape: generation " + std::to_string(generation));
  // The curve leaves zero exactly at the escape line.
  const auto& pts = history.front()->points;
  const double zero_y = pts.front().y;
  const auto rise = std::find_if(pts.begin(), pts.end(), [&](const Point& p) { return p.y < zero_y - 0.5; });
  ASSERT_NE(rise, pts.end());
  EXPECT_NEAR(rise->x, escape.front()->points.front().x, 1e-9);
  EXPECT_EQ(marks<PathMark>(group(f, "duration-search"), "history").size(), 1u);
}

TEST(SearchFigure, TheDefaultModeShowsItsPathHistoryAndTheExactSolversNote) {
  Scene scene = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");  // sade + exact T
  const Result result = plan(scene.problem, scene.options);
  ASSERT_TRUE(result.success());
  const Figure f = search_figure(from_json(to_json(result), scene.problem));
  expect_finite_inside(f);
  EXPECT_EQ(marks<PathMark>(group(f, "path-search"), "history").size(), 1u);
  const Group& duration = group(f, "duration-search");
  EXPECT_TRUE(marks<PathMark>(duration, "history").empty());
  EXPECT_EQ(marks<TextMark>(duration, "note").front()->text, "the exact solver: no generations");
}

TEST(StudyFigure, OneMarkerPerRun) {
  const Scene scene = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");
  const auto runs = run_study(scene.problem, scene.options, 8, 1);
  const Figure f = study_figure(runs);
  expect_finite_inside(f);
  const Group& escape = group(f, "study-escape");
  int escaped = 0, successes = 0;
  for (const StudyRun& r : runs)
    escaped += r.result.path.escape_generation().has_value(), successes += r.result.success();
  EXPECT_EQ(marks<DotMark>(escape, "run").size(), static_cast<std::size_t>(escaped));
  EXPECT_EQ(marks<PathMark>(escape, "run-failed").size(), runs.size() - static_cast<std::size_t>(escaped));
  EXPECT_EQ(marks<PathMark>(group(f, "study-fitness"), "trajectory-fitness").size(),
            static_cast<std::size_t>(successes));
  for (const TextMark* t : marks<TextMark>(escape, "xtick"))
    EXPECT_EQ(parse_label(t->text), std::round(parse_label(t->text)));
}

TEST(ReportHtml, IsSelfContained) {
  const std::string page = report_html(case1().scene.problem, case1().file);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  for (const char* external : {"<link", " src=", "url(", "@import", "https:", "//cdn", "fetch(", "XMLHttpRequest"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  std::string rest = page;  // the SVG namespace is a name, not a place fetched
  for (std::size_t i; (i = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(i, 26);
  EXPECT_EQ(rest.find("http:"), std::string::npos);
  for (const char* part : {"id=\"stage\"", "id=\"play\"", "id=\"time\"", "id=\"motion-data\"", "id=\"verdict\"",
                           "Every limit holds", "data-frames-played", "class=\"limits\""})
    EXPECT_NE(page.find(part), std::string::npos) << part;
}

// A result file of an older or leaner writer: every key beyond the status, the path and T is
// optional, and an absent one reads as the default (no history, no escape, Options{}).
TEST(ResultReadBack, AbsentKeysTakeTheirDefaults) {
  nlohmann::json j = nlohmann::json::parse(to_json(case1().result));
  j.erase("seed"), j.erase("settings"), j.erase("timing"), j.erase("scene");
  for (const char* key : {"history", "escape_generation", "escape", "evolved"}) j["path"].erase(key);
  for (const char* key : {"history", "escape", "evolved", "binding"}) j["trajectory"].erase(key);
  j["extra_key_from_a_newer_version"] = {{"optimizer", "cmaes"}};
  const Result r = from_json(j.dump(), case1().scene.problem);
  EXPECT_EQ(r.problem, "");
  // Without "settings", the searches are named by path.optimizer and trajectory.search.
  Options named;
  named.path.optimizer = case1().result.options.path.optimizer;
  named.duration.search = case1().result.options.duration.search;
  EXPECT_EQ(settings_text(r.options), settings_text(named));
  EXPECT_TRUE(r.path.history.empty() && r.duration.history.empty());
  EXPECT_FALSE(r.path.escape || r.path.evolved || r.duration.escape || r.duration.evolved);
  EXPECT_FALSE(r.path.escape_generation());
  EXPECT_EQ(r.duration.binding, "");
  EXPECT_EQ(r.timing.total_seconds, 0.0);
  ASSERT_TRUE(r.trajectory);  // what a checker needs is all there
  EXPECT_EQ(r.trajectory->duration(), case1().result.trajectory->duration());
  EXPECT_NO_THROW(search_figure(r));
  EXPECT_NO_THROW(report_html(case1().scene.problem, r));
}

TEST(ResultReadBack, ReadsWhatThePlannerWrote) {
  const Result& r = case1().file;
  const Result& planned = case1().result;
  EXPECT_EQ(r.problem, "paper-case-1");
  EXPECT_EQ(r.options.seed, 7u);
  EXPECT_EQ(r.path.escape_generation(), planned.path.escape_generation());
  EXPECT_EQ(r.path.history, planned.path.history);
  EXPECT_EQ(r.duration.history, planned.duration.history);
  ASSERT_TRUE(r.duration.escape && planned.duration.escape);
  EXPECT_EQ(r.duration.escape->generation, planned.duration.escape->generation);
  EXPECT_EQ(r.options.duration.search, DurationSearch::ga);
  EXPECT_EQ(r.duration.binding, planned.duration.binding);
  EXPECT_TRUE(r.certificates.torque);
  EXPECT_EQ(r.duration.feasible.min, planned.duration.feasible.min);
  EXPECT_EQ(r.duration.feasible.max, planned.duration.feasible.max);
  EXPECT_EQ(settings_text(r.options), settings_text(planned.options));
  EXPECT_EQ(to_json(r), to_json(planned));  // and everything else
}

TEST(ResultReadBack, MalformedKeysAreNamed) {
  const std::string good = to_json(case1().result);
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
      {"seed", [](auto& j) { j["seed"] = -3; }},
      {"scene", [](auto& j) { j["scene"] = 12; }},
      {"path.history[2]", [](auto& j) { j["path"]["history"][2] = "x"; }},
      {"path.history", [](auto& j) { j["path"]["history"] = 0.5; }},
      // escape_generation is read only where the file has no path.escape, which names it too.
      {"path.escape_generation", [](auto& j) { j["path"].erase("escape"), j["path"]["escape_generation"] = 0; }},
      {"path.escape.generation", [](auto& j) { j["path"]["escape"]["generation"] = 0; }},
      {"path.evolved.genes", [](auto& j) { j["path"]["evolved"]["genes"] = "x"; }},
      {"path.evaluations", [](auto& j) { j["path"]["evaluations"] = -1; }},
      {"trajectory.history",
       [](auto& j) {
         j["trajectory"]["history"] = {{"a", 1}};
       }},
      {"trajectory.escape.generation", [](auto& j) { j["trajectory"]["escape"].erase("generation"); }},
      {"trajectory.feasible_duration", [](auto& j) { j["trajectory"]["feasible_duration"] = {1.0}; }},
      {"trajectory.torque_certified", [](auto& j) { j["trajectory"]["torque_certified"] = "yes"; }},
      {"settings", [](auto& j) { j["settings"] = 3; }},
      {"settings.samples", [](auto& j) { j["settings"]["samples"] = "many"; }},
      {"settings.optimizer", [](auto& j) { j["settings"]["optimizer"] = "ga"; }},
      {"settings.duration_range", [](auto& j) { j["settings"]["duration_range"] = {0.0}; }},
      {"certificate.intervals", [](auto& j) { j["certificate"]["intervals"] = 1.5; }},
      {"time_limit_reached", [](auto& j) { j["time_limit_reached"] = "no"; }},
      {"timing.total_seconds", [](auto& j) { j["timing"]["total_seconds"] = "fast"; }},
  };
  for (const auto& [key, spoil] : cases) {
    nlohmann::json j = nlohmann::json::parse(good);
    spoil(j);
    try {
      from_json(j.dump(), case1().scene.problem, "some/result.json");
      ADD_FAILURE() << key << " was accepted";
    } catch (const ResultError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("some/result.json: " + key + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(WriteReport, RefusesAResultOfAnotherArmAndWritesNothing) {
  const Scene five = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/five_links.yaml");
  const fs::path dir = fs::temp_directory_path() / ("heptaplan_figures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // A result file of the 3-link arm is refused when read for the 5-link one ...
  EXPECT_THROW(from_json(to_json(case1().result), five.problem), ResultError);
  // ... and a Result of it is not drawn for it: the trajectory does not fit, nothing is written.
  EXPECT_THROW(write_report(dir, five.problem, case1().file), std::invalid_argument);
  EXPECT_THROW(report_html(five.problem, case1().file), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir));
  const auto written = write_report(dir, case1().scene.problem, case1().file, true);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"motion.svg", "joints.svg", "search.svg", "report.html", "motion.png",
                                          "joints.png", "search.png"}));
  EXPECT_EQ(written.size(), names.size());
  const Saved failed = saved("paper_case_1", 1);  // no trajectory: the stale joints figures go
  write_report(dir, failed.scene.problem, failed.file, true);
  EXPECT_FALSE(fs::exists(dir / "joints.svg"));
  EXPECT_FALSE(fs::exists(dir / "joints.png"));
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

TEST(ReportHtml, ATamperedResultIsShownOverItsLimits) {
  // The page recomputes every peak from the coefficients and T; it does not take the file's word.
  nlohmann::json j = nlohmann::json::parse(to_json(case1().result));
  // Jerk scales as 1/T^3: 96.3% of its limit becomes 188%.
  j["trajectory"]["duration"] = 0.8 * j["trajectory"]["duration"].get<double>();
  const Result fast = from_json(j.dump(), case1().scene.problem);
  const std::string page = report_html(case1().scene.problem, fast);
  EXPECT_NE(page.find("A limit is exceeded"), std::string::npos);
  EXPECT_EQ(page.find("Every limit holds"), std::string::npos);
  EXPECT_NE(page.find("class=\"over\""), std::string::npos);
  const Figure joints = joints_figure(case1().scene.problem, fast);  // kept alive: marks() points into it
  const auto notes = marks<TextMark>(group(joints, "joints-jerk"), "panel-peak");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes.front()->text.find(": OVER"), std::string::npos) << notes.front()->text;
  EXPECT_EQ(notes.front()->color.r, kOkabeIto[1].r);
}
