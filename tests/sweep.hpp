// How many seeds a statistical sweep runs. Under the sanitizers (HEPTAPLAN_SANITIZE, about 5x
// slower) a sweep keeps a tenth of its seeds, at least two: that run is there to catch memory
// errors and undefined behaviour on every code path, which a few seeds reach as well as twenty;
// the statistics are the normal build's.
#pragma once

#include <algorithm>
#include <cstdint>

#ifdef HEPTAPLAN_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

constexpr std::uint64_t sweep_seeds(std::uint64_t seeds) {
  return kSanitized ? std::max<std::uint64_t>(2, seeds / 10) : seeds;
}
