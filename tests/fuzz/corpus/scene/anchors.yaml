robot:
  links:
    - &link {length: 0.3, mass: 3, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 30}
    - *link
start: {joints: [0.5, 1.0]}
goal: {joints: [1.5, 2.0]}
