#include "scene_generator.hpp"

#include "core/certify/certificate.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/world.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace heptaplan::bench {
namespace {

constexpr double kPi = std::numbers::pi;

// splitmix64: a tiny generator whose stream is fixed by its definition, so a seed gives the
// same scenes whatever the standard library (std::uniform_real_distribution is not portable).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int integer(IntRange r) { return r.min + static_cast<int>(next() % static_cast<std::uint64_t>(r.max - r.min + 1)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

// Scenes are written as short decimals; the problem holds exactly what the file will say.
// x to `places` decimals: dividing by the exact power of ten gives the double nearest the
// decimal, which the file then shows as written (0.3, not 0.30000000000000004).
double rounded(double x, int places) {
  const double scale = std::pow(10.0, std::abs(places));
  return places >= 0 ? std::round(x * scale) / scale : std::round(x / scale) * scale;
}
double significant(double x, int digits) {
  if (x == 0.0) return 0.0;
  return rounded(x, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
}
double to_half(double x) { return std::round(2.0 * x) / 2.0; }

// ---- the arm ----

// The torque joint k needs, with the links beyond it stretched in a line: `acceleration` times
// their inertia about the joint, plus `gravity` times their first moment (the weight's lever).
struct Load {
  double inertia = 0.0, moment = 0.0;
};
Load distal_load(const std::vector<Link>& links, std::size_t k) {
  Load load;
  double along = 0.0;
  for (std::size_t j = k; j < links.size(); ++j) {
    const Link& l = links[j];
    const double s = along + l.com * l.length;
    load.inertia += l.mass * s * s + l.inertia;
    load.moment += l.mass * s;
    along += l.length;
  }
  return load;
}

// Torque limits sized the way the paper's Table 1 is for joint 1: `factor` (2.2 gives its
// 30 N m) times the torque of the links beyond each joint when up to three joints accelerate
// together at their limits, plus 1.25 times their greatest weight torque, so that an arm in a
// vertical plane can always hold itself still (a limit below that would make every motion
// infeasible); and no joint stronger than the one that carries it.
void size_torques(Robot& robot, double factor) {
  double acceleration = 0.0, carrier = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    if (k < 3) acceleration += robot.links[k].max_acceleration;
    const Load load = distal_load(robot.links, k);
    const double weight = robot.gravity.norm() * load.moment;
    const double need = significant(factor * acceleration * load.inertia + 1.25 * weight, 3);
    robot.links[k].max_torque = carrier = std::max(1e-3, std::min(need, carrier));
  }
}

Link scaled_link(double length, double density, double velocity, double acceleration, double jerk) {
  Link l;
  l.length = length;
  l.mass = std::max(1e-4, rounded(density * length, 4));
  l.inertia = l.mass * l.length * l.length / 12.0;  // what the scene file's default computes
  l.max_velocity = velocity;
  l.max_acceleration = acceleration;
  l.max_jerk = jerk;
  return l;
}

Robot random_robot(Rng& rng, int dof, bool vertical) {
  Robot robot;
  if (vertical) robot.gravity = Vec2(0.0, -9.81);
  const double reach = rounded(rng.uniform(0.6, 1.2), 2), density = rng.uniform(6.0, 14.0);
  const double velocity = rounded(rng.uniform(2.0, 4.0), 1), acceleration = rounded(rng.uniform(6.0, 12.0), 1);
  const double jerk = rng.uniform(8.0, 16.0);  // the paper's 10, 15, 20: larger towards the tip
  std::vector<double> weight(static_cast<std::size_t>(dof));
  for (double& w : weight) w = rng.uniform(0.6, 1.4);
  double total = 0.0;
  for (double w : weight) total += w;
  const double radius = rng.chance(0.3) ? rounded(rng.uniform(0.004, 0.012) * reach, 4) : 0.0;
  for (int k = 0; k < dof; ++k) {
    const double length = std::max(1e-3, rounded(reach * weight[static_cast<std::size_t>(k)] / total, 4));
    const double tipward = dof > 1 ? static_cast<double>(k) / (dof - 1) : 0.0;
    robot.links.push_back(scaled_link(length, density, velocity, acceleration, to_half(jerk * (1.0 + tipward))));
    robot.links.back().radius = radius;
  }
  size_torques(robot, rng.uniform(1.8, 3.0));
  return robot;
}

// ---- obstacles ----

// `count` distinct sorted angles around a full turn, no two closer than `gap`.
std::vector<double> sorted_angles(Rng& rng, int count, double gap) {
  for (;;) {
    std::vector<double> a(static_cast<std::size_t>(count));
    for (double& x : a) x = rng.uniform(0.0, 2.0 * kPi);
    std::sort(a.begin(), a.end());
    bool spaced = a.back() - a.front() <= 2.0 * kPi - gap;
    for (std::size_t i = 1; i < a.size(); ++i) spaced = spaced && a[i] - a[i - 1] >= gap;
    if (spaced) return a;
  }
}

Vec2 rounded(const Vec2& p) { return Vec2(rounded(p.x(), 4), rounded(p.y(), 4)); }

Vec2 turned(double angle, const Vec2& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// Points on an ellipse, in angle order: always convex.
Polygon convex_polygon(Rng& rng, const Vec2& center, double size) {
  const double b = size * rng.uniform(0.4, 1.0), turn = rng.uniform(0.0, kPi);
  Polygon p;
  for (double a : sorted_angles(rng, rng.integer({3, 7}), 0.3))
    p.vertices.push_back(rounded(center + turned(turn, Vec2(size * std::cos(a), b * std::sin(a)))));
  return p;
}

// A star: vertices evenly around the centre, every other one pulled in, so never convex; an
// L-shaped block (as in the paper's case 1) one time in three.
Polygon nonconvex_polygon(Rng& rng, const Vec2& center, double size) {
  const double turn = rng.uniform(0.0, 2.0 * kPi);
  std::vector<Vec2> local;
  if (rng.chance(1.0 / 3.0)) {
    const double w = size * rng.uniform(0.25, 0.5), h = size * rng.uniform(0.25, 0.5);
    local = {{-size, -size},         {size, -size},     {size, -size + h},
             {-size + w, -size + h}, {-size + w, size}, {-size, size}};
  } else {
    const int points = rng.integer({3, 5});
    // Below 0.425 even a 3-pointed star with a tip pulled in to 0.85 has a dent.
    const double inner = rng.uniform(0.2, 0.4), phase = rng.uniform(0.0, 2.0 * kPi);
    for (int i = 0; i < 2 * points; ++i) {
      const double a = phase + kPi * i / points, r = size * (i % 2 ? inner : 1.0) * rng.uniform(0.85, 1.0);
      local.push_back(Vec2(r * std::cos(a), r * std::sin(a)));
    }
  }
  Polygon p;
  for (const Vec2& v : local) p.vertices.push_back(rounded(center + turned(turn, v)));
  return p;
}

enum class Kind { circle, convex, nonconvex };

// One obstacle somewhere in reach of the arm, never over its base (an arm whose first link
// always collides makes no scene).
void add_obstacle(Rng& rng, Kind kind, double reach, World& world) {
  const double size = reach * rng.uniform(0.04, 0.12);
  double d = 0.0;
  do d = reach * rng.uniform(0.15, 1.0);
  while (d - size < 0.05 * reach);
  const double a = rng.uniform(0.0, 2.0 * kPi);
  const Vec2 center = rounded(Vec2(d * std::cos(a), d * std::sin(a)));
  if (kind == Kind::circle) {
    world.circles.push_back({center, rounded(size, 4)});
    return;
  }
  Polygon p = kind == Kind::convex ? convex_polygon(rng, center, size) : nonconvex_polygon(rng, center, size);
  if (!polygon_defect(p)) world.polygons.push_back(std::move(p));  // rounding may spoil one: draw again
}

std::vector<Kind> allowed_kinds(const RandomSceneOptions& o) {
  std::vector<Kind> kinds;
  if (o.circles) kinds.push_back(Kind::circle);
  if (o.convex) kinds.push_back(Kind::convex);
  if (o.nonconvex) kinds.push_back(Kind::nonconvex);
  if (kinds.empty()) throw std::invalid_argument("random scenes: no obstacle kind allowed");
  return kinds;
}

// ---- start and goal ----

std::optional<std::vector<double>> free_configuration(Rng& rng, const Robot& robot, const World& world) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::vector<double> q;
    for (const Link& l : robot.links)
      q.push_back(std::clamp(rounded(rng.uniform(l.joint_min, l.joint_max), 4), l.joint_min, l.joint_max));
    if (!arm_collides(robot, world, q)) return q;
  }
  return std::nullopt;
}

