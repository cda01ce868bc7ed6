// The one way numbers become text in heptaplan's files and messages: the shortest text that
// reads back as the same double.
#pragma once

#include <charconv>
#include <string>

namespace heptaplan {

inline std::string shortest_text(double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

}  // namespace heptaplan
