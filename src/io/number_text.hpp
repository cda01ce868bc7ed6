// The one way numbers become text in heptaplan's files and messages: the shortest text that
// reads back as the same double.
#pragma once

#include <charconv>
#include <string>

namespace heptaplan {

// Appends it to `out`, without a string of its own (trajectory.csv writes 18,000 of them).
inline void append_shortest_text(std::string& out, double x) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (ec == std::errc())
    out.append(buffer, end);
  else
    out.append("nan");
}

inline std::string shortest_text(double x) {
  std::string out;
  append_shortest_text(out, x);
  return out;
}

}  // namespace heptaplan
