// What to plan and how: geometry, the robot, the world, Problem and Options, and the
// kinematics and clearance queries of the core's model headers.
#include "bindings.hpp"

#include <limits>

namespace heptaplan::python {
namespace {

constexpr long long kIntMax = std::numeric_limits<int>::max();
constexpr long long kLongMax = std::numeric_limits<long>::max();

// A uniform rod, as the scene file assumes when it gives no inertia.
void default_inertia(Link& link, const py::dict& given) {
  if (!given.contains("inertia")) link.inertia = link.mass * link.length * link.length / 12.0;
}

// A Polygon, a dict of its fields, or its vertices as any (n, 2) array-like.
Polygon to_polygon(py::handle value, const std::string& what) {
  if (py::isinstance<Polygon>(value) || py::isinstance<py::dict>(value)) return to_struct<Polygon>(value, what);
  return Polygon{to_points(value, what)};
}

Circle to_circle(py::handle value, const std::string& what) { return to_struct<Circle>(value, what); }
Link to_link(py::handle value, const std::string& what) { return to_struct<Link>(value, what); }

void bind_geometry(py::module_& m) {
  PlainData<Circle> circle(m, "Circle", "A solid disc obstacle.");
  circle.point("center", &Circle::center, "(x, y), m").number("radius", &Circle::radius, "m, > 0").finish();

  PlainData<Polygon> polygon(m, "Polygon", "A simple polygon obstacle (convex or not, either winding); solid.");
  polygon.field(
      "vertices", [](const Polygon& p) { return array_of(p.vertices); },
      [](Polygon& p, py::handle v) { p.vertices = to_points(v, "Polygon.vertices"); }, "(n, 2) array of vertices, m");
  polygon.finish();
  m.def(
      "polygon_defect", [](const Polygon& polygon) { return polygon_defect(polygon); }, py::arg("polygon"),
      "Why the polygon cannot be an obstacle (too few vertices, zero area, a self-touching boundary), or None.");
}

void bind_robot(py::module_& m) {
  PlainData<Link> link(m, "Link",
                       "One link of the arm and its joint (at the link's base end). Without an inertia it is a "
                       "uniform rod, mass * length**2 / 12, as in a scene file.");
  link.number("length", &Link::length, "m, > 0")
      .number("mass", &Link::mass, "kg, > 0")
      .number("max_velocity", &Link::max_velocity, "rad/s, > 0")
      .number("max_acceleration", &Link::max_acceleration, "rad/s^2, > 0")
      .number("max_jerk", &Link::max_jerk, "rad/s^3, > 0")
      .number("max_torque", &Link::max_torque, "N m, > 0")
      .number("com", &Link::com, "centre of mass, as a fraction of the length from the joint")
      .number("inertia", &Link::inertia, "kg m^2 about the centre of mass")
      .number("joint_min", &Link::joint_min, "rad, lowest relative joint angle")
      .number("joint_max", &Link::joint_max, "rad, highest relative joint angle")
      .number("radius", &Link::radius, "m; 0 = a line segment, > 0 = a capsule")
      .finish(default_inertia);

  PlainData<Robot> robot(m, "Robot", "The planar serial arm: base, gravity and links (base first).");
  robot.point("base", &Robot::base, "(x, y) of the first joint, m")
      .point("gravity", &Robot::gravity, "m/s^2; (0, -9.81) for an arm in a vertical plane")
      .items("links", &Robot::links, &to_link, "the links, base first (a tuple of copies: assign a list to change)");
  robot.cls().def_property_readonly("dof", &Robot::dof, "number of links (joints)");
  robot.finish();

  PlainData<World> world(m, "World", "The obstacles.");
  world.items("polygons", &World::polygons, &to_polygon, "Polygons, or (n, 2) vertex arrays")
      .items("circles", &World::circles, &to_circle, "Circles");
  world.cls().def("empty", &World::empty, "True when there are no obstacles.");
  world.finish();

  PlainData<Problem> problem(m, "Problem",
                             "What to plan: an arm among obstacles, from start to goal through any via points.");
  problem
      .field(
          "name", [](const Problem& p) { return p.name; },
          [](Problem& p, py::handle v) {
            if (!PyUnicode_Check(v.ptr())) throw py::type_error("Problem.name: expected a str, got " + type_name(v));
            p.name = v.cast<std::string>();
          },
          "shown in results and reports")
      .nested("robot", &Problem::robot, "the Robot")
      .nested("world", &Problem::world, "the World")
      .vector("start", &Problem::start, "relative joint angles, rad, one per link")
      .vector("goal", &Problem::goal, "relative joint angles, rad, one per link")
      .configurations("via", &Problem::via,
                      "configurations passed through in order, each as start (a tuple of copies: assign a list to "
                      "change); plans a path of pieces");
  problem.cls().def(
      "check", [](const Problem& p) { check_problem(p); },
      "Raises ValueError naming the first field a scene file would refuse (plan() checks the same).");
  problem.finish();
}

void bind_options(py::module_& m) {
  PlainData<GeneticOptions> ga(m, "GeneticOptions", "The paper's real-coded GA, shared by both of its steps.");
  ga.integer("population", &GeneticOptions::population, 0, kIntMax, ">= 2")
      .number("mutation_rate", &GeneticOptions::mutation_rate, "in [0, 1]")
      .number("selection_rate", &GeneticOptions::selection_rate,
              "fraction of the population kept each generation; keeps 1 .. population - 1")
      .finish();

  PlainData<PathOptions> path(m, "PathOptions", "Step 1: the joint path.");
  path.choice("family", &PathOptions::family,
              "a PathFamily (or its name): 'auto' by default (pieces where one polynomial finds no path)")
      .choice("optimizer", &PathOptions::optimizer,
              "an Optimizer (or its name): 'structured' by default, 'paper-ga' the paper's")
      .integer("generations", &PathOptions::generations, 0, kIntMax, "of the paper's GA, >= 1")
      .range("coefficients", &PathOptions::coefficients, "(lo, hi) of a6 and a7 of every joint")
      .integer("evaluations", &PathOptions::evaluations, 0, kLongMax,
               "path evaluations; 0 = the default (structured: until its first certified path; pagmo: 2500)")
      .integer("population", &PathOptions::population, 0, kIntMax, "of a pagmo optimizer; 0 = its default, else >= 7")
      .integer("lanes", &PathOptions::lanes, 0, kIntMax,
               "independent restart chains sharing the evaluations, 1 .. 1024")
      .number("min_clearance", &PathOptions::min_clearance, "m: the certified clearance a success must keep, >= 0")
      .finish();

  PlainData<DurationOptions> duration(m, "DurationOptions", "Step 2: the total time T.");
  duration
      .choice("search", &DurationOptions::search,
              "a DurationSearch (or its name): 'exact' by default, 'ga' the paper's")
      .integer("generations", &DurationOptions::generations, 0, kIntMax, "of the paper's GA, >= 1")
      .range("range", &DurationOptions::range, "(lo, hi), s, searched for T; 0 <= lo")
      .number("torque_weight", &DurationOptions::torque_weight, "the weighting factor a of Eq. 11, in [0, 1]")
      .finish();

  PlainData<Options> options(
      m, "Options",
      "How to plan. Defaults are the paper's settings where it has them; "
      "Options(path={'optimizer': 'paper-ga'}, duration={'search': 'ga'}) is the paper's method.");
  options
      .field(
          "seed", [](const Options& o) { return o.seed; },
          [](Options& o, py::handle v) { o.seed = to_seed(v, "Options.seed"); },
          "random seed, an unsigned 64-bit integer")
      .integer("samples", &Options::samples, 0, kIntMax, "points of r checked along the path while searching, >= 3")
      .number("time_limit", &Options::time_limit, "s of wall time per plan, > 0")
      .choice("objective", &Options::objective,
              "an Objective (or its name): 'length' by default, 'time' the least T (needs the exact duration search)")
      .nested("ga", &Options::ga, "GeneticOptions")
      .nested("path", &Options::path, "PathOptions")
      .nested("duration", &Options::duration, "DurationOptions")
      .finish();
}

// theta of shape (..., dof) -> joint positions of shape (..., dof + 1, 2).
py::array_t<double> positions(const Robot& robot, py::handle theta_in) {
  const auto theta = to_array(theta_in, "joint_positions: theta");
  const auto dof = static_cast<py::ssize_t>(robot.dof());
  if (theta.ndim() < 1 || theta.shape(theta.ndim() - 1) != dof)
    throw py::value_error("joint_positions: theta must end in one angle per link (" + std::to_string(dof) + ")");
  std::vector<py::ssize_t> shape(theta.shape(), theta.shape() + theta.ndim() - 1);
  shape.push_back(dof + 1);
  shape.push_back(2);
  py::array_t<double> out(shape);
  const double* in = theta.data();
  double* o = out.mutable_data();
  std::vector<Vec2> p(static_cast<std::size_t>(dof + 1));
  for (py::ssize_t i = 0; i < theta.size() / std::max<py::ssize_t>(dof, 1); ++i, in += dof) {
    joint_positions(robot, std::span<const double>(in, static_cast<std::size_t>(dof)), p);
    for (const Vec2& v : p) *o++ = v.x(), *o++ = v.y();
  }
  return out;
}

std::vector<double> configuration(const Robot& robot, py::handle theta, const char* what) {
  std::vector<double> q = to_vector(theta, std::string(what) + ": theta");
  if (static_cast<int>(q.size()) != robot.dof())
    throw py::value_error(std::string(what) + ": expected " + std::to_string(robot.dof()) + " joint angles, got " +
                          std::to_string(q.size()));
  return q;
}

void bind_kinematics(py::module_& m) {
  m.def("joint_positions", &positions, py::arg("robot"), py::arg("theta"),
        "Positions of the joints p_0 (the base) .. p_N (the tip) at relative joint angles theta.\n\n"
        "theta has shape (..., dof); the result has shape (..., dof + 1, 2).");
  m.def(
      "inverse_kinematics",
      [](const Robot& robot, py::handle position, py::handle orientation,
         Elbow elbow) -> std::optional<std::vector<double>> {
        if (robot.dof() != 3)
          throw py::value_error("inverse_kinematics: needs a 3-link robot, got " + std::to_string(robot.dof()));
        const Pose pose{to_vec2(position, "inverse_kinematics: position"),
                        to_number(orientation, "inverse_kinematics: orientation"), elbow};
        const auto theta = inverse_kinematics(robot, pose);
        if (!theta) return std::nullopt;
        return std::vector<double>(theta->begin(), theta->end());
      },
      py::arg("robot"), py::arg("position"), py::arg("orientation"), py::arg("elbow") = Elbow::up,
      "Relative joint angles of a 3-link arm reaching a tip position with link 3 at an absolute orientation "
      "(rad), within the joint limits; None when out of reach.");
  m.def(
      "arm_clearance",
      [](const Robot& robot, const World& world, py::handle theta) {
        return arm_clearance(robot, world, configuration(robot, theta, "arm_clearance"));
      },
      py::arg("robot"), py::arg("world"), py::arg("theta"),
      "Smallest link clearance (m) at theta; <= 0 is a collision, inf without obstacles.");
  m.def(
      "link_clearances",
      [](const Robot& robot, const World& world, py::handle theta) {
        std::vector<double> out(static_cast<std::size_t>(robot.dof()));
        link_clearances(robot, world, configuration(robot, theta, "link_clearances"), out);
        return array_of(out);
      },
      py::arg("robot"), py::arg("world"), py::arg("theta"), "Each link's clearance (m) at theta.");
  m.def(
      "arm_collides",
      [](const Robot& robot, const World& world, py::handle theta) {
        return arm_collides(robot, world, configuration(robot, theta, "arm_collides"));
      },
      py::arg("robot"), py::arg("world"), py::arg("theta"), "True when some link touches or enters an obstacle.");
}

}  // namespace

void bind_problem(py::module_& m) {
  bind_geometry(m);
  bind_robot(m);
  bind_options(m);
  bind_kinematics(m);
}

}  // namespace heptaplan::python