bool straight_quintic_collides(const Problem& p) {
  const JointPath straight = JointPath::from_genes(p.start, p.goal, std::vector<double>(2 * p.start.size(), 0.0));
  CertificateOptions proof;
  proof.tolerance = std::numeric_limits<double>::infinity();  // a yes or no is all we ask
  return certify_path(p.robot, p.world, straight, proof).verdict == Verdict::violated;
}

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string describe(const RandomSceneOptions& o, int index, int attempt, const Problem& p) {
  std::size_t convex = 0;
  for (const Polygon& poly : p.world.polygons) {
    bool turns_one_way = true;  // every cross product of consecutive edges with one sign
    const std::size_t n = poly.vertices.size();
    double sign = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e1 = poly.vertices[(i + 1) % n] - poly.vertices[i],
                 e2 = poly.vertices[(i + 2) % n] - poly.vertices[(i + 1) % n];
      const double c = e1.x() * e2.y() - e1.y() * e2.x();
      if (c * sign < 0.0) turns_one_way = false;
      if (c != 0.0) sign = c;
    }
    convex += turns_one_way;
  }
  return "random scene " + std::to_string(index) + " of seed " + std::to_string(o.seed) + " (draw " +
         std::to_string(attempt + 1) + "): " + std::to_string(p.robot.dof()) + " links, " +
         std::to_string(p.world.circles.size()) + " circles, " + std::to_string(convex) + " convex and " +
         std::to_string(p.world.polygons.size() - convex) + " non-convex polygons, " +
         (p.robot.gravity.norm() > 0 ? "vertical plane" : "horizontal plane") +
         (o.straight_collides ? "; kept because its straight quintic collides" : "; no filter") +
         ". Made by heptaplan_scenes; links " + std::to_string(o.links.min) + "-" + std::to_string(o.links.max) +
         ", obstacles " + std::to_string(o.obstacles.min) + "-" + std::to_string(o.obstacles.max) + ", gravity share " +
         text(o.gravity_share) + ".";
}

