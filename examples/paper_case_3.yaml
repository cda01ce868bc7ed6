# Paper case 3: a long fold of the elbow (joint 2 from 2.0 to 4.4 rad) past a non-convex
# block, two triangles and a circle. The quintic path collides; the paper's GA escapes early.
name: paper-case-3
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[0.525, 0.410], [0.420, 0.532], [0.377, 0.495], [0.446, 0.416], [0.367, 0.348], [0.404, 0.305]]
  - polygon: [[-0.791, 0.119], [-0.777, 0.023], [-0.708, 0.087]]
  - polygon: [[-0.479, -0.147], [-0.390, -0.249], [-0.363, -0.117]]
  - circle: {center: [-0.211, 0.486], radius: 0.039}
start: {joints: [1.0, 2.0, 5.0]}
goal: {joints: [2.6, 4.4, 1.2]}
