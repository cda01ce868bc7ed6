#include "scene_yaml.hpp"

#include "io/number_text.hpp"

#include <numbers>
#include <sstream>

namespace heptaplan::bench {
namespace {

std::string pair(const Vec2& v) {
  std::string out = "[";
  out += shortest_text(v.x());
  out += ", ";
  out += shortest_text(v.y());
  return out + "]";
}

std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + shortest_text(v[i]);
  return out + "]";
}

// One flow mapping per link; keys at their loader default are left out.
std::string link_line(const Link& l) {
  std::string out = "{length: " + shortest_text(l.length) + ", mass: " + shortest_text(l.mass) +
                    ", max_velocity: " + shortest_text(l.max_velocity) +
                    ", max_acceleration: " + shortest_text(l.max_acceleration) +
                    ", max_jerk: " + shortest_text(l.max_jerk) + ", max_torque: " + shortest_text(l.max_torque);
  if (l.com != 0.5) out += ", com: " + shortest_text(l.com);
  if (l.inertia != l.mass * l.length * l.length / 12.0) out += ", inertia: " + shortest_text(l.inertia);
  if (l.joint_min != 0.0 || l.joint_max != 2.0 * std::numbers::pi)
    out += ", joint_limits: " + list({l.joint_min, l.joint_max});
  if (l.radius != 0.0) out += ", radius: " + shortest_text(l.radius);
  return out + "}";
}

// The comment in lines of at most about 96 characters, each "# ...".
std::string header(const std::string& comment) {
  std::string out, line;
  std::istringstream words(comment);
  for (std::string w; words >> w;) {
    if (!line.empty() && line.size() + 1 + w.size() > 96) out.append("# ").append(line).append("\n"), line.clear();
    if (!line.empty()) line += ' ';
    line += w;
  }
  if (!line.empty()) out.append("# ").append(line).append("\n");
  return out;
}

}  // namespace

std::string scene_yaml(const Problem& p, const std::string& comment, std::optional<std::uint64_t> seed) {
  std::ostringstream out;
  out << header(comment) << "name: " << p.name << "\nrobot:\n  base: " << pair(p.robot.base)
      << "\n  gravity: " << pair(p.robot.gravity) << "\n  links:\n";
  for (const Link& l : p.robot.links) out << "    - " << link_line(l) << "\n";
  if (!p.world.empty()) out << "obstacles:\n";
  for (const Polygon& poly : p.world.polygons) {
    out << "  - polygon: [";
    for (std::size_t i = 0; i < poly.vertices.size(); ++i) out << (i ? ", " : "") << pair(poly.vertices[i]);
    out << "]\n";
  }
  for (const Circle& c : p.world.circles)
    out << "  - circle: {center: " << pair(c.center) << ", radius: " << shortest_text(c.radius) << "}\n";
  out << "start: {joints: " << list(p.start) << "}\ngoal: {joints: " << list(p.goal) << "}\n";
  if (seed) out << "planner:\n  seed: " << *seed << "\n";
  return out.str();
}

}  // namespace heptaplan::bench
