// result.json's optional "obstruction" key (written only when no path was found): what stood in
// the way of the closest candidate (heptaplan/result.hpp's Obstruction), and read back.
#pragma once

#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace heptaplan {

nlohmann::json obstruction_json(const Obstruction& obstruction);

// The "obstruction" member of result.json's top level `j`, when present and not null. Throws
// ResultError ("SOURCE: obstruction.KEY: problem") when it is malformed or does not fit `problem`.
std::optional<Obstruction> read_obstruction(const nlohmann::json& j, const Problem& problem, const std::string& source);

}  // namespace heptaplan
