# Five links, the last a capsule of 1 cm radius, reaching over an L-shaped block and past
# three discs: heptaplan is not limited to the paper's 3 links. The quintic path collides.
name: five-links
robot:
  links:
    - {length: 0.25, mass: 2.5, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 40.0}
    - {length: 0.20, mass: 2.0, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 15.0, max_torque: 30.0}
    - {length: 0.20, mass: 1.5, max_velocity: 3.0, max_acceleration: 8.0, max_jerk: 20.0, max_torque: 20.0}
    - {length: 0.15, mass: 1.0, max_velocity: 4.0, max_acceleration: 10.0, max_jerk: 25.0, max_torque: 10.0}
    - {length: 0.10, mass: 0.5, max_velocity: 4.0, max_acceleration: 10.0, max_jerk: 30.0, max_torque: 5.0, radius: 0.01}
obstacles:
  - polygon: [[0.42, 0.30], [0.58, 0.30], [0.58, 0.36], [0.48, 0.36], [0.48, 0.52], [0.42, 0.52]]
  - polygon: [[-0.62, 0.45], [-0.50, 0.40], [-0.52, 0.55]]
  - circle: {center: [-0.05, 0.62], radius: 0.05}
  - circle: {center: [0.55, 0.05], radius: 0.04}
  - circle: {center: [-0.20, 0.47], radius: 0.03}
start: {joints: [0.2, 0.8, 0.9, 1.0, 0.6]}
goal:  {joints: [2.2, 0.5, 0.7, 1.2, 1.4]}
