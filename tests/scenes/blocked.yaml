# No path exists: a thin wall from next to the base out beyond the arm's reach, at 1.7 rad,
# between the start (every joint at a polar angle below 1.3 rad) and the goal (above 2.1 rad).
# Link 1 must sweep from 0.3 to 2.1 rad through it, and joint 1's range [0, 2 pi] forbids going
# round the other way. Every search must end with no_collision_free_path.
name: blocked
robot:
  links:
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[0.0011, 0.0304], [-0.1238, 0.9923], [-0.1338, 0.9911], [-0.0088, 0.0291]]
start: {joints: [0.3, 1.2, 0.8]}
goal:  {joints: [2.1, 0.6, 1.5]}
