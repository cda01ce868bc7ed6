// report.html: one self-contained page (inline CSS, script, SVG and frame data; nothing is
// fetched) with the arm animated on a canvas, the figures and the numbers. The page itself is
// src/report/assets/report.html; this file builds the texts its placeholders stand for.
#include "heptaplan/kinematics.hpp"
#include "report/figures.hpp"

#include "heptaplan/io/result.hpp"
#include "report/assets.hpp"
#include "report/markup.hpp"
#include "report/placeholders.hpp"
#include "report/report_detail.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace heptaplan {
namespace {

constexpr int kFrames = 301;  // evenly spaced in time; the script interpolates between them

std::string html(const std::string& text) { return markup::escaped(text); }

std::string format(const char* pattern, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, x);
  return buffer;
}

double rounded(double x) { return std::round(x * 1e5) / 1e5; }

// What the script draws: obstacles, the arm at each frame, the end-effector trace, all in metres.
nlohmann::json frames_json(const Problem& s, const Result& r) {
  using nlohmann::json;
  json polygons = json::array(), circles = json::array(), frames = json::array();
  for (const Polygon& p : s.world.polygons) {
    json v = json::array();
    for (const Vec2& x : p.vertices) v.push_back({rounded(x.x()), rounded(x.y())});
    polygons.push_back(v);
  }
  for (const Circle& c : s.world.circles)
    circles.push_back({rounded(c.center.x()), rounded(c.center.y()), rounded(c.radius)});
  const auto flat = [](const std::vector<Vec2>& p) {
    json out = json::array();
    for (const Vec2& v : p) out.push_back(rounded(v.x())), out.push_back(rounded(v.y()));
    return out;
  };
  if (r.path.path && r.path.path->dof() == s.robot.dof()) {
    const JointPath& path = *r.path.path;
    std::vector<double> q(static_cast<std::size_t>(s.robot.dof()));
    for (int i = 0; i < kFrames; ++i) {
      path.evaluate(static_cast<double>(i) / (kFrames - 1), 0, q);
      frames.push_back(flat(joint_positions(s.robot, q)));
    }
  }
  json radius = json::array();
  for (const Link& l : s.robot.links) radius.push_back(l.radius);
  return {{"duration", r.trajectory ? json(r.trajectory->duration()) : json(nullptr)},
          {"frames", frames},
          {"start", flat(joint_positions(s.robot, s.start))},
          {"goal", flat(joint_positions(s.robot, s.goal))},
          {"polygons", polygons},
          {"circles", circles},
          {"radius", radius}};
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th scope=\"row\">" + html(name) + "</th><td>" + value + "</td></tr>\n";
}

// Whether every joint stays in its range for the whole motion (exact extrema), and the ranges.
bool within_ranges(const Problem& s, const Result& r, std::string* cells) {
  bool all = true;
  if (!r.path.path) return all;
  const JointPath& path = *r.path.path;
  for (int k = 0; k < path.dof(); ++k) {
    const auto [lo, hi] = path.range(k);
    const Link& link = s.robot.links[static_cast<std::size_t>(k)];
    const bool ok = lo >= link.joint_min && hi <= link.joint_max;
    all = all && ok;
    if (cells)
      *cells += std::string("<td class=\"") + (ok ? "ok" : "over") + "\"><span class=\"pct\">" + format("%.3f", lo) +
                " \u2013 " + format("%.3f", hi) + "</span><span class=\"abs\">" + (ok ? "within " : "OUTSIDE ") +
                format("[%.4g, ", link.joint_min) + format("%.4g]", link.joint_max) + "</span></td>";
  }
  return all;
}

