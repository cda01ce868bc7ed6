// The figures of a piecewise result: joints.svg marks each knot with a dashed vertical line at
// t = r T in every panel (one "knot" legend entry), motion.svg draws the arm at each knot in a
// colour of its own, report.html names the pieces and knots; a one-piece result has none of it.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "piecewise_fixture.hpp"
#include "report/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace heptaplan;

namespace {

struct Case {
  Scene scene;
  Result one, pieces;  // the plan, and the same motion cut at r = 0.37 and 0.8
};

const Case& planned() {
  static const Case c = [] {
    Case out{load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml"), {}, {}};
    out.one = plan(out.scene.problem, out.scene.options);
    out.pieces = test_paths::cut_result(out.one, {0.37, 0.8});
    return out;
  }();
  return c;
}

template <class T>
std::vector<const T*> marks(const Figure& f, const std::string& role, const std::string& group = "") {
  std::vector<const T*> out;
  for (const Group& g : f.groups)
    if (group.empty() || g.id == group)
      for (const Mark& m : g.marks)
        if (const T* x = std::get_if<T>(&m); x && x->role == role) out.push_back(x);
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

int legend_entries(const Figure& f, const std::string& label) {
  int n = 0;
  for (const Group& g : f.groups)
    for (const Mark& m : g.marks)
      if (const auto* t = std::get_if<TextMark>(&m); t && t->text == label) ++n;
  return n;
}

}  // namespace

TEST(FiguresOfPieces, JointsMarkEachKnotInEveryPanelAtItsTime) {
  const Case& c = planned();
  const Figure f = joints_figure(c.scene.problem, c.pieces);
  EXPECT_EQ(legend_entries(f, "knot"), 1);
  for (const Group& g : f.groups) {
    if (g.role != "panel") continue;
    const Figure panel{0, 0, "", {g}};
    const auto knots = marks<PathMark>(panel, "knot");
    ASSERT_EQ(knots.size(), 2u) << g.id;
    // The curves run from t = 0 to t = T across the panel: the knot sits at r of that width.
    const auto curve = marks<PathMark>(panel, "curve");
    ASSERT_FALSE(curve.empty());
    const double x0 = curve[0]->points.front().x, x1 = curve[0]->points.back().x;
    for (std::size_t i = 0; i < 2; ++i) {
      const PathMark& k = *knots[i];
      ASSERT_EQ(k.points.size(), 2u);
      EXPECT_EQ(k.points[0].x, k.points[1].x);  // vertical
      EXPECT_NEAR((k.points[0].x - x0) / (x1 - x0), i == 0 ? 0.37 : 0.8, 1e-12) << g.id;
      ASSERT_TRUE(k.stroke && !k.stroke->dash.empty()) << "dashed";
      EXPECT_LT(k.stroke->width, 1.4);  // thinner than the limits and the curves
    }
  }
  const std::string svg = to_svg(f);
  EXPECT_EQ(count(svg, "class=\"knot\""), 10u);
}

TEST(FiguresOfPieces, MotionDrawsTheArmAtEachKnotInItsOwnColour) {
  const Case& c = planned();
  const Figure f = motion_figure(c.scene.problem, c.pieces);
  EXPECT_EQ(legend_entries(f, "arm at a knot (pieces meet)"), 1);
  const auto knot_links = marks<PathMark>(f, "arm-knot", "motion-arm");
  ASSERT_EQ(knot_links.size(), 2u * 3u);  // two knots, three links each
  std::vector<const PathMark*> others = marks<PathMark>(f, "arm", "motion-arm");
  for (const PathMark* m : marks<PathMark>(f, "arm-end", "motion-arm")) others.push_back(m);
  const Rgb colour = knot_links[0]->stroke->color;
  for (const PathMark* m : others) {
    const Rgb o = m->stroke->color;
    EXPECT_FALSE(o.r == colour.r && o.g == colour.g && o.b == colour.b) << "an arm in the knots' colour";
  }
  // Each drawn link points along its absolute angle at the knot (y is down in pixels), from the
  // plan the pieces were cut from, and the links' drawn lengths keep the robot's proportions.
  const JointPath& path = c.one.trajectory->path();
  const Robot& robot = c.scene.problem.robot;
  for (std::size_t i = 0; i < 2; ++i) {
    const double r = i == 0 ? 0.37 : 0.8;
    double phi = 0.0, first_length = 0.0;
    for (int k = 0; k < 3; ++k) {
      phi += path.value(k, r);
      const PathMark& link = *knot_links[i * 3 + static_cast<std::size_t>(k)];
      const double dx = link.points[1].x - link.points[0].x, dy = link.points[1].y - link.points[0].y;
      const double drawn = std::atan2(-dy, dx), length = std::hypot(dx, dy);
      EXPECT_NEAR(std::remainder(drawn - phi, 2 * std::numbers::pi), 0.0, 1e-9) << "knot " << i << " link " << k;
      if (k == 0) first_length = length;
      EXPECT_NEAR(length / first_length, robot.links[static_cast<std::size_t>(k)].length / robot.links[0].length, 1e-9);
    }
  }
}

TEST(FiguresOfPieces, TheReportNamesThePiecesAndKnots) {
  const Case& c = planned();
  const std::string page = report_html(c.scene.problem, c.pieces);
  EXPECT_NE(page.find("3 pieces, knots at r = 0.37, 0.8"), std::string::npos);
  EXPECT_EQ(report_html(c.scene.problem, c.one).find("pieces, knots at"), std::string::npos);
}

TEST(FiguresOfPieces, AOnePieceResultHasNoKnotMarks) {
  const Case& c = planned();
  const std::string joints = to_svg(joints_figure(c.scene.problem, c.one));
  const std::string motion = to_svg(motion_figure(c.scene.problem, c.one));
  EXPECT_EQ(joints.find("knot"), std::string::npos);
  EXPECT_EQ(motion.find("knot"), std::string::npos);
  // The cut path draws the same curves (the same motion): only the knot marks are new.
  const std::string cut = to_svg(motion_figure(c.scene.problem, c.pieces));
  EXPECT_NE(cut.find("class=\"arm-knot\""), std::string::npos);
}
