// find_waypoints (src/core/pieces/waypoint_search.hpp) on bundled scenes: median wall time and
// motion checks over seeds, waypoints kept, how many seeds found a way.
// Usage: heptaplan_waypoints [seeds] [scene.yaml...]
#include "core/pieces/waypoint_search.hpp"
#include "heptaplan/io/scene.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void measure(const std::string& file, int seeds) {
  const heptaplan::Scene scene = heptaplan::load_scene(file);
  const heptaplan::Problem& p = scene.problem;
  const double margin = scene.options.path.min_clearance;
  heptaplan::find_waypoints(p, p.start, p.goal, margin, 1, 10.0, heptaplan::Deadline());  // loads the module
  std::vector<double> seconds, counts, checks;
  int found = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto s = heptaplan::find_waypoints(p, p.start, p.goal, margin, static_cast<std::uint64_t>(seed), 10.0,
                                             heptaplan::Deadline());
    seconds.push_back(s.seconds);
    checks.push_back(static_cast<double>(s.motion_checks));
    if (s.found) {
      ++found;
      counts.push_back(static_cast<double>(s.waypoints.size()));
    } else {
      std::printf("  seed %d: %s\n", seed, s.why.c_str());
    }
  }
  std::printf("%-28s found %3d/%-3d median %8.2f ms  max %8.2f ms  median checks %7.0f  median waypoints %.1f\n",
              p.name.c_str(), found, seeds, 1e3 * median(seconds),
              1e3 * *std::max_element(seconds.begin(), seconds.end()), median(checks), median(counts));
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 51;
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.emplace_back(argv[i]);
  if (files.empty())
    for (const char* name : {"paper_case_1", "paper_case_2", "paper_case_3", "five_links", "vertical_plane"})
      files.push_back(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  for (const std::string& file : files) measure(file, std::max(1, seeds));
}
