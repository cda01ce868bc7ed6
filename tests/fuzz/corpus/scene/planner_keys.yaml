goal:
  joints:
  - 2.1
  - 0.6
  - 1.5
name: paper-case-1
obstacles:
- polygon:
  - - -0.08
    - 0.594
  - - 0.028
    - 0.572
  - - 0.035
    - 0.61
  - - -0.035
    - 0.624
  - - -0.021
    - 0.694
  - - -0.059
    - 0.701
- polygon:
  - - -0.283
    - 0.228
  - - -0.315
    - 0.281
  - - -0.381
    - 0.242
  - - -0.349
    - 0.189
- polygon:
  - - -0.322
    - 0.293
  - - -0.391
    - 0.28
  - - -0.345
    - 0.227
- circle:
    center:
    - -0.067
    - 0.558
    radius: 0.025
- circle:
    center:
    - 0.089
    - 0.56
    radius: 0.022
planner:
  coefficient_range:
  - -100
  - 100
  duration_range:
  - 0
  - 100
  duration_search: exact
  mutation_rate: 0.3
  path_generations: 100
  population: 20
  samples: 101
  seed: 7
  selection_rate: 0.5
  time_limit: 0.5
  torque_weight: 0.9
  trajectory_generations: 1000
robot:
  base:
  - 0.0
  - 0.0
  gravity:
  - 0.0
  - 0.0
  links:
  - length: 0.3
    mass: 3.0
    max_acceleration: 8.0
    max_jerk: 10.0
    max_torque: 30.0
    max_velocity: 3.0
  - length: 0.3
    mass: 3.0
    max_acceleration: 8.0
    max_jerk: 15.0
    max_torque: 25.0
    max_velocity: 3.0
  - length: 0.2
    mass: 2.0
    max_acceleration: 8.0
    max_jerk: 20.0
    max_torque: 25.0
    max_velocity: 3.0
start:
  joints:
  - 0.3
  - 1.2
  - 0.8
