# The robot of Table 1 with nothing in its way: the search only has to keep the joints in
# range, and the duration is set by the kinematic limits.
name: free-space
robot:
  base: [0.0, 0.0]
  gravity: [0.0, 0.0]              # the arm moves in a horizontal plane
  links:                           # Table 1 of the paper
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 10.0, max_torque: 30.0}
    - {length: 0.30, mass: 3.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 25.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 25.0}
start: {joints: [0.3, 1.2, 0.8]}
goal:  {joints: [2.1, 0.6, 1.5]}
