# Paper case 3: a long clockwise swing from the lower left over the top to the right, the
# elbow threading between a non-convex block and two discs, then down past two small blocks.
# The quintic path collides; the paper's GA escapes in about half of its runs (seed 1 does).
name: paper-case-3
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
obstacles:
  - polygon: [[-0.269, 0.319], [-0.341, 0.259], [-0.320, 0.234], [-0.273, 0.273], [-0.234, 0.227], [-0.209, 0.248]]
  - polygon: [[0.033, -0.662], [0.123, -0.636], [0.055, -0.570]]
  - polygon: [[0.012, -0.461], [-0.004, -0.419], [-0.053, -0.437], [-0.037, -0.479]]
  - circle: {center: [-0.441, 0.353], radius: 0.032}
  - circle: {center: [-0.130, 0.400], radius: 0.024}
start: {joints: [4.0, 1.0, 1.2]}
goal:  {joints: [0.3, 1.6, 1.1]}
