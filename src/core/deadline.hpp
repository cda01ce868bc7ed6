// A wall-clock budget for one plan (planner.time_limit). The searches check it between GA
// generations and in the solvers' outer loops, never inside one fitness evaluation, so it
// costs one clock read per check and changes nothing in a plan that ends before it.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <optional>

namespace heptaplan {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;  // never expires
  // Expires `seconds` from now; beyond ~30 years (which would overflow the clock) never.
  explicit Deadline(double seconds) {
    if (seconds < 1e9)
      end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  // True once the time is up; from then on reached() is true as well.
  // Safe to call from the parallel lanes of one search.
  bool expired() const {
    if (!reached_.load(std::memory_order_relaxed) && end_ && Clock::now() >= *end_)
      reached_.store(true, std::memory_order_relaxed);
    return reached_.load(std::memory_order_relaxed);
  }
  // Seconds left (never below 0); infinite for a deadline that never expires.
  double remaining() const {
    if (!end_) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(*end_ - Clock::now()).count());
  }
  // Whether some check found the time up (the plan was cut short).
  bool reached() const { return reached_.load(std::memory_order_relaxed); }
  // Ends it now, from any thread: the search it bounds stops at its next check.
  void cancel() { reached_.store(true, std::memory_order_relaxed); }

 private:
  std::optional<Clock::time_point> end_;
  mutable std::atomic<bool> reached_{false};
};

}  // namespace heptaplan
