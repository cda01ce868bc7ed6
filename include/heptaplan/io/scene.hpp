// The scene file: robot, obstacles, start, goal and planner settings, read into a Problem and
// its Options. Loading validates everything and names the file, line and key of the first
// thing wrong.
#pragma once

#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace heptaplan {

struct Scene {
  Problem problem;
  Options options;  // the file's `planner:` section
};

// A scene that cannot be used. what() is "FILE:LINE: KEY: problem" (the line where known).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a scene (YAML, or JSON). Throws SceneError.
Scene load_scene(const std::filesystem::path& file);
// The same from text; `source` names it in messages and gives the default problem name.
Scene parse_scene(std::string_view text, const std::string& source);

}  // namespace heptaplan
