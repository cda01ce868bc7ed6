#include "report/plot.hpp"

namespace heptaplan::plot {

Axes make_axes(double left, double top, double width, double height, double x0, double x1, double y0, double y1,
               int xticks, int yticks) {
  Axes a{left, top, width, height, {x0, x1, left, left + width}, {y0, y1, top + height, top}, {}, {}};
  a.xticks = nice_ticks(x0, x1, xticks);
  a.yticks = nice_ticks(y0, y1, yticks);
  return a;
}

PathMark line(std::vector<Point> points, const Rgb& color, double width, const std::string& role,
              std::vector<double> dash, int joint) {
  PathMark p;
  p.points = std::move(points);
  p.stroke = Stroke{color, width, 1.0, std::move(dash)};
  p.role = role;
  p.joint = joint;
  return p;
}

TextMark text(Point at, std::string s, double size, Anchor anchor, Rgb color, const std::string& role) {
  TextMark t;
  t.at = at;
  t.text = std::move(s);
  t.size = size;
  t.anchor = anchor;
  t.color = color;
  t.role = role;
  return t;
}

void draw_axes(Group& g, const Axes& a, bool x_labels) {
  for (double v : a.yticks.values) {
    const double y = a.y(v);
    g.marks.push_back(line({{a.left, y}, {a.right(), y}}, kGrid, 1.0, "grid"));
    g.marks.push_back(line({{a.left - 4, y}, {a.left, y}}, kInk, 1.0, "tick"));
    g.marks.push_back(text({a.left - 7, y + 4}, tick_label(v, a.yticks.step), kSmall, Anchor::end, kInk, "ytick"));
  }
  for (double v : a.xticks.values) {
    const double x = a.x(v);
    g.marks.push_back(line({{x, a.top}, {x, a.bottom()}}, kGrid, 1.0, "grid"));
    g.marks.push_back(line({{x, a.bottom()}, {x, a.bottom() + 4}}, kInk, 1.0, "tick"));
    if (x_labels)
      g.marks.push_back(
          text({x, a.bottom() + 17}, tick_label(v, a.xticks.step), kSmall, Anchor::middle, kInk, "xtick"));
  }
  g.marks.push_back(line({{a.left, a.top}, {a.left, a.bottom()}, {a.right(), a.bottom()}}, kInk, 1.0, "frame"));
}

void label_x(Group& g, const Axes& a, const std::string& s) {
  g.marks.push_back(text({a.left + a.width / 2, a.bottom() + 36}, s, kFont, Anchor::middle, kInk, "xlabel"));
}

void label_y(Group& g, const Axes& a, const std::string& s) {
  double widest = 0;
  for (double v : a.yticks.values) widest = std::max(widest, text_width(tick_label(v, a.yticks.step), kSmall));
  TextMark t = text({a.left - widest - 16, a.top + a.height / 2}, s, kFont, Anchor::middle, kInk, "ylabel");
  t.rotate = 90;
  g.marks.push_back(t);
}

Mark marker(Key key, Point p, const Rgb& color, const std::string& role) {
  constexpr double r = 4.0;
  switch (key) {
    case Key::dot: return DotMark{p, r, stroke(rgb(0xffffff), 1.0), Fill{color}, role};
    case Key::square:
      return PathMark{{{p.x - r, p.y - r}, {p.x + r, p.y - r}, {p.x + r, p.y + r}, {p.x - r, p.y + r}},
                      true,
                      stroke(rgb(0xffffff), 1.0),
                      Fill{color},
                      role,
                      0};
    case Key::cross:
      return line({{p.x - r, p.y - r}, {p.x + r, p.y + r}, {p.x, p.y}, {p.x - r, p.y + r}, {p.x + r, p.y - r}}, color,
                  2.0, role);
    case Key::line: break;
  }
  return line({{p.x - 11, p.y}, {p.x + 11, p.y}}, color, 2.0, role);
}

double legend(Group& g, double x, double y, const std::vector<LegendEntry>& entries, double right) {
  const double x0 = x;
  for (const LegendEntry& e : entries) {
    if (x > x0 && x + 28 + text_width(e.label, kFont) > right) x = x0, y += 20;
    if (e.key != Key::line) {
      g.marks.push_back(marker(e.key, {x + 11, y - 4}, e.color, "legend-key"));
      g.marks.push_back(text({x + 22, y}, e.label, kFont, Anchor::start, kInk, "legend"));
      x += 22 + text_width(e.label, kFont) + 18;
      continue;
    }
    g.marks.push_back(line({{x, y - 4}, {x + 22, y - 4}}, e.color, e.width, "legend-key", e.dash));
    g.marks.push_back(text({x + 28, y}, e.label, kFont, Anchor::start, kInk, "legend"));
    x += 28 + text_width(e.label, kFont) + 18;
  }
  return y;
}

}  // namespace heptaplan::plot
