name: pose
robot:
  base: [0.0, 0.0]
  gravity: [0.0, -9.81]
  links:
    - {length: 0.3, mass: 3, max_velocity: 3, max_acceleration: 8, max_jerk: 10, max_torque: 30, com: 0.4, inertia: 0.02, joint_limits: [-3.2, 3.2], radius: 0.01}
    - {length: 0.3, mass: 3, max_velocity: 3, max_acceleration: 8, max_jerk: 15, max_torque: 25}
    - {length: 0.2, mass: 2, max_velocity: 3, max_acceleration: 8, max_jerk: 20, max_torque: 25}
obstacles:
  - polygon: [[0.30, 0.10], [0.42, 0.10], [0.36, 0.18], [0.42, 0.25], [0.30, 0.25]]
  - circle: {center: [-0.3, 0.45], radius: 0.05}
start: {position: [0.5, 0.3], orientation: 0.5, elbow: up}
goal: {joints: [2.1, 0.6, 1.5]}
planner: {seed: 3, population: 10, samples: 51, coefficient_range: [-50, 50], duration_range: [0.5, 20]}
