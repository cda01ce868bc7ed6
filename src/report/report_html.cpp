// report.html: one self-contained page (inline CSS, script, SVG and frame data; nothing is
// fetched) with the arm animated on a canvas, the figures and the numbers.
#include "heptaplan/kinematics.hpp"
#include "report/figures.hpp"

#include "heptaplan/io/result.hpp"
#include "report/markup.hpp"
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
  for (const Circle& c : s.world.circles) circles.push_back({rounded(c.center.x()), rounded(c.center.y()), rounded(c.radius)});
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
  std::string out = "<table class=\"limits\"><caption>Peaks over the whole motion, as a share of each limit</caption>\n"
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
             format("%.1f%%", pct) + "</span><span class=\"bar\"><span style=\"width:" +
             format("%.1f", std::min(pct, 100.0)) + "%\"></span></span><span class=\"abs\">" + format("%.4g", l.peak) +
             " of " + format("%g", l.limit) + "</span></td>";
    }
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string verdict(const Problem& s, const Result& r, const std::vector<LimitShare>& shares) {
  if (!r.success())
    return "<p class=\"verdict bad\" id=\"verdict\">No trajectory: " +
           html(r.status == Status::no_collision_free_path ? "the path search found no collision-free path"
                                                           : "no duration meets every limit on the path found") +
           " (status <code>" + html(to_string(r.status)) + "</code>).</p>\n";
  const LimitShare* worst = nullptr;
  for (const LimitShare& l : shares)
    if (!worst || l.share() > worst->share()) worst = &l;
  const bool holds = worst && worst->share() <= 1.0 && within_ranges(s, r, nullptr);
  return std::string("<p class=\"verdict ") + (holds ? "good" : "bad") + "\" id=\"verdict\">" +
         (holds ? "Every limit holds: every joint within its range, " : "A limit is exceeded: ") +
         std::to_string(shares.size()) + " peaks, the largest " + worst->quantity + " of joint " + std::to_string(worst->joint) + " at " +
         format("%.1f%%", 100.0 * worst->share()) + " of its limit." +
         (r.certificates.clearance ? " Certified clearance " + format("%.3g", 1e3 * *r.certificates.clearance) + " mm."
                                  : std::string()) + "</p>\n";
}

