// The one statistic the study table, the benchmarks and the tests report.
#pragma once

#include <algorithm>
#include <vector>

namespace heptaplan::statistics {

// The median of `x` (the mean of the middle two for an even count), 0 when empty.
inline double median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

}  // namespace heptaplan::statistics
