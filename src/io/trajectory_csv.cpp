// trajectory.csv: the state of the motion at evenly spaced times, for plotting and replay.
#include "heptaplan/io/result.hpp"

#include "io/number_text.hpp"

#include <sstream>

namespace heptaplan {

std::string trajectory_csv(const Trajectory& trajectory, int rows) {
  const auto n = static_cast<std::size_t>(trajectory.dof());
  std::ostringstream out;
  out << "t";
  for (const char* q : {"theta", "velocity", "acceleration", "jerk", "torque"})
    for (std::size_t k = 1; k <= n; ++k) out << ',' << q << '_' << k;
  out << ",x_ee,y_ee\n";
  State s;
  for (int i = 0; i < rows; ++i) {
    trajectory.state_at(static_cast<double>(i) / (rows - 1), s);
    out << shortest_text(s.time);
    for (const std::vector<double>* v : {&s.angle, &s.velocity, &s.acceleration, &s.jerk, &s.torque})
      for (double x : *v) out << ',' << shortest_text(x);
    out << ',' << shortest_text(s.tip.x()) << ',' << shortest_text(s.tip.y()) << '\n';
  }
  return out.str();
}

}  // namespace heptaplan