// The limits table: a row per quantity, a column per joint; each peak against its limit.
std::string limits_table(const Problem& s, const Result& r, const std::vector<LimitShare>& shares) {
  if (shares.empty()) return "<p class=\"note\">No trajectory: nothing to compare with the limits.</p>\n";
  std::string out =
      "<table class=\"limits\"><caption>Peaks over the whole motion, as a share of each limit</caption>\n"
      "<thead><tr><th scope=\"col\">quantity</th>";
  for (int k = 1; k <= s.robot.dof(); ++k) out += "<th scope=\"col\">joint " + std::to_string(k) + "</th>";
  out += "</tr></thead><tbody>\n<tr><th scope=\"row\">angle <span class=\"unit\">(rad)</span></th>";
  within_ranges(s, r, &out);
  out += "</tr>\n";
  const char* units[] = {"rad/s", "rad/s\u00b2", "rad/s\u00b3", "N\u00b7m"};
  int q = 0;
  for (const char* quantity : {"velocity", "acceleration", "jerk", "torque"}) {
    out += "<tr><th scope=\"row\">" + std::string(quantity) + " <span class=\"unit\">(" + units[q++] + ")</span></th>";
    for (const LimitShare& l : shares) {
      if (l.quantity != quantity) continue;
      const double pct = 100.0 * l.share();
      out += "<td class=\"" + std::string(l.share() <= 1.0 ? "ok" : "over") + "\"><span class=\"pct\">" +
             format("%.1f%%", pct) +
             "</span><span class=\"bar\"><span style=\"width:" + format("%.1f", std::min(pct, 100.0)) +
             "%\"></span></span><span class=\"abs\">" + format("%.4g", l.peak) + " of " + format("%g", l.limit) +
             "</span></td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

// A failed search's obstruction: what stood in the way of its closest candidate, what to try.
std::string obstruction_list(const Obstruction& o) {
  std::string out = "<ul class=\"obstruction\" id=\"obstruction\">\n";
  for (const Contact& c : o.contacts) out += "<li>" + html(describe(c)) + "</li>\n";
  for (const JointExcursion& e : o.excursions) out += "<li>" + html(describe(e)) + "</li>\n";
  for (const std::string& advice : o.advice) out += "<li>Try: " + html(advice) + "</li>\n";
  return out + "</ul>\n";
}

std::string verdict(const Problem& s, const Result& r, const std::vector<LimitShare>& shares) {
  if (!r.success())
    return "<p class=\"verdict bad\" id=\"verdict\">No trajectory: " +
           html(r.status == Status::no_collision_free_path ? "the path search found no collision-free path"
                                                           : "no duration meets every limit on the path found") +
           " (status <code>" + html(to_string(r.status)) + "</code>).</p>\n" +
           (r.path.obstruction ? obstruction_list(*r.path.obstruction) : std::string());
  const LimitShare* worst = nullptr;
  for (const LimitShare& l : shares)
    if (!worst || l.share() > worst->share()) worst = &l;
  const bool holds = worst && worst->share() <= 1.0 && within_ranges(s, r, nullptr);
  return std::string("<p class=\"verdict ") + (holds ? "good" : "bad") + "\" id=\"verdict\">" +
         (holds ? "Every limit holds: every joint within its range, " : "A limit is exceeded: ") +
         std::to_string(shares.size()) + " peaks, the largest " + worst->quantity + " of joint " +
         std::to_string(worst->joint) + " at " + format("%.1f%%", 100.0 * worst->share()) + " of its limit." +
         (r.certificates.clearance ? " Certified clearance " + format("%.3g", 1e3 * *r.certificates.clearance) + " mm."
                                   : std::string()) +
         "</p>\n";
}

// "N pieces, knots at r = a, b, ...": where the polynomials of a piecewise path meet.
std::string pieces_text(const JointPath& path) {
  std::string out = std::to_string(path.pieces.size()) + " pieces, knots at r = ";
  const std::vector<double> knots = path.knots();
  for (std::size_t i = 0; i < knots.size(); ++i) out += (i ? ", " : "") + format("%.4g", knots[i]);
  return out;
}

std::string summary_table(const Problem& s, const Result& r) {
  std::string out = "<table class=\"summary\"><caption>The plan</caption><tbody>\n";
  const bool has_path = r.path.path.has_value();
  out += row("status", "<code>" + html(to_string(r.status)) + "</code>");
  out += row("duration T", r.trajectory ? format("%.4f s", r.trajectory->duration()) : "none");
  if (has_path) out += row("path fitness (Eq. 8)", format("%.6f", r.path.fitness));
  if (has_path && r.path.path->piecewise()) out += row("path", pieces_text(*r.path.path));
  if (r.trajectory) out += row("trajectory fitness F2 (Eq. 11)", format("%.6f", r.duration.fitness));
  const auto& clearance = r.certificates.clearance;
  // A certified lower bound, within the certificate's tolerance of the true minimum.
  out += row("certified clearance",
             clearance ? "&ge; " + format("%.6f m", *clearance) + format(" (within %g m)", r.certificates.tolerance)
             : s.world.empty() ? "no obstacles"
                               : "none");
  const auto escape = r.path.escape_generation();
  out += row("path search escape", escape        ? html(r.path.history_unit) + " " + std::to_string(*escape)
                                   : r.path.path ? "not recorded"
                                                 : "never escaped zero fitness");
  const std::string evaluations = std::to_string(r.path.evaluations);
  out += row("path search evaluations", r.path.escape_evaluations
                                            ? std::to_string(*r.path.escape_evaluations) +
                                                  " to the first certified path, " + evaluations + " in all"
                                            : evaluations);
  if (r.duration.escape)
    out += row("duration search escape", "generation " + std::to_string(r.duration.escape->generation));
  const bool exact = r.options.duration.search == DurationSearch::exact;
  out += row("duration search", exact ? "exact solver" : "the paper's GA");
  if (has_path)
    out += row("feasible T", format("[%.4f, ", r.duration.feasible.min) + format("%.4f] s", r.duration.feasible.max));
  if (!r.duration.binding.empty()) out += row("shortest T set by", html(r.duration.binding));
  if (has_path) out += row("torque certified for every t", r.certificates.torque ? "yes" : "no");
  out += row("seed", std::to_string(r.options.seed));
  out += row("planning time", format("%.1f ms", 1e3 * r.timing.total_seconds));
  return out + "</tbody></table>\n";
}

std::string settings_table(const Result& r) {
  std::string out = "<details><summary>Planner settings</summary><table class=\"summary\"><tbody>\n";
  for (const auto& [key, value] : settings_text(r.options)) out += row(key, "<code>" + html(value) + "</code>");
  return out + "</tbody></table></details>\n";
}

// The frame data, safe inside <script>: no "</" can end the element early.
std::string motion_data(const Problem& s, const Result& r) {
  std::string data = frames_json(s, r).dump();
  for (std::size_t i = 0; (i = data.find("</", i)) != std::string::npos; i += 3) data.replace(i, 2, "<\\/");
  return data;
}

}  // namespace

namespace detail {

void report_page(const Problem& s, const Result& r, std::string_view motion_svg, std::string_view joints_svg,
                 std::string_view search_svg, const TextSink& out) {
  const std::vector<LimitShare> shares = limit_shares(s, r);
  const bool joints = !joints_svg.empty();
  // The texts built here live until the end of the statement, so until the page is filled.
  report::fill_placeholders(
      report::assets::report_html,
      {{"scene_name", html(s.name)},
       {"style", report::assets::report_css},
       {"status", html(to_string(r.status))},
       {"links", std::to_string(s.robot.dof())},
       {"obstacles", std::to_string(s.world.polygons.size() + s.world.circles.size())},
       {"motion_length", r.trajectory ? format(", a %.3f s motion", r.trajectory->duration()) : std::string()},
       {"verdict", verdict(s, r, shares)},
       {"limits_table", limits_table(s, r, shares)},
       {"summary_table", summary_table(s, r)},
       {"settings_table", settings_table(r)},
       {"joints_open", joints ? "<section class=\"card\" aria-labelledby=\"h-joints\"><h2 id=\"h-joints\">"
                                "Joints against time</h2>\n<figure id=\"joints-figure\">"
                              : ""},
       {"joints_svg", joints_svg},
       {"joints_close", joints ? "</figure></section>\n" : ""},
       {"motion_svg", motion_svg},
       {"search_svg", search_svg},
       {"motion_data", motion_data(s, r)},
       {"script", report::assets::report_js}},
      out);
}

}  // namespace detail

std::string report_html(const Problem& s, const Result& r) {
  detail::check_fits(s, r);
  const bool trajectory = r.trajectory.has_value();
  std::string page;
  detail::report_page(s, r, to_svg(motion_figure(s, r)), trajectory ? to_svg(joints_figure(s, r)) : "",
                      to_svg(search_figure(r)), [&page](std::string_view piece) { page.append(piece); });
  return page;
}

}  // namespace heptaplan
