// A wall-clock budget for one plan (planner.time_limit). The searches check it between GA
// generations and in the solvers' outer loops, never inside one fitness evaluation, so it
// costs one clock read per check and changes nothing in a plan that ends before it.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <optional>

namespace heptaplan {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;  // never expires
  // Expires `seconds` from now; beyond ~30 years (which would overflow the clock) never.
  explicit Deadline(double seconds) {
    if (seconds < 1e9) end_ = from_now(seconds);
  }

  // True once the time is up; from then on reached() is true as well.
  // Safe to call from the parallel lanes of one search.
  bool expired() const {
    if (reached_.load(std::memory_order_relaxed)) return true;
    if (!end_ && !alarm_) return false;
    const Clock::time_point now = Clock::now();
    if (alarm_ && now >= alarm_at_ && !alarm_rung_.exchange(true)) alarm_();
    if (end_ && now >= *end_) reached_.store(true, std::memory_order_relaxed);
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
  // Runs `alarm` once, in the first check of expired() from `seconds` from now on (on the
  // checking thread; never if none comes). Set it before the deadline is shared.
  void set_alarm(double seconds, std::function<void()> alarm) {
    alarm_at_ = from_now(seconds);
    alarm_ = std::move(alarm);
  }

 private:
  static Clock::time_point from_now(double seconds) {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  std::optional<Clock::time_point> end_;
  mutable std::atomic<bool> reached_{false};
  Clock::time_point alarm_at_;
  std::function<void()> alarm_;
  mutable std::atomic<bool> alarm_rung_{false};
};

}  // namespace heptaplan
