// The scene file's rules for a Problem and Options built in Python, checked before C++ sees
// them: the core trusts its inputs (the scene loader is what checks them in C++). The caps are
// the scene loader's own (io/option_keys.hpp); 0 keeps its meaning "the default" here, as in
// Options, where a scene file has no way to write it.
#include "checks.hpp"

#include "core/pieces/piecewise_search.hpp"
#include "io/option_keys.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace heptaplan::python {
namespace {

using option_keys::kMaxLanes;
using option_keys::kMaxLinks;
using option_keys::kMaxPopulation;
using option_keys::kMaxSamples;
using option_keys::kMaxVertices;

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw std::invalid_argument(what + ": " + problem);
}

std::string show(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void require(bool ok, const std::string& what, const std::string& rule, double v) {
  if (!ok) fail(what, rule + ", got " + show(v));
}

void check_link(const Link& link, const std::string& what) {
  const std::pair<const char*, double> positive[] = {{"length", link.length},
                                                     {"mass", link.mass},
                                                     {"max_velocity", link.max_velocity},
                                                     {"max_acceleration", link.max_acceleration},
                                                     {"max_jerk", link.max_jerk},
                                                     {"max_torque", link.max_torque}};
  for (const auto& [name, v] : positive) require(v > 0, what + "." + name, "must be > 0", v);
  require(link.com >= 0 && link.com <= 1, what + ".com", "must be in [0, 1]", link.com);
  require(link.inertia >= 0, what + ".inertia", "must be >= 0", link.inertia);
  require(link.radius >= 0, what + ".radius", "must be >= 0", link.radius);
  if (!(link.joint_min < link.joint_max))
    fail(what, "joint_min must be below joint_max, got [" + show(link.joint_min) + ", " + show(link.joint_max) + "]");
}

void check_configuration(const Robot& robot, const std::vector<double>& theta, const std::string& what) {
  if (static_cast<int>(theta.size()) != robot.dof())
    fail(what, "expected " + std::to_string(robot.dof()) + " joint angles (one per link), got " +
                   std::to_string(theta.size()));
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const Link& link = robot.links[k];
    if (theta[k] < link.joint_min || theta[k] > link.joint_max)
      fail(what + "[" + std::to_string(k) + "]", show(theta[k]) + " is outside the joint limits [" +
                                                     show(link.joint_min) + ", " + show(link.joint_max) + "]");
  }
}

// Each via point as the start and goal, and free of obstacles as a scene file requires it.
// C++'s plan() refuses such points too; checking here names them as Python sees them.
void check_via(const Problem& p) {
  for (std::size_t i = 0; i < p.via.size(); ++i) {
    const std::string what = "Problem.via[" + std::to_string(i) + "]";
    check_configuration(p.robot, p.via[i], what);
    if (arm_collides(p.robot, p.world, p.via[i])) fail(what, "the arm collides with an obstacle in this configuration");
  }
}

}  // namespace

void check_problem(const Problem& p) {
  const Robot& robot = p.robot;
  if (robot.links.empty()) fail("Problem.robot.links", "needs at least one link");
  if (robot.links.size() > kMaxLinks) fail("Problem.robot.links", "more than " + std::to_string(kMaxLinks) + " links");
  for (std::size_t k = 0; k < robot.links.size(); ++k)
    check_link(robot.links[k], "Problem.robot.links[" + std::to_string(k) + "]");
  for (std::size_t i = 0; i < p.world.polygons.size(); ++i) {
    const std::string what = "Problem.world.polygons[" + std::to_string(i) + "]";
    if (p.world.polygons[i].vertices.size() > kMaxVertices)
      fail(what, "more than " + std::to_string(kMaxVertices) + " vertices");
    if (auto defect = polygon_defect(p.world.polygons[i])) fail(what, "not a simple polygon: " + *defect);
  }
  for (std::size_t i = 0; i < p.world.circles.size(); ++i)
    require(p.world.circles[i].radius > 0, "Problem.world.circles[" + std::to_string(i) + "].radius", "must be > 0",
            p.world.circles[i].radius);
  check_configuration(robot, p.start, "Problem.start");
  check_via(p);
  check_configuration(robot, p.goal, "Problem.goal");
}

void check_family(const Problem& p, const Options& o) {
  if (p.via.empty() || first_family(p, o) != PathFamily::single) return;  // plan()'s own rule
  if (o.path.family == PathFamily::single)
    fail("Options.path.family", "'single' cannot pass through Problem.via (use 'pieces' or 'auto')");
  fail("Options.path.optimizer",
       "'paper-ga' plans one polynomial per joint, which cannot pass through Problem.via (or set path.family "
       "'pieces')");
}

void check_options(const Options& o) {
  auto whole = [](long v, long min, long max, const std::string& what) {
    if (v < min || v > max)
      fail(what, "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                     std::to_string(v));
  };
  auto fraction = [](double v, const std::string& what) { require(v >= 0 && v <= 1, what, "must be in [0, 1]", v); };
  whole(o.ga.population, 2, kMaxPopulation, "Options.ga.population");
  whole(o.path.generations, 1, 1L << 30, "Options.path.generations");
  whole(o.duration.generations, 1, 1L << 30, "Options.duration.generations");
  fraction(o.ga.mutation_rate, "Options.ga.mutation_rate");
  fraction(o.ga.selection_rate, "Options.ga.selection_rate");
  const double kept = o.ga.selection_rate * o.ga.population;
  if (kept < 1 || kept > o.ga.population - 1)
    fail("Options.ga.selection_rate", "keeps " + show(kept) + " of " + std::to_string(o.ga.population) +
                                          " individuals; must keep at least 1 and at most population - 1");
  if (o.duration.range.min < 0)
    fail("Options.duration.range", "the lower end must be >= 0, got " + show(o.duration.range.min));
  fraction(o.duration.torque_weight, "Options.duration.torque_weight");
  whole(o.samples, 3, kMaxSamples, "Options.samples");
  whole(o.path.evaluations, 0, 1L << 40, "Options.path.evaluations");
  if (o.path.population != 0) whole(o.path.population, 7, kMaxPopulation, "Options.path.population");  // 7: sade
  whole(o.path.lanes, 1, kMaxLanes, "Options.path.lanes");
  require(o.path.min_clearance >= 0, "Options.path.min_clearance", "must be >= 0", o.path.min_clearance);
  require(o.time_limit > 0, "Options.time_limit", "must be > 0", o.time_limit);
}

void check_fits(const Problem& problem, const Result& result) {
  const auto fits = [&](int dof) { return dof == problem.robot.dof(); };
  if ((result.trajectory && !fits(result.trajectory->dof())) || (result.path.path && !fits(result.path.path->dof())))
    throw std::invalid_argument("the result is of another problem: its path does not have " +
                                std::to_string(problem.robot.dof()) + " joints");
}

}  // namespace heptaplan::python