// Each scene its own stream, so that scene i does not depend on the scenes before it.
std::uint64_t scene_seed(std::uint64_t seed, int index) {
  Rng mix(seed * 0xd1342543de82ef95ULL + static_cast<std::uint64_t>(index));
  mix.next();
  return mix.next();
}

// ---- OMPL's PlanarManipulator worlds ----

Polygon box(double x0, double y0, double x1, double y1) { return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

// The demo's world box [0, 1.25]^2 as four walls (its validity checker refuses a joint on or
// outside the box). The base sits on the left edge, so the left wall stands `clear` to the
// left of it instead of at x = 0 (a wall through the base would touch link 1 everywhere).
void add_walls(World& world, double clear) {
  const double lo = -0.25, hi = 1.5, edge = 1.25;
  world.polygons.push_back(box(lo, lo, hi, 0.0));     // bottom
  world.polygons.push_back(box(lo, edge, hi, hi));    // top
  world.polygons.push_back(box(edge, lo, hi, hi));    // right
  world.polygons.push_back(box(lo, lo, -clear, hi));  // left
}

// No link crosses a link it is not joined to (the demo's validity checker refuses that).
bool crosses_itself(const std::vector<Vec2>& p) {
  auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    const Vec2 u = b - a, v = c - a;
    return u.x() * v.y() - u.y() * v.x();
  };
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < p.size(); ++j) {
      const double d1 = orient(p[i], p[i + 1], p[j]), d2 = orient(p[i], p[i + 1], p[j + 1]);
      const double d3 = orient(p[j], p[j + 1], p[i]), d4 = orient(p[j], p[j + 1], p[i + 1]);
      if (d1 * d2 <= 0.0 && d3 * d4 <= 0.0) return true;  // collinear overlaps count too
    }
  return false;
}

double wrapped(double angle) { return std::remainder(angle, 2.0 * kPi); }  // into [-pi, pi]

// Damped least squares on the tip position from `q`: the demo's goal leaves the orientation free.
bool reach_point(const Robot& robot, const Vec2& target, std::vector<double>& q) {
  for (int iteration = 0; iteration < 300; ++iteration) {
    const std::vector<Vec2> p = joint_positions(robot, q);
    const Vec2 error = target - p.back();
    if (error.norm() < 1e-12) return true;
    Eigen::Matrix2d jjt = Eigen::Matrix2d::Identity() * 1e-4;  // lambda = 0.01
    std::vector<Vec2> column(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec2 arm = p.back() - p[i];
      column[i] = Vec2(-arm.y(), arm.x());
      jjt += column[i] * column[i].transpose();
    }
    const Vec2 w = jjt.inverse() * (error.norm() > 0.1 ? Vec2(0.1 * error.normalized()) : error);
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += column[i].dot(w);
  }
  return (target - joint_positions(robot, q).back()).norm() < 1e-9;
}

