// Scenes for benchmarks that nobody chose to suit heptaplan: random arms among random obstacles,
// OMPL's PlanarManipulator demo problems at N links, free space at N links, and a robot among
// many circles. Every scene is valid input (scene files per shared/spec/formats.md: start and
// goal in their joint limits and collision-free), and nothing here asks whether any planner
// solves it. Deterministic: the same options and index give the same scene on any machine.
#pragma once

#include "heptaplan/problem.hpp"

#include <cstdint>
#include <string>

namespace heptaplan::bench {

struct IntRange {
  int min = 0, max = 0;
};

// What a random scene may contain; each scene draws its counts and shapes from these.
struct RandomSceneOptions {
  std::uint64_t seed = 1;
  IntRange links{3, 10};
  IntRange obstacles{3, 8};
  bool circles = true, convex = true, nonconvex = true;  // the kinds of obstacle drawn from
  double gravity_share = 1.0 / 3.0;                      // share of scenes in a vertical plane
  // Off (the default): no filter at all beyond validity. On: a scene whose straight quintic
  // (a6 = a7 = 0) the continuous certificate does not prove colliding is drawn again, as the
  // scenes of issue 11 were chosen ("the straight path collides"); it says nothing of whether
  // any path exists.
  bool straight_collides = false;
  int max_attempts = 1000;  // draws of one scene before giving up (std::runtime_error)
};

struct GeneratedScene {
  Problem problem;
  std::string comment;  // how it was made, for the file's header
};

// Scene `index` (0-based) of the stream `options.seed`: it does not depend on how many scenes
// are asked for, so scene 7 of 10 is scene 7 of 1000.
GeneratedScene random_scene(const RandomSceneOptions& options, int index);

// OMPL's PlanarManipulator demo (demos/PlanarManipulator/PlanarManipulatorPolyWorld.h): a unit
// arm of `links` equal links, its world box [0, 1.25]^2 as four walls, start with every joint
// at 0, and as goal a collision-free inverse-kinematics solution (orientation free, no link
// crossing another) for the demo's goal position, drawn with `seed`. 'corridor' needs at least
// 7 links (fewer leave no room for the demo's blocks), 'constricted' at least 3 (at 2 the demo's
// lower block has no height).
GeneratedScene corridor_scene(int links, std::uint64_t seed);
GeneratedScene constricted_scene(int links, std::uint64_t seed);

// Free space, `links` equal links of the paper's arm scaled to its 0.8 m reach, every joint from
// 0.5 to 1.0 rad (issue 10's scaling scene).
GeneratedScene free_space_scene(int links);

// Paper case 1's robot, start and goal (Table 1) with `count` circles of radius 1 cm: out of
// reach (4.5-5.5 m from the base), or in reach below the base, where the motion between start
// and goal (over the top) need not go.
GeneratedScene many_circles_scene(int count, bool in_reach, std::uint64_t seed);

// The arm's links scaled from the paper's Table 1: `links` links of `reach` metres together,
// 10 kg/m, the paper's velocity and acceleration limits, torque limits sized for the inertia
// and weight the joint carries (see the .cpp).
Robot scaled_robot(int links, double reach, bool vertical);

}  // namespace heptaplan::bench
