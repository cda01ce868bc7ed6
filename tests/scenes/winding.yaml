# random scene 14 of seed 1 (draw 2): 4 links, 2 circles, 2 convex and 1 non-convex polygons,
# horizontal plane; kept because its straight quintic collides. Made by heptaplan_scenes; links
# 3-5, obstacles 3-8, gravity share 0.333333.
name: random-s1-0014
robot:
  base: [0, 0]
  gravity: [0, 0]
  links:
    - {length: 0.1887, mass: 2.0241, max_velocity: 3.1, max_acceleration: 9.9, max_jerk: 9, max_torque: 52.8}
    - {length: 0.3342, mass: 3.5849, max_velocity: 3.1, max_acceleration: 9.9, max_jerk: 12.5, max_torque: 51.7}
    - {length: 0.172, mass: 1.845, max_velocity: 3.1, max_acceleration: 9.9, max_jerk: 15.5, max_torque: 11.1}
    - {length: 0.1951, mass: 2.0928, max_velocity: 3.1, max_acceleration: 9.9, max_jerk: 18.5, max_torque: 1.67}
obstacles:
  - polygon: [[0.8163, 0.1844], [0.7476, 0.1113], [0.8417, 0.1341], [0.8609, 0.1535]]
  - polygon: [[-0.0887, -0.3094], [-0.1545, -0.3725], [-0.1153, -0.4481], [-0.0941, -0.4364], [-0.0757, -0.4191], [-0.0459, -0.3516]]
  - polygon: [[-0.5617, 0.1611], [-0.5939, 0.1159], [-0.6462, 0.1346], [-0.6117, 0.0899], [-0.6498, 0.0439], [-0.5949, 0.062], [-0.5638, 0.0206], [-0.5651, 0.0746], [-0.5063, 0.089], [-0.5643, 0.1049]]
  - circle: {center: [-0.743, -0.3504], radius: 0.0407}
  - circle: {center: [0.0473, 0.2242], radius: 0.0563}
start: {joints: [6.1179, 5.8449, 5.1491, 4.0968]}
goal: {joints: [3.5116, 0.0082, 5.5455, 3.9216]}
planner:
  seed: 1
