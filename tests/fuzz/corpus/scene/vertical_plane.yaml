# The links of Table 1 moving in a vertical plane: gravity loads every joint, and with these
# torque limits the torque, not a kinematic limit, sets the shortest feasible duration. The
# arm swings from the lower right, past a floor block and a ceiling disc, to the left.
name: vertical-plane
robot:
  gravity: [0.0, -9.81]
  links:
    - {length: 0.30, mass: 3.0, max_velocity: 6.0, max_acceleration: 16.0, max_jerk: 40.0, max_torque: 27.0}
    - {length: 0.30, mass: 3.0, max_velocity: 6.0, max_acceleration: 16.0, max_jerk: 40.0, max_torque: 13.0}
    - {length: 0.20, mass: 2.0, max_velocity: 6.0, max_acceleration: 16.0, max_jerk: 40.0, max_torque: 7.0}
obstacles:
  - polygon: [[-0.10, -0.75], [0.10, -0.75], [0.10, -0.55], [-0.10, -0.55]]
  - circle: {center: [0.0, 0.60], radius: 0.08}
start: {joints: [5.5, 0.6, 0.5]}
goal:  {joints: [3.9, 5.7, 5.8]}
planner:
  duration_search: exact           # the exact solver reports which limit binds
