// What several test files read the same way: a three-link scene in text, and trajectory.csv's
// rows as numbers.
#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace heptaplan::test_texts {

// Three links (one per line, lines 3-5), an obstacle on line 7, start line 8, goal line 9.
constexpr std::string_view kThreeLinks = R"(robot:
  links:
    - {length: 0.3, mass: 3, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 30}
    - {length: 0.25, mass: 2, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 20}
    - {length: 0.2, mass: 1, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 10}
obstacles:
  - circle: {center: [0.0, 0.6], radius: 0.05}
start: {joints: [0.3, 1.2, 0.8]}
goal: {joints: [2.1, 0.6, 1.5]}
)";

// trajectory.csv's rows after its header, each as its numbers.
inline std::vector<std::vector<double>> csv_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace heptaplan::test_texts
