// A figure as plain data: paths, dots and text in pixel coordinates (y down), grouped, with
// the data -> pixel scales and "nice" ticks the plots are laid out with. Two backends draw it:
// SVG text (to_svg) and PNG through cairo (to_png).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace heptaplan {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};
constexpr Rgb rgb(std::uint32_t hex) {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex)};
}

// The Okabe–Ito colour-blind-safe palette, in the order joints get it (yellow last: it is the
// faintest on white).
inline constexpr Rgb kOkabeIto[] = {rgb(0x0072B2), rgb(0xD55E00), rgb(0x009E73), rgb(0xCC79A7),
                                    rgb(0xE69F00), rgb(0x56B4E9), rgb(0x000000), rgb(0xF0E442)};
Rgb joint_color(int joint);  // 0-based

struct Point {
  double x = 0, y = 0;
};

struct Stroke {
  Rgb color;
  double width = 1.0;
  double opacity = 1.0;
  std::vector<double> dash;  // on, off, ... in px; empty = solid
  double dash_offset = 0.0;
};
struct Fill {
  Rgb color;
  double opacity = 1.0;
};

// `role` becomes the SVG class (tests find curves, limits and ticks by it); `joint` (1-based,
// 0 = none) becomes data-joint.
struct PathMark {
  std::vector<Point> points;
  bool closed = false;
  std::optional<Stroke> stroke;
  std::optional<Fill> fill;
  std::string role;
  int joint = 0;
};
struct DotMark {
  Point center;
  double radius = 2.0;
  std::optional<Stroke> stroke;
  std::optional<Fill> fill;
  std::string role;
};
enum class Anchor { start, middle, end };
struct TextMark {
  Point at;          // the baseline point that `anchor` refers to
  std::string text;  // UTF-8
  double size = 12.0;
  Rgb color = rgb(0x222222);
  Anchor anchor = Anchor::start;
  bool bold = false;
  double rotate = 0.0;  // degrees, counter-clockwise about `at`
  std::string role;
};
using Mark = std::variant<PathMark, DotMark, TextMark>;

struct Group {
  std::string id;    // SVG id (may be empty)
  std::string role;  // SVG class
  std::string data;  // SVG data-quantity (e.g. "torque"), for tests and the report's script
  std::vector<Mark> marks;
};

struct Figure {
  double width = 640, height = 480;  // px
  std::string title;                 // SVG <title>, for screen readers
  std::vector<Group> groups;
};

// A linear map from data [d0, d1] to pixels [p0, p1].
struct Scale {
  double d0 = 0, d1 = 1, p0 = 0, p1 = 1;
  double operator()(double v) const { return p0 + (v - d0) * (p1 - p0) / (d1 - d0); }
};

struct Ticks {
  std::vector<double> values;  // ascending multiples of step within [lo, hi]
  double step = 1.0;           // 1, 2 or 5 times a power of ten
};
// About `target` ticks for [lo, hi] (lo < hi) with a 1-2-5 step.
Ticks nice_ticks(double lo, double hi, int target = 5);
// [lo, hi] widened to the nearest multiples of the nice step.
std::pair<double, double> nice_range(double lo, double hi, int target = 5);
// A tick value with as many decimals as the step needs, a true minus sign, never "-0".
std::string tick_label(double value, double step);
// Rough advance width of UTF-8 text in the figures' sans-serif font, for layout.
double text_width(const std::string& text, double size);

std::string to_svg(const Figure& figure);
// PNG bytes, `scale` device pixels per figure pixel.
std::string to_png(const Figure& figure, double scale = 2.0);

}  // namespace heptaplan
