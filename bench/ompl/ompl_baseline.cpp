#include "ompl_baseline.hpp"

#include "heptaplan/world.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <memory>
#include <span>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace heptaplan::bench {
namespace {

static_assert(kOmplExactSolution == ob::PlannerStatus::EXACT_SOLUTION);

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> values(const ob::State* state, int dof) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return std::vector<double>(s->values, s->values + dof);
}

Waypoints waypoints(const og::PathGeometric& path, int dof) {
  Waypoints out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(values(path.getState(i), dof));
  return out;
}

}  // namespace

OmplRun plan_with_ompl(const Problem& problem, const OmplOptions& options) {
  if (options.seed == 0) throw std::invalid_argument("OMPL's seed must be > 0");
  // setSeed after RNGs exist makes OMPL log an error, yet it does reseed the generator of the
  // per-instance seeds, so the objects built below draw the same numbers for the same seed.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed);

  const Robot& robot = problem.robot;
  const int dof = robot.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (int k = 0; k < dof; ++k) {
    bounds.setLow(static_cast<unsigned>(k), robot.links[static_cast<std::size_t>(k)].joint_min);
    bounds.setHigh(static_cast<unsigned>(k), robot.links[static_cast<std::size_t>(k)].joint_max);
  }
  space->setBounds(bounds);

  og::SimpleSetup setup(space);
  long checks = 0;
  setup.setStateValidityChecker([&](const ob::State* state) {
    ++checks;
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    return !arm_collides(robot, problem.world, std::span<const double>(s->values, static_cast<std::size_t>(dof)));
  });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(options.resolution);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int k = 0; k < dof; ++k) {
    start[static_cast<unsigned>(k)] = problem.start[static_cast<std::size_t>(k)];
    goal[static_cast<unsigned>(k)] = problem.goal[static_cast<std::size_t>(k)];
  }
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
  if (options.range > 0.0) planner->setRange(options.range);
  setup.setPlanner(planner);
  setup.setup();

  OmplRun run;
  const auto solve_start = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(options.time_limit);
  run.solve_seconds = seconds_since(solve_start);
  run.status = static_cast<int>(static_cast<ob::PlannerStatus::StatusType>(status));
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (setup.haveSolutionPath()) {
    og::PathGeometric path = setup.getSolutionPath();
    run.raw = waypoints(path, dof);
    run.raw_length = path.length();
    og::PathSimplifier simplifier(setup.getSpaceInformation());
    const auto simplify_start = std::chrono::steady_clock::now();
    simplifier.simplifyMax(path);
    run.simplify_seconds = seconds_since(simplify_start);
    run.path = waypoints(path, dof);
    run.length = path.length();
    run.smoothness = path.smoothness();
    run.validity_checks = checks;
    run.simplified_valid = path.check();
  } else {
    run.validity_checks = checks;
  }
  ob::PlannerData data(setup.getSpaceInformation());
  setup.getPlannerData(data);
  run.graph_states = static_cast<long>(data.numVertices());
  return run;
}

std::vector<std::string> planner_status_names() {
  std::vector<std::string> names;
  for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
    names.push_back(ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString());
  return names;
}

std::string ompl_version() { return "OMPL " HEPTAPLAN_OMPL_VERSION; }

}  // namespace heptaplan::bench
