# Paper case 1: the robot of Table 1 swinging from the right over the top to the left, past a
# non-convex L-shaped block and two discs above it and a pair of overlapping blocks near the
# goal. The straight quintic path (a6 = a7 = 0) collides; a single 7th-degree path exists. The
# paper's death-penalty GA escapes zero fitness in about half of its seeded runs (10 of seeds
# 1-20), as the paper's did (2 of 4).
name: paper-case-1
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[-0.080, 0.594], [0.028, 0.572], [0.035, 0.610], [-0.035, 0.624], [-0.021, 0.694], [-0.059, 0.701]]
  - polygon: [[-0.283, 0.228], [-0.315, 0.281], [-0.381, 0.242], [-0.349, 0.189]]
  - polygon: [[-0.322, 0.293], [-0.391, 0.280], [-0.345, 0.227]]
  - circle: {center: [-0.067, 0.558], radius: 0.025}
  - circle: {center: [0.089, 0.560], radius: 0.022}
start: {joints: [0.3, 1.2, 0.8]}
goal:  {joints: [2.1, 0.6, 1.5]}
planner:                           # the paper's settings (these are the defaults)
  seed: 7                          # with optimizer: paper-ga, seeds 1-6 never escape zero
                                   #   fitness (`heptaplan study`); the default search solves every seed
  population: 20
  path_generations: 100
  trajectory_generations: 1000
  mutation_rate: 0.3
  selection_rate: 0.5
  coefficient_range: [-100, 100]
  duration_range: [0, 100]
  torque_weight: 0.9
  samples: 101
