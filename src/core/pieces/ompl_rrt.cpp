// heptaplan_ompl's one function (ompl_boundary.hpp): RRTConnect in joint space with the core's
// checks, then a simplification bounded in steps, not time, so that a seed fixes the result.
#include "core/pieces/ompl_boundary.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>

namespace heptaplan::ompl_boundary {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const double* values(const ob::State* state) { return state->as<ob::RealVectorStateSpace::StateType>()->values; }

// A motion is valid only when the core proves the whole segment: OMPL's path never cuts an
// obstacle between its discrete checks.
class CertifiedMotion : public ob::MotionValidator {
 public:
  CertifiedMotion(const ob::SpaceInformationPtr& si, const Query& query, long& checks)
      : ob::MotionValidator(si), query_(query), checks_(checks) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    ++checks_;
    const bool valid = query_.motion_valid(values(a), values(b), query_.context) != 0;
    valid ? ++valid_ : ++invalid_;
    return valid;
  }
  // The certificate does not say where a segment first fails: the last valid state is a.
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    if (last.first) si_->copyState(last.first, a);
    last.second = 0.0;
    return false;
  }

 private:
  const Query& query_;
  long& checks_;
};

// Fewer waypoints: from each kept one, the farthest later one it reaches by a valid motion.
void keep_farthest(og::PathGeometric& path, const ob::SpaceInformationPtr& si) {
  auto& states = path.getStates();
  std::vector<ob::State*> kept{states.front()}, dropped;
  std::size_t at = 0;
  while (at + 1 < states.size()) {
    std::size_t next = states.size() - 1;
    while (next > at + 1 && !si->checkMotion(states[at], states[next])) --next;
    for (std::size_t i = at + 1; i < next; ++i) dropped.push_back(states[i]);
    kept.push_back(states[next]);
    at = next;
  }
  for (ob::State* s : dropped) si->freeState(s);
  states = kept;
}

// OMPL's shortcuts and vertex reduction until neither helps (at most `rounds`), then keep_farthest.
void simplify(og::PathGeometric& path, const ob::SpaceInformationPtr& si, const Query& query) {
  og::PathSimplifier simplifier(si);
  for (int round = 0; round < 10 && query.stop(query.context) == 0; ++round) {
    const bool reduced = simplifier.reduceVertices(path);
    const bool shortened = simplifier.shortcutPath(path);
    if (!reduced && !shortened) break;
  }
  keep_farthest(path, si);
}

std::uint_fast32_t ompl_seed(std::uint64_t seed) {
  const auto folded = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  return folded == 0 ? 1u : folded;  // OMPL's seeds are positive
}

void find(const Query& query, Answer& answer) {
  // OMPL's seeds are global: one search at a time, each from its own seed.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(ompl_seed(query.seed));  // reseeds the per-instance seeds of the objects below

  const auto dof = static_cast<unsigned>(query.dof);
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (unsigned k = 0; k < dof; ++k) {
    bounds.setLow(k, query.low[k]);
    bounds.setHigh(k, query.high[k]);
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker(
      [&](const ob::State* state) { return query.state_valid(values(state), query.context) != 0; });
  si->setMotionValidator(std::make_shared<CertifiedMotion>(si, query, answer.motion_checks));
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (unsigned k = 0; k < dof; ++k) {
    start[k] = query.from[k];
    goal[k] = query.to[k];
  }
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  setup.setPlanner(planner);
  setup.setup();  // sets OMPL's default range, a fifth of the box's diagonal
  planner->setRange(query.range_share * planner->getRange());

  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(query.max_seconds);
  const ob::PlannerTerminationCondition ptc([&] {
    return std::chrono::steady_clock::now() >= end || query.stop(query.context) != 0 ||
           (query.max_checks > 0 && answer.motion_checks >= query.max_checks);
  });
  const ob::PlannerStatus status = setup.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    answer.valid_checks = si->getMotionValidator()->getValidMotionCount();
    // RRTConnect's approximate solution is what it has when the time runs out.
    const bool out_of_time = status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    answer.status = status == ob::PlannerStatus::INVALID_START  ? invalid_start
                    : status == ob::PlannerStatus::INVALID_GOAL ? invalid_goal
                    : out_of_time                               ? timed_out
                                                                : failed;
    std::snprintf(answer.message, sizeof answer.message, "OMPL's RRTConnect: %s", status.asString().c_str());
    return;
  }
  og::PathGeometric path = setup.getSolutionPath();
  answer.raw_states = static_cast<long>(path.getStateCount());
  simplify(path, si, query);
  answer.valid_checks = si->getMotionValidator()->getValidMotionCount();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) query.waypoint(values(path.getState(i)), query.context);
  answer.status = found;
}

}  // namespace
}  // namespace heptaplan::ompl_boundary

extern "C" __attribute__((visibility("default"))) const heptaplan::ompl_boundary::Entry* heptaplan_ompl_entry() {
  static constexpr heptaplan::ompl_boundary::Entry entry{heptaplan::ompl_boundary::kVersion, HEPTAPLAN_BUILD_ID,
                                                         heptaplan::ompl_boundary::layout(),
                                                         &heptaplan::ompl_boundary::find};
  return &entry;
}
