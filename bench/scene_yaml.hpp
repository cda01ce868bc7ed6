// A Problem as a scene file (shared/spec/formats.md) that load_scene reads back as the same
// Problem, bit for bit: every number in its shortest exact text.
#pragma once

#include "heptaplan/problem.hpp"

#include <optional>
#include <string>

namespace heptaplan::bench {

// `comment` becomes the file's header (wrapped, each line after "# "); `seed`, when given, is
// written as planner.seed, every other planner key left at its default.
std::string scene_yaml(const Problem& problem, const std::string& comment, std::optional<std::uint64_t> seed = {});

}  // namespace heptaplan::bench
