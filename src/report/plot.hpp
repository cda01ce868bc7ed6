// Axes for the figures (private): a plot rectangle with data scales, grid, ticks and labels.
#pragma once

#include "report/figure.hpp"

#include <string>
#include <vector>

namespace heptaplan::plot {

inline constexpr Rgb kInk = rgb(0x222222), kMuted = rgb(0x666666), kGrid = rgb(0xe6e6e6);
inline constexpr double kFont = 12.0, kSmall = 11.0;

struct Axes {
  double left = 0, top = 0, width = 0, height = 0;  // the plot rectangle, px
  Scale x, y;
  Ticks xticks, yticks;
  Point at(double u, double v) const { return {x(u), y(v)}; }
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// Axes over [x0, x1] x [y0, y1] exactly (widen the ranges first with nice_range if wanted).
Axes make_axes(double left, double top, double width, double height, double x0, double x1, double y0, double y1,
               int xticks = 6, int yticks = 4);

// Grid, frame, tick marks; tick labels on the x axis when `x_labels`.
void draw_axes(Group& g, const Axes& a, bool x_labels = true);
// A label under the x axis and a rotated one left of the y tick labels.
void label_x(Group& g, const Axes& a, const std::string& text);
void label_y(Group& g, const Axes& a, const std::string& text);

inline Stroke stroke(const Rgb& color, double width) {
  Stroke s;
  s.color = color;
  s.width = width;
  return s;
}
PathMark line(std::vector<Point> points, const Rgb& color, double width, const std::string& role,
              std::vector<double> dash = {}, int joint = 0);
TextMark text(Point at, std::string s, double size = kFont, Anchor anchor = Anchor::start, Rgb color = kInk,
              const std::string& role = "");

// A row of legend entries (a short line sample and a label) starting at (x, y).
enum class Key { line, dot, square, cross };
struct LegendEntry {
  std::string label;
  Rgb color;
  std::vector<double> dash;
  double width = 2.0;
  Key key = Key::line;
};
// The point markers of the scatter plots, centred on p.
Mark marker(Key key, Point p, const Rgb& color, const std::string& role);
// Entries wrap to a new row 20 px lower before passing `right`; returns the last row's y.
double legend(Group& g, double x, double y, const std::vector<LegendEntry>& entries, double right = 1e9);

}  // namespace heptaplan::plot