// A collision-free IK solution for the tip at `target`, joints in the robot's limits, no link
// crossing another: from random starting configurations, as the demo's goal sampler draws
// them, but spread more and more widely from the straight arm so that narrow worlds find one.
std::vector<double> goal_by_inverse_kinematics(const Robot& robot, const World& world, const Vec2& target,
                                               std::uint64_t seed) {
  Rng rng(seed);
  for (int attempt = 0; attempt < 20000; ++attempt) {
    const double spread = std::min(kPi, 0.2 + 0.002 * attempt);
    std::vector<double> q;
    for (std::size_t k = 0; k < robot.links.size(); ++k) q.push_back(rng.uniform(-spread, spread));
    if (!reach_point(robot, target, q)) continue;
    for (double& x : q) x = wrapped(x);
    bool in_limits = true;
    for (std::size_t k = 0; k < q.size(); ++k)
      in_limits = in_limits && q[k] >= robot.links[k].joint_min && q[k] <= robot.links[k].joint_max;
    if (in_limits && !crosses_itself(joint_positions(robot, q)) && !arm_collides(robot, world, q)) return q;
  }
  throw std::runtime_error("no collision-free inverse kinematics solution for the goal found");
}

Robot ompl_demo_robot(int links) {
  Robot robot = scaled_robot(links, 1.0, false);                      // the demo's unit chain of equal links
  for (Link& l : robot.links) l.joint_min = -kPi, l.joint_max = kPi;  // its bounds
  return robot;
}

GeneratedScene ompl_demo_scene(const std::string& name, int links, World world, const Vec2& base, const Vec2& target,
                               std::uint64_t seed) {
  GeneratedScene s;
  s.problem.name = name + "-" + std::to_string(links);
  s.problem.robot = ompl_demo_robot(links);
  s.problem.robot.base = base;
  add_walls(world, 0.25 / links);
  s.problem.world = std::move(world);
  s.problem.start.assign(static_cast<std::size_t>(links), 0.0);  // the demo's 1e-7, "zero is dangerous" for it
  s.problem.goal = goal_by_inverse_kinematics(s.problem.robot, s.problem.world, target, seed);
  s.comment = "OMPL's PlanarManipulator '" + name +
              "' problem (demos/PlanarManipulator/PlanarManipulatorPolyWorld.h) at " + std::to_string(links) +
              " links: a unit arm of equal links, joints in [-pi, pi], start with every joint " +
              "at 0, the world box as walls; the goal a collision-free inverse-kinematics solution for the demo's " +
              "goal position (" + text(target.x()) + ", " + text(target.y()) + "), orientation free, drawn with seed " +
              std::to_string(seed) + ".";
  return s;
}

// The paper's Table 1.
Robot table1_robot() {
  Robot robot;
  const double table[3][6] = {
      {0.30, 3.0, 3.0, 8.0, 10.0, 30.0}, {0.30, 3.0, 3.0, 8.0, 15.0, 25.0}, {0.20, 2.0, 3.0, 8.0, 20.0, 25.0}};
  for (const auto& t : table) {
    Link l{.length = t[0],
           .mass = t[1],
           .max_velocity = t[2],
           .max_acceleration = t[3],
           .max_jerk = t[4],
           .max_torque = t[5]};
    l.inertia = l.mass * l.length * l.length / 12.0;
    robot.links.push_back(l);
  }
  return robot;
}

}  // namespace

Robot scaled_robot(int links, double reach, bool vertical) {
  if (links < 1) throw std::invalid_argument("an arm needs at least one link");
  Robot robot;
  if (vertical) robot.gravity = Vec2(0.0, -9.81);
  for (int k = 0; k < links; ++k) {
    const double tipward = links > 1 ? static_cast<double>(k) / (links - 1) : 0.0;
    robot.links.push_back(scaled_link(reach / links, 10.0, 3.0, 8.0, to_half(10.0 + 10.0 * tipward)));
  }
  size_torques(robot, 2.2);
  return robot;
}