std::string summary_table(const Problem& s, const Result& r) {
  std::string out = "<table class=\"summary\"><caption>The plan</caption><tbody>\n";
  const bool has_path = r.path.path.has_value();
  out += row("status", "<code>" + html(to_string(r.status)) + "</code>");
  out += row("duration T", r.trajectory ? format("%.4f s", r.trajectory->duration()) : "none");
  if (has_path) out += row("path fitness (Eq. 8)", format("%.6f", r.path.fitness));
  if (r.trajectory) out += row("trajectory fitness F2 (Eq. 11)", format("%.6f", r.duration.fitness));
  const auto& clearance = r.certificates.clearance;
  out += row("certified clearance", clearance ? format("%.6f m", *clearance) : s.world.empty() ? "no obstacles" : "none");
  const auto escape = r.path.escape_generation();
  out += row("path search escape", escape ? "generation " + std::to_string(*escape) : "never escaped zero fitness");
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

constexpr const char* kStyle = R"css(
:root { --ink:#222; --muted:#666; --line:#ddd; --accent:#0072B2; --good:#1b7a4a; --bad:#c0392b; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 "DejaVu Sans", system-ui, -apple-system, "Segoe UI", sans-serif; color: var(--ink); background: #f6f7f9; }
header, main { max-width: 1320px; margin: 0 auto; padding: 0 20px; }
header { padding-top: 16px; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 17px; margin: 0 0 10px; }
.sub { color: var(--muted); margin: 0 0 8px; }
.grid { display: grid; grid-template-columns: minmax(0, 1.15fr) minmax(0, 1fr); gap: 16px; align-items: start; }
@media (max-width: 1000px) { .grid { grid-template-columns: minmax(0, 1fr); } }
.card { background: #fff; border: 1px solid var(--line); border-radius: 8px; padding: 14px 16px; margin-bottom: 16px; }
canvas { width: 100%; height: auto; display: block; background: #fff; border-radius: 4px; }
.controls { display: flex; gap: 10px; align-items: center; margin-top: 10px; flex-wrap: wrap; }
button, select { font: inherit; padding: 5px 14px; border: 1px solid #888; border-radius: 6px; background: #fff; cursor: pointer; min-width: 84px; }
input[type=range] { flex: 1; min-width: 160px; accent-color: var(--accent); }
button:focus-visible, input:focus-visible, select:focus-visible, summary:focus-visible { outline: 3px solid var(--accent); outline-offset: 2px; }
output { font-variant-numeric: tabular-nums; min-width: 150px; }
.keys { color: var(--muted); font-size: 13px; margin: 6px 0 0; }
kbd { border: 1px solid #bbb; border-bottom-width: 2px; border-radius: 3px; padding: 0 4px; font-size: 12px; background: #fafafa; }
.verdict { font-weight: bold; padding: 8px 12px; border-radius: 6px; margin: 0 0 12px; }
.verdict.good { background: #e6f4ec; color: var(--good); }
.verdict.bad { background: #fbeaea; color: var(--bad); }
table { border-collapse: collapse; width: 100%; margin-bottom: 10px; }
caption { text-align: left; font-weight: bold; padding-bottom: 6px; }
th, td { text-align: left; padding: 4px 8px; border-bottom: 1px solid #eee; vertical-align: top; }
th[scope=row] { font-weight: normal; color: var(--muted); white-space: nowrap; }
.unit { color: var(--muted); font-size: 12px; }
.limits td { font-variant-numeric: tabular-nums; }
.pct { display: inline-block; min-width: 52px; font-weight: bold; }
.over .pct { color: var(--bad); }
.bar { display: inline-block; width: 70px; height: 8px; background: #eee; border-radius: 4px; vertical-align: middle; overflow: hidden; margin: 0 6px; }
.bar span { display: block; height: 100%; background: var(--good); }
.over .bar span { background: var(--bad); }
.abs { display: block; color: var(--muted); font-size: 12px; }
figure { margin: 0; }
figure svg { width: 100%; height: auto; display: block; }
#search-figure svg { max-width: 1000px; margin: 0 auto; }
.note { color: var(--muted); }
details summary { cursor: pointer; margin: 6px 0; }
)css";

constexpr const char* kScript = R"js(
(function () {
  "use strict";
  var body = document.body, errors = [];
  function note(msg) {
    errors.push(String(msg));
    body.setAttribute("data-errors", String(errors.length));
    document.getElementById("errors").textContent = errors.join("\n");
  }
  window.addEventListener("error", function (e) { note(e.message + " (line " + e.lineno + ")"); });
  document.addEventListener("securitypolicyviolation", function (e) { note("blocked: " + e.blockedURI); });
  try {
    var data = JSON.parse(document.getElementById("motion-data").textContent);
    var canvas = document.getElementById("stage"), ctx = canvas.getContext("2d");
    var play = document.getElementById("play"), slider = document.getElementById("time");
    var clock = document.getElementById("clock"), speed = document.getElementById("speed");
    var frames = data.frames, T = data.duration || 0, animated = frames.length > 1 && T > 0;
    var played = 0, u = 0, playing = false, last = null, hold = 0;
    // The view: every frame, the obstacles, start and goal, 6% margin, equal aspect.
    var x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    function grow(x, y, r) { r = r || 0; x0 = Math.min(x0, x - r); x1 = Math.max(x1, x + r); y0 = Math.min(y0, y - r); y1 = Math.max(y1, y + r); }
    function growFlat(f) { for (var i = 0; i < f.length; i += 2) grow(f[i], f[i + 1]); }
    frames.forEach(growFlat); growFlat(data.start); growFlat(data.goal);
    data.polygons.forEach(function (p) { p.forEach(function (v) { grow(v[0], v[1]); }); });
    data.circles.forEach(function (c) { grow(c[0], c[1], c[2]); });
    var pad = 0.06 * Math.max(x1 - x0, y1 - y0); x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
    var W = 720, H = Math.round(Math.min(620, Math.max(300, W * (y1 - y0) / (x1 - x0))));
    var dpr = window.devicePixelRatio || 1;
    canvas.width = W * dpr; canvas.height = H * dpr; canvas.style.aspectRatio = W + " / " + H;
    var k = Math.min(W / (x1 - x0), H / (y1 - y0)), ox = (W - k * (x1 - x0)) / 2, oy = (H - k * (y1 - y0)) / 2;
    function px(x) { return ox + (x - x0) * k; }
    function py(y) { return H - oy - (y - y0) * k; }

    function pose(v) {  // the arm at normalised time v, between stored frames
      if (!animated) return v < 0.5 ? data.start : data.goal;
      var s = v * (frames.length - 1), i = Math.min(Math.floor(s), frames.length - 2), w = s - i, a = frames[i], b = frames[i + 1], out = [];
      for (var j = 0; j < a.length; ++j) out.push(a[j] + w * (b[j] - a[j]));
      return out;
    }
    function arm(p, color, width) {
      ctx.strokeStyle = color; ctx.lineCap = "round"; ctx.lineJoin = "round";
      for (var j = 0; j + 3 < p.length; j += 2) {
        ctx.lineWidth = Math.max(width, 2 * data.radius[j / 2] * k);
        ctx.beginPath(); ctx.moveTo(px(p[j]), py(p[j + 1])); ctx.lineTo(px(p[j + 2]), py(p[j + 3])); ctx.stroke();
      }
      ctx.fillStyle = "#fff"; ctx.lineWidth = 1.5;
      for (j = 2; j + 2 < p.length; j += 2) { ctx.beginPath(); ctx.arc(px(p[j]), py(p[j + 1]), width * 0.9, 0, 2 * Math.PI); ctx.fill(); ctx.stroke(); }
    }
    function marker(p, label) {
      var x = px(p[p.length - 2]), y = py(p[p.length - 1]);
      ctx.fillStyle = "#fff"; ctx.strokeStyle = "#222"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.fillStyle = "#222"; ctx.font = "bold 15px DejaVu Sans, sans-serif"; ctx.fillText(label, x + 8, y - 8);
    }
    function draw() {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, W, H);
      ctx.fillStyle = "#c9c9c9"; ctx.strokeStyle = "#808080"; ctx.lineWidth = 1;
      data.polygons.forEach(function (p) {
        ctx.beginPath(); p.forEach(function (v, i) { if (i) ctx.lineTo(px(v[0]), py(v[1])); else ctx.moveTo(px(v[0]), py(v[1])); });
        ctx.closePath(); ctx.fill(); ctx.stroke();
      });
      data.circles.forEach(function (c) { ctx.beginPath(); ctx.arc(px(c[0]), py(c[1]), c[2] * k, 0, 2 * Math.PI); ctx.fill(); ctx.stroke(); });
      arm(data.start, "rgba(11,48,80,0.18)", 2); arm(data.goal, "rgba(11,48,80,0.18)", 2);
      if (animated) {  // the end-effector path: all of it faint, the part travelled so far solid
        var n = frames[0].length, upto = Math.round(u * (frames.length - 1));
        [[frames.length - 1, "rgba(213,94,0,0.3)", 1.5], [upto, "#D55E00", 2.2]].forEach(function (t) {
          ctx.strokeStyle = t[1]; ctx.lineWidth = t[2]; ctx.beginPath();
          for (var i = 0; i <= t[0]; ++i) { var f = frames[i]; if (i) ctx.lineTo(px(f[n - 2]), py(f[n - 1])); else ctx.moveTo(px(f[n - 2]), py(f[n - 1])); }
          ctx.stroke();
        });
      }
      var b = pose(0);
      ctx.fillStyle = "#222"; ctx.beginPath(); ctx.moveTo(px(b[0]), py(b[1])); ctx.lineTo(px(b[0]) - 8, py(b[1]) + 9); ctx.lineTo(px(b[0]) + 8, py(b[1]) + 9); ctx.fill();
      marker(data.start, "A"); marker(data.goal, "B");
      arm(pose(u), "#0b3050", 4);
      var text = animated ? "t = " + (u * T).toFixed(2) + " s of " + T.toFixed(2) + " s" : "no motion: start and goal shown";
      clock.value = clock.textContent = text;
      slider.value = String(Math.round(u * 1000));
      slider.setAttribute("aria-valuetext", text);
      moveCursor();
    }
    // A time cursor over the joints figure, on its first panel's left edge to the last's right.
    var cursor = null, cx0 = 0, cx1 = 0;
    (function () {
      var svg = document.querySelector("#joints-figure svg");
      if (!svg || !animated) return;
      var frames_ = svg.querySelectorAll("g.panel path.frame");
      if (!frames_.length) return;
      function nums(el) { return el.getAttribute("d").match(/-?[0-9.]+/g).map(Number); }
      var a = nums(frames_[0]), z = nums(frames_[frames_.length - 1]);
      cx0 = a[0]; cx1 = z[4];
      cursor = document.createElementNS("http://www.w3.org/2000/svg", "line");
      cursor.setAttribute("id", "cursor"); cursor.setAttribute("y1", String(a[1])); cursor.setAttribute("y2", String(z[3]));
      cursor.setAttribute("stroke", "#222"); cursor.setAttribute("stroke-width", "1"); cursor.setAttribute("stroke-opacity", "0.55");
      svg.appendChild(cursor);
    })();
    function moveCursor() { if (cursor) { var x = String(cx0 + u * (cx1 - cx0)); cursor.setAttribute("x1", x); cursor.setAttribute("x2", x); } }

    function setPlaying(on) {
      playing = on && animated; last = null;
      play.textContent = playing ? "Pause" : "Play";
      play.setAttribute("aria-pressed", String(playing));
      body.setAttribute("data-playing", String(playing));
      if (playing) requestAnimationFrame(tick);
    }
    function tick(now) {
      if (!playing) return;
      if (last !== null) {
        var dt = Math.min(0.1, (now - last) / 1000) * Number(speed.value);
        if (u >= 1) { hold += dt; if (hold > 1) { u = 0; hold = 0; } }  // rest at B for a second, then loop
        else u = Math.min(1, u + dt / T);
      }
      last = now; played += 1;
      body.setAttribute("data-frames-played", String(played));
      draw();
      requestAnimationFrame(tick);
    }
    function seek(v) { u = Math.max(0, Math.min(1, v)); hold = 0; draw(); }
    play.addEventListener("click", function () { setPlaying(!playing); });
    slider.addEventListener("input", function () { setPlaying(false); seek(Number(slider.value) / 1000); });
    document.addEventListener("keydown", function (e) {
      var t = e.target, inControl = t === slider || t === speed;
      if (e.key === " " && t !== play && t.tagName !== "SUMMARY") { e.preventDefault(); setPlaying(!playing); }
      else if (!inControl && (e.key === "ArrowRight" || e.key === "ArrowLeft")) {
        e.preventDefault(); setPlaying(false); seek(u + (e.key === "ArrowRight" ? 1 : -1) * (e.shiftKey ? 0.1 : 0.01));
      } else if (!inControl && (e.key === "Home" || e.key === "End")) { e.preventDefault(); setPlaying(false); seek(e.key === "Home" ? 0 : 1); }
    });
    play.disabled = slider.disabled = !animated;
    draw();
    body.setAttribute("data-ready", "true");
    var still = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
    setPlaying(animated && !still);
    if (location.hash === "#selftest") selftest();
    // The keyboard, driven as a person would (report.html#selftest; the browser test reads the result).
    function selftest() {
      var problems = [];
      function key(k, shift) { body.dispatchEvent(new KeyboardEvent("keydown", { key: k, shiftKey: !!shift, bubbles: true })); }
      function expect(ok, what) { if (!ok) problems.push(what); }
      if (animated) {
        setPlaying(true); key(" "); expect(!playing, "Space pauses");
        key("Home"); expect(u === 0, "Home goes to the start");
        key("ArrowRight"); expect(Math.abs(u - 0.01) < 1e-9, "ArrowRight steps 1%");
        key("ArrowRight", true); expect(Math.abs(u - 0.11) < 1e-9, "Shift+ArrowRight steps 10%");
        key("ArrowLeft"); expect(Math.abs(u - 0.10) < 1e-9, "ArrowLeft steps back");
        expect(slider.value === "100", "the slider follows");
        key("End"); expect(u === 1, "End goes to the end");
        key(" "); expect(playing, "Space plays");
      }
      [play, slider, speed].forEach(function (el) { el.focus(); expect(document.activeElement === el || el.disabled, el.id + " takes the focus"); });
      body.setAttribute("data-selftest", problems.length ? problems.join("; ") : "pass");
    }
  } catch (e) { note(e && e.stack ? e.stack : e); }
})();
)js";

}  // namespace

namespace detail {

std::string report_page(const Problem& s, const Result& r, const std::string& motion_svg,
                        const std::string& joints_svg, const std::string& search_svg) {
  const std::vector<LimitShare> shares = limit_shares(s, r);
  std::string data = frames_json(s, r).dump();
  for (std::size_t i = 0; (i = data.find("</", i)) != std::string::npos; i += 3) data.replace(i, 2, "<\\/");
  const std::string name = html(s.name);
  std::string out;
  out.reserve(joints_svg.size() + motion_svg.size() + search_svg.size() + data.size() + 20000);
  out += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
         "script-src 'unsafe-inline'; img-src data:\">\n<title>heptaplan: " + name + "</title>\n<style>" + kStyle +
         "</style>\n</head>\n<body data-ready=\"false\" data-errors=\"0\" data-frames-played=\"0\" data-status=\"" +
         html(to_string(r.status)) + "\">\n<header>\n<h1>" + name + "</h1>\n<p class=\"sub\">" + std::to_string(s.robot.dof()) +
         " links, " + std::to_string(s.world.polygons.size() + s.world.circles.size()) + " obstacles" +
         (r.trajectory ? format(", a %.3f s motion", r.trajectory->duration()) : std::string()) + ". Planned by heptaplan.</p>\n" +
         verdict(s, r, shares) + "</header>\n<main>\n<div class=\"grid\">\n<section class=\"card\" aria-labelledby=\"h-motion\">\n"
         "<h2 id=\"h-motion\">The motion</h2>\n"
         "<canvas id=\"stage\" width=\"720\" height=\"480\" role=\"img\" aria-label=\"The arm moving from A to B among the obstacles\"></canvas>\n"
         "<div class=\"controls\">\n<button id=\"play\" type=\"button\" aria-pressed=\"false\" aria-controls=\"stage\">Play</button>\n"
         "<input id=\"time\" type=\"range\" min=\"0\" max=\"1000\" step=\"1\" value=\"0\" aria-label=\"time\">\n"
         "<label>speed <select id=\"speed\"><option value=\"0.25\">0.25\u00d7</option><option value=\"0.5\">0.5\u00d7</option>"
         "<option value=\"1\" selected>1\u00d7</option><option value=\"2\">2\u00d7</option></select></label>\n"
         "<output id=\"clock\" for=\"time\" aria-live=\"off\"></output>\n</div>\n"
         "<p class=\"keys\"><kbd>Space</kbd> play or pause \u00b7 <kbd>\u2190</kbd> <kbd>\u2192</kbd> step 1% "
         "(<kbd>Shift</kbd>: 10%) \u00b7 <kbd>Home</kbd> <kbd>End</kbd> start, end \u00b7 <kbd>Tab</kbd> moves between controls</p>\n"
         "</section>\n<section class=\"card\" aria-labelledby=\"h-numbers\">\n<h2 id=\"h-numbers\">The numbers</h2>\n" +
         limits_table(s, r, shares) + summary_table(s, r) + settings_table(r) + "</section>\n</div>\n";
  out += "<div class=\"grid\">\n";
  if (!joints_svg.empty())
    out += "<section class=\"card\" aria-labelledby=\"h-joints\"><h2 id=\"h-joints\">Joints against time</h2>\n"
           "<figure id=\"joints-figure\">" + joints_svg + "</figure></section>\n";
  out += "<section class=\"card\" aria-labelledby=\"h-still\"><h2 id=\"h-still\">The motion at ten instants</h2>\n"
         "<figure id=\"motion-figure\">" + motion_svg + "</figure></section>\n</div>\n"
         "<section class=\"card\" aria-labelledby=\"h-search\"><h2 id=\"h-search\">The searches</h2>\n"
         "<figure id=\"search-figure\">" + search_svg + "</figure></section>\n"
         "<pre id=\"errors\" hidden></pre>\n</main>\n"
         "<script id=\"motion-data\" type=\"application/json\">" + data + "</script>\n<script>" + kScript +
         "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace detail

std::string report_html(const Problem& s, const Result& r) {
  const bool trajectory = r.trajectory.has_value();
  return detail::report_page(s, r, to_svg(motion_figure(s, r)), trajectory ? to_svg(joints_figure(s, r)) : "",
                             to_svg(search_figure(r)));
}

}  // namespace heptaplan
