// The deadline behind options.time_limit: it expires when due and latches, the GA stops at a
// generation boundary once it has, and a plan that ends before it is unchanged by it.
#include "core/deadline.hpp"
#include "core/path/genetic_algorithm.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <thread>

namespace heptaplan {
namespace {

TEST(Deadline, ExpiresWhenDueAndLatches) {
  const Deadline never;
  EXPECT_FALSE(never.expired());
  EXPECT_FALSE(never.reached());
  EXPECT_FALSE(Deadline(1e300).expired());  // beyond the clock's range: never
  const Deadline soon(0.02);
  EXPECT_FALSE(soon.expired());
  EXPECT_FALSE(soon.reached());
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(soon.reached()) << "reached() only reports what a check found";
  EXPECT_TRUE(soon.expired());
  EXPECT_TRUE(soon.reached());
}

TEST(Deadline, GaStopsAfterTheFirstGenerationOnceExpired) {
  const Deadline expired(0.0);
  GaOptions o;
  o.generations = 50;
  const Fitness f = [](std::span<const double> g) { return 1.0 / (1.0 + g[0] * g[0]); };
  EXPECT_EQ(run_genetic_algorithm(2, o, f).history.size(), 50u);
  o.deadline = &expired;
  const GaResult cut = run_genetic_algorithm(2, o, f);
  EXPECT_EQ(cut.history.size(), 1u);
  EXPECT_EQ(cut.evaluations, o.genetic.population);
  EXPECT_TRUE(expired.reached());
}

TEST(Deadline, PlanThatEndsInTimeIsTheSameWhateverTheLimit) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/paper_case_1.yaml");
  auto plain = [](const Result& r) {
    EXPECT_FALSE(r.time_limit_reached);
    nlohmann::json j = nlohmann::json::parse(to_json(r));
    j.erase("timing");
    j["settings"].erase("time_limit");
    return j.dump();
  };
  const std::string usual = plain(plan(s.problem, s.options));
  s.options.time_limit = 1e6;
  EXPECT_EQ(plain(plan(s.problem, s.options)), usual);
}

// The alarm that begins the search for pieces beside the first try (plan.cpp): once, at the
// first check from its time on, on any deadline; cancel() and a later end do not ring it.
TEST(Deadline, AnAlarmRingsOnceAtTheFirstCheckFromItsTime) {
  int rung = 0;
  Deadline later(60.0);
  later.set_alarm(30.0, [&] { ++rung; });
  EXPECT_FALSE(later.expired());
  EXPECT_EQ(rung, 0);  // not before its time
  Deadline never;
  never.set_alarm(0.0, [&] { ++rung; });
  EXPECT_EQ(rung, 0);  // not without a check
  EXPECT_FALSE(never.expired());
  EXPECT_FALSE(never.expired());
  EXPECT_EQ(rung, 1);  // once
  Deadline cancelled(60.0);
  cancelled.set_alarm(0.0, [&] { ++rung; });
  cancelled.cancel();
  EXPECT_TRUE(cancelled.expired());
  EXPECT_EQ(rung, 1);
}

}  // namespace
}  // namespace heptaplan
