# Paper case 1: the robot of Table 1 among complex obstacles (a non-convex L-shaped block,
# three convex polygons, two circles). The straight quintic path (a6 = a7 = 0) collides; a
# single 7th-degree path exists. The paper's death-penalty GA escapes zero fitness in about
# half of its seeded runs, as the paper's did (2 of 4).
name: paper-case-1
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[-0.298, 0.496], [-0.220, 0.361], [-0.172, 0.389], [-0.223, 0.476], [-0.135, 0.527], [-0.162, 0.575]]
  - polygon: [[-0.460, -0.104], [-0.410, -0.021], [-0.489, -0.015]]
  - polygon: [[0.527, 0.503], [0.559, 0.402], [0.629, 0.486]]
  - polygon: [[-0.661, -0.491], [-0.584, -0.377], [-0.660, -0.325], [-0.738, -0.439]]
  - circle: {center: [-0.391, 0.397], radius: 0.026}
  - circle: {center: [0.230, 0.579], radius: 0.042}
start: {joints: [0.2, 0.9, 1.6]}
goal: {joints: [2.4, 1.1, 0.7]}
planner:                           # the paper's settings (these are the defaults)
  seed: 3                          # seeds 1 and 2 never escape zero fitness; see `heptaplan study`
  population: 20
  path_generations: 100
  trajectory_generations: 1000
  mutation_rate: 0.3
  selection_rate: 0.5
  coefficient_range: [-100, 100]
  duration_range: [0, 100]
  torque_weight: 0.9
  samples: 101
