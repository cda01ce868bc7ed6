// heptaplan_png, the PNG backend: the same marks through cairo's image surface. Built as a module
// that links cairo alone (png_boundary.hpp); to_png (png_module.cpp) loads it on first use.
#include "report/png_boundary.hpp"

#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace heptaplan {
namespace {

void source(cairo_t* cr, const Rgb& c, double opacity) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, opacity);
}

void paint(cairo_t* cr, const std::optional<Stroke>& stroke, const std::optional<Fill>& fill) {
  if (fill) {
    source(cr, fill->color, fill->opacity);
    cairo_fill_preserve(cr);
  }
  if (stroke) {
    source(cr, stroke->color, stroke->opacity);
    cairo_set_line_width(cr, stroke->width);
    cairo_set_dash(cr, stroke->dash.data(), static_cast<int>(stroke->dash.size()), stroke->dash_offset);
    cairo_set_line_cap(cr, stroke->dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    cairo_stroke_preserve(cr);
  }
  cairo_new_path(cr);
}

void mark(cairo_t* cr, const PathMark& p) {
  if (p.points.empty()) return;
  cairo_move_to(cr, p.points[0].x, p.points[0].y);
  for (std::size_t i = 1; i < p.points.size(); ++i) cairo_line_to(cr, p.points[i].x, p.points[i].y);
  if (p.closed) cairo_close_path(cr);
  paint(cr, p.stroke, p.fill);
}

void mark(cairo_t* cr, const DotMark& d) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, d.center.x, d.center.y, d.radius, 0.0, 2.0 * std::numbers::pi);
  paint(cr, d.stroke, d.fill);
}

void mark(cairo_t* cr, const TextMark& t) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         t.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, t.size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, t.text.c_str(), &e);
  const double shift = t.anchor == Anchor::start ? 0.0 : t.anchor == Anchor::middle ? e.x_advance / 2 : e.x_advance;
  cairo_save(cr);
  cairo_translate(cr, t.at.x, t.at.y);
  cairo_rotate(cr, -t.rotate * std::numbers::pi / 180.0);
  cairo_move_to(cr, -shift, 0.0);
  source(cr, t.color, 1.0);
  cairo_show_text(cr, t.text.c_str());
  cairo_restore(cr);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// cairo keeps its fonts (and fontconfig's patterns) for the life of the process; hand them
// back at exit so leak checkers see a clean process.
void release_fonts_at_exit() {
  static const bool registered = std::atexit([] {
                                   cairo_debug_reset_static_data();
                                   FcFini();
                                 }) == 0;
  (void)registered;
}

bool draw(const Figure& f, double scale, std::string& png, std::string& error) try {
  release_fonts_at_exit();
  const int w = static_cast<int>(std::lround(f.width * scale)), h = static_cast<int>(std::lround(f.height * scale));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), cairo_destroy);
  cairo_t* cr = context.get();
  cairo_scale(cr, scale, scale);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Group& g : f.groups)
    for (const Mark& m : g.marks) std::visit([&](const auto& x) { mark(cr, x); }, m);
  png.clear();
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS ||
      cairo_surface_write_to_png_stream(surface.get(), append, &png) != CAIRO_STATUS_SUCCESS) {
    error = cairo_status_to_string(cairo_status(cr));
    return false;
  }
  return true;
} catch (const std::exception& e) {  // no exception crosses the module's boundary
  error = e.what();
  return false;
}

}  // namespace
}  // namespace heptaplan

extern "C" __attribute__((visibility("default"))) const heptaplan::png_boundary::Entry* heptaplan_png_entry() {
  static constexpr heptaplan::png_boundary::Entry entry{heptaplan::png_boundary::kVersion, HEPTAPLAN_BUILD_ID,
                                                        heptaplan::png_boundary::layout(), &heptaplan::draw};
  return &entry;
}