GeneratedScene random_scene(const RandomSceneOptions& o, int index) {
  if (o.links.min < 1 || o.links.max < o.links.min || o.obstacles.min < 0 || o.obstacles.max < o.obstacles.min)
    throw std::invalid_argument("random scenes: bad link or obstacle range");
  const std::vector<Kind> kinds = allowed_kinds(o);
  Rng rng(scene_seed(o.seed, index));
  for (int attempt = 0; attempt < o.max_attempts; ++attempt) {
    GeneratedScene s;
    Problem& p = s.problem;
    p.robot = random_robot(rng, rng.integer(o.links), rng.chance(o.gravity_share));
    double reach = 0.0;
    for (const Link& l : p.robot.links) reach += l.length;
    const int count = rng.integer(o.obstacles);
    while (static_cast<int>(p.world.circles.size() + p.world.polygons.size()) < count)
      add_obstacle(rng, kinds[rng.next() % kinds.size()], reach, p.world);
    auto start = free_configuration(rng, p.robot, p.world);
    auto goal = start ? free_configuration(rng, p.robot, p.world) : std::nullopt;
    if (!goal) continue;
    p.start = std::move(*start), p.goal = std::move(*goal);
    if (o.straight_collides && !straight_quintic_collides(p)) continue;
    char name[64];
    std::snprintf(name, sizeof name, "random-s%llu-%04d", static_cast<unsigned long long>(o.seed), index);
    p.name = name;
    s.comment = describe(o, index, attempt, p);
    return s;
  }
  throw std::runtime_error("random scene " + std::to_string(index) + ": no valid scene in " +
                           std::to_string(o.max_attempts) + " draws");
}

GeneratedScene corridor_scene(int links, std::uint64_t seed) {
  const double side = 1.25, len = 1.0 / links;
  const double gap = len * (1.1 * kPi + std::log(links) / links);
  const double w = side * 0.5 - gap, h1 = gap, h2 = side - gap;
  if (links < 7 || w <= 0.0) throw std::invalid_argument("corridor: needs at least 7 links");
  World world;
  world.polygons = {box(0.0, h1, w, h2), box(w + gap, h1, side, h2)};  // two blocks, the gap between
  const Vec2 target((w + gap) * 0.95, std::min(4.0 * gap, 0.5));
  return ompl_demo_scene("corridor", links, std::move(world), Vec2(0.0, gap / 2.0), target, seed);
}

GeneratedScene constricted_scene(int links, std::uint64_t seed) {
  if (links < 3) throw std::invalid_argument("constricted: needs at least 3 links");  // 2 flattens a block
  const double gap = std::log10(links) / links * 2.0, inner = 1.0 / links, y = 0.5, top = 1.25;
  World world;
  world.polygons = {box(0.0, 0.0, 0.5, y - inner), box(0.0, y + inner, 0.5, top),  // the corridor's sides
                    box(0.5 + gap, 0.5 + gap / 2.0, 1.0, 0.5 + gap)};              // between start and goal
  return ompl_demo_scene("constricted", links, std::move(world), Vec2(0.0, y), Vec2(0.75, 0.5 + 1.5 * gap), seed);
}

GeneratedScene free_space_scene(int links) {
  GeneratedScene s;
  s.problem.name = "free-" + std::to_string(links);
  s.problem.robot = scaled_robot(links, 0.8, false);
  s.problem.start.assign(static_cast<std::size_t>(links), 0.5);
  s.problem.goal.assign(static_cast<std::size_t>(links), 1.0);
  s.comment = "Free space, " + std::to_string(links) +
              " equal links of the paper's arm scaled to its 0.8 m reach, every joint from 0.5 to 1.0 rad: the " +
              "straight quintic is collision-free and in range (issue 10's scaling in links).";
  return s;
}

GeneratedScene many_circles_scene(int count, bool in_reach, std::uint64_t seed) {
  GeneratedScene s;
  Problem& p = s.problem;
  p.name = std::string(in_reach ? "near" : "far") + "-circles-" + std::to_string(count);
  p.robot = table1_robot();
  p.start = {0.3, 1.2, 0.8};  // paper case 1
  p.goal = {2.1, 0.6, 1.5};
  Rng rng(seed);
  while (static_cast<int>(p.world.circles.size()) < count) {
    // In reach: below the base, where the motion over the top need not go; else 4.5-5.5 m out.
    const double a = in_reach ? rng.uniform(kPi + 0.3, 2.0 * kPi - 0.3) : rng.uniform(0.0, 2.0 * kPi);
    const double d = in_reach ? rng.uniform(0.1, 0.8) : rng.uniform(4.5, 5.5);
    const Circle c{rounded(Vec2(d * std::cos(a), d * std::sin(a))), 0.01};
    World one{{}, {c}};
    if (!arm_collides(p.robot, one, p.start) && !arm_collides(p.robot, one, p.goal)) p.world.circles.push_back(c);
  }
  s.comment = "Paper case 1's robot (Table 1), start and goal, no other obstacles, with " + std::to_string(count) +
              " circles of radius 1 cm " +
              (in_reach ? "in reach below the base (0.1-0.8 m out)" : "out of reach (4.5-5.5 m from the base)") +
              ", drawn with seed " + std::to_string(seed) + " (issue 10's scaling in obstacles).";
  return s;
}

}  // namespace heptaplan::bench
