# Paper case 2: the robot of Table 1 reaching over a field of obstacles (a non-convex
# polygon, two convex polygons, three circles) from the start and goal of the contract's
# example. The quintic path collides; the paper's GA escapes in about a third of its runs.
name: paper-case-2
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[-0.582, -0.380], [-0.509, -0.228], [-0.563, -0.203], [-0.610, -0.301], [-0.708, -0.255], [-0.734, -0.308]]
  - polygon: [[0.645, -0.202], [0.697, -0.133], [0.636, -0.086], [0.583, -0.156]]
  - polygon: [[0.858, -0.010], [0.719, -0.046], [0.798, -0.152]]
  - circle: {center: [0.014, 0.423], radius: 0.056}
  - circle: {center: [0.545, 0.188], radius: 0.052}
  - circle: {center: [0.028, 0.451], radius: 0.025}
start: {joints: [0.3, 1.2, 0.8]}
goal: {joints: [2.1, 0.6, 1.5]}
