// trajectory.csv: the state of the motion at evenly spaced times, for plotting and replay.
#include "io/trajectory_csv.hpp"

#include "heptaplan/io/result.hpp"
#include "io/number_text.hpp"

#include <algorithm>
#include <string>

namespace heptaplan {
namespace {

constexpr std::size_t kPiece = 64 * 1024;

std::string header(std::size_t dof) {
  std::string out = "t";
  for (const char* q : {"theta", "velocity", "acceleration", "jerk", "torque"})
    for (std::size_t k = 1; k <= dof; ++k) out.append(",").append(q).append("_").append(std::to_string(k));
  return out.append(",x_ee,y_ee\n");
}

void append_row(std::string& out, const State& s) {
  append_shortest_text(out, s.time);
  for (const std::vector<double>* v : {&s.angle, &s.velocity, &s.acceleration, &s.jerk, &s.torque})
    for (double x : *v) out.push_back(','), append_shortest_text(out, x);
  out.push_back(','), append_shortest_text(out, s.tip.x());
  out.push_back(','), append_shortest_text(out, s.tip.y());
  out.push_back('\n');
}

// Room for one row: 25 characters a number at most (to_chars' shortest text of a double, 24 at
// most, and its comma or newline).
std::size_t row_room(std::size_t dof) { return (5 * dof + 3) * 25; }

}  // namespace

// Rows appended to a string that is handed on every 64 kB, not an ostringstream (4x slower):
// the text of 18,000 numbers is most of the cost, the states a sixth of it.
void trajectory_csv_pieces(const Trajectory& trajectory, int rows, const TextSink& sink) {
  const auto n = static_cast<std::size_t>(trajectory.dof());
  std::string out = header(n);
  out.reserve(kPiece + row_room(n));
  State s;
  for (int i = 0; i < rows; ++i) {
    trajectory.state_at(static_cast<double>(i) / (rows - 1), s);
    append_row(out, s);
    if (out.size() >= kPiece) sink(out), out.clear();
  }
  if (!out.empty()) sink(out);
}

std::string trajectory_csv(const Trajectory& trajectory, int rows) {
  std::string all;
  all.reserve(static_cast<std::size_t>(std::max(rows, 0)) * row_room(static_cast<std::size_t>(trajectory.dof())));
  trajectory_csv_pieces(trajectory, rows, [&all](std::string_view piece) { all.append(piece); });
  return all;
}

}  // namespace heptaplan
