// The SVG backend: one element per mark, a class per role, numbers to 0.1 px.
#include "report/figure.hpp"

#include "report/markup.hpp"

#include <charconv>
#include <cstdio>
#include <type_traits>

namespace heptaplan {
namespace {

// x to 0.1 px, without a trailing zero ("12.5", "3", never "-0").
void number(std::string& out, double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, 1);
  if (ec != std::errc()) return out.append("0"), void();
  char* n = end;
  while (n[-1] == '0') --n;
  if (n[-1] == '.') --n;
  if (n - buffer == 2 && buffer[0] == '-' && buffer[1] == '0') return out.append("0"), void();
  out.append(buffer, n);
}

void color(std::string& out, const Rgb& c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  out += buffer;
}

void attribute(std::string& out, const char* name, const std::string& value) {
  if (value.empty()) return;
  out.append(" ").append(name).append("=\"");
  markup::append_escaped(out, value);
  out += '"';
}

void paint(std::string& out, const std::optional<Stroke>& stroke, const std::optional<Fill>& fill) {
  out += " fill=\"";
  if (fill)
    color(out, fill->color);
  else
    out += "none";
  out += '"';
  if (fill && fill->opacity < 1) out += " fill-opacity=\"", number(out, fill->opacity), out += '"';
  if (!stroke) return;
  out += " stroke=\"", color(out, stroke->color), out += "\" stroke-width=\"", number(out, stroke->width), out += '"';
  if (stroke->opacity < 1) out += " stroke-opacity=\"", number(out, stroke->opacity), out += '"';
  if (!stroke->dash.empty()) {
    out += " stroke-dasharray=\"";
    for (std::size_t i = 0; i < stroke->dash.size(); ++i) {
      if (i) out += ' ';
      number(out, stroke->dash[i]);
    }
    out += '"';
    if (stroke->dash_offset != 0) out += " stroke-dashoffset=\"", number(out, stroke->dash_offset), out += '"';
  }
}

void mark(std::string& out, const PathMark& p) {
  if (p.points.empty()) return;
  out += "<path";
  attribute(out, "class", p.role);
  if (p.joint) attribute(out, "data-joint", std::to_string(p.joint));
  out += " d=\"";
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    out += i ? " L" : "M";
    number(out, p.points[i].x);
    out += ' ';
    number(out, p.points[i].y);
  }
  if (p.closed) out += " Z";
  out += '"';
  paint(out, p.stroke, p.fill);
  if (p.stroke && p.stroke->dash.empty()) out += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  out += "/>\n";
}

void mark(std::string& out, const DotMark& d) {
  out += "<circle";
  attribute(out, "class", d.role);
  out += " cx=\"", number(out, d.center.x), out += "\" cy=\"", number(out, d.center.y);
  out += "\" r=\"", number(out, d.radius), out += '"';
  paint(out, d.stroke, d.fill);
  out += "/>\n";
}

void mark(std::string& out, const TextMark& t) {
  out += "<text";
  attribute(out, "class", t.role);
  out += " x=\"", number(out, t.at.x), out += "\" y=\"", number(out, t.at.y);
  out += "\" font-size=\"", number(out, t.size), out += "\" fill=\"", color(out, t.color), out += '"';
  if (t.anchor != Anchor::start) out += t.anchor == Anchor::middle ? " text-anchor=\"middle\"" : " text-anchor=\"end\"";
  if (t.bold) out += " font-weight=\"bold\"";
  if (t.rotate != 0) {
    out += " transform=\"rotate(", number(out, -t.rotate), out += ' ';
    number(out, t.at.x), out += ' ', number(out, t.at.y), out += ")\"";
  }
  out += '>';
  markup::append_escaped(out, t.text);
  out += "</text>\n";
}

// More than the text of the figure will take, so that it is allocated once: pages reserved but
// never written cost nothing, while each doubling of a growing string writes fresh ones.
std::size_t room(const Figure& f) {
  std::size_t size = 1024 + f.title.size();
  for (const Group& g : f.groups) {
    size += 128 + g.id.size() + g.role.size() + g.data.size();
    for (const Mark& m : g.marks)
      std::visit(
          [&](const auto& x) {
            size += 384 + x.role.size();
            if constexpr (std::is_same_v<std::decay_t<decltype(x)>, PathMark>) size += 32 * x.points.size();
            if constexpr (std::is_same_v<std::decay_t<decltype(x)>, TextMark>) size += 6 * x.text.size();
          },
          m);
  }
  return size;
}

}  // namespace

std::string to_svg(const Figure& f) {
  std::string out;
  out.reserve(room(f));
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  number(out, f.width), out += "\" height=\"", number(out, f.height), out += "\" viewBox=\"0 0 ";
  number(out, f.width), out += ' ', number(out, f.height);
  out += "\" font-family=\"DejaVu Sans, Verdana, Arial, sans-serif\">\n";
  if (!f.title.empty()) out += "<title>", markup::append_escaped(out, f.title), out += "</title>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (const Group& g : f.groups) {
    out += "<g";
    attribute(out, "id", g.id);
    attribute(out, "class", g.role);
    attribute(out, "data-quantity", g.data);
    out += ">\n";
    for (const Mark& m : g.marks) std::visit([&](const auto& x) { mark(out, x); }, m);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace heptaplan
