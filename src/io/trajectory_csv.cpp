// trajectory.csv: the state of the motion at evenly spaced times, for plotting and replay.
#include "heptaplan/io/result.hpp"

#include "io/number_text.hpp"

#include <algorithm>
#include <string>

namespace heptaplan {

// Appended to one string rather than streamed: the text of 18,000 numbers is most of the cost
// (an ostringstream made it 4x slower), the states a sixth of it.
std::string trajectory_csv(const Trajectory& trajectory, int rows) {
  const auto n = static_cast<std::size_t>(trajectory.dof());
  std::string out = "t";
  for (const char* q : {"theta", "velocity", "acceleration", "jerk", "torque"})
    for (std::size_t k = 1; k <= n; ++k) out.append(",").append(q).append("_").append(std::to_string(k));
  out.append(",x_ee,y_ee\n");
  out.reserve(out.size() + static_cast<std::size_t>(std::max(rows, 0)) * (5 * n + 3) * 24);
  State s;
  for (int i = 0; i < rows; ++i) {
    trajectory.state_at(static_cast<double>(i) / (rows - 1), s);
    append_shortest_text(out, s.time);
    for (const std::vector<double>* v : {&s.angle, &s.velocity, &s.acceleration, &s.jerk, &s.torque})
      for (double x : *v) out.push_back(','), append_shortest_text(out, x);
    out.push_back(','), append_shortest_text(out, s.tip.x());
    out.push_back(','), append_shortest_text(out, s.tip.y());
    out.push_back('\n');
  }
  return out;
}

}  // namespace heptaplan
