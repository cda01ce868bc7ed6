// The plan and what it returns: the joint path, the trajectory (sampled into NumPy arrays),
// the result with its reports and certificates, and verify.
#include "bindings.hpp"

#include <heptaplan/io/result.hpp>

#include <algorithm>

namespace heptaplan::python {
namespace {

// The states at the times of t (any shape): angle, ... of shape t.shape + (dof,), tip t.shape + (2,).
struct Samples {
  py::array time, angle, velocity, acceleration, jerk, torque, tip;
};

std::vector<py::ssize_t> shape_plus(const py::array& t, py::ssize_t last) {
  std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
  shape.push_back(last);
  return shape;
}

Samples sample(const Trajectory& trajectory, py::handle times) {
  const auto t = to_array(times, "Trajectory.sample: t");
  const auto dof = static_cast<py::ssize_t>(trajectory.dof());
  py::array_t<double> time(std::vector<py::ssize_t>(t.shape(), t.shape() + t.ndim()));
  py::array_t<double> per_joint[5] = {py::array_t<double>(shape_plus(t, dof)), py::array_t<double>(shape_plus(t, dof)),
                                      py::array_t<double>(shape_plus(t, dof)), py::array_t<double>(shape_plus(t, dof)),
                                      py::array_t<double>(shape_plus(t, dof))};
  py::array_t<double> tip(shape_plus(t, 2));
  const double* in = t.data();
  double* time_out = time.mutable_data();
  double* out[5];
  for (int q = 0; q < 5; ++q) out[q] = per_joint[q].mutable_data();
  double* tip_out = tip.mutable_data();
  {
    py::gil_scoped_release release;  // only this function holds the new arrays
    const double duration = trajectory.duration();
    State s;
    for (py::ssize_t i = 0; i < t.size(); ++i) {
      // As Trajectory::state(t): clamped to [0, T].
      trajectory.state_at(std::clamp(in[i] / duration, 0.0, 1.0), s);
      time_out[i] = std::clamp(in[i], 0.0, duration);
      const std::vector<double>* q[5] = {&s.angle, &s.velocity, &s.acceleration, &s.jerk, &s.torque};
      for (int k = 0; k < 5; ++k) out[k] = std::copy(q[k]->begin(), q[k]->end(), out[k]);
      *tip_out++ = s.tip.x(), *tip_out++ = s.tip.y();
    }
  }
  return {time, per_joint[0], per_joint[1], per_joint[2], per_joint[3], per_joint[4], tip};
}

void check_joint(const JointPath& path, int joint, int derivative) {
  if (joint < 0 || joint >= path.dof())
    throw py::index_error("joint " + std::to_string(joint) + " of a " + std::to_string(path.dof()) + "-joint path");
  if (derivative < 0 || derivative > 7)
    throw py::value_error("derivative must be in 0 .. 7, got " + std::to_string(derivative));
}

py::array_t<double> rows_of(const std::vector<Coefficients>& joints) {
  py::array_t<double> out({static_cast<py::ssize_t>(joints.size()), py::ssize_t{8}});
  double* o = out.mutable_data();
  for (const Coefficients& c : joints) o = std::copy(c.begin(), c.end(), o);
  return out;
}

// The one-piece path's rows; a piecewise path has none that would mean anything on their own.
py::array_t<double> coefficients_of(const JointPath& path) {
  if (path.piecewise())
    throw py::value_error("JointPath.joints: a piecewise path (" + std::to_string(path.pieces.size()) +
                          " pieces) has no single row per joint; use JointPath.pieces");
  return rows_of(path.joints());
}

std::vector<Coefficients> rows_from(py::handle coefficients, const std::string& what) {
  const auto a = to_array(coefficients, what);
  if (a.ndim() != 2 || a.shape(1) != 8)
    throw py::value_error(what + " must have shape (dof, 8): a0 .. a7 of each joint");
  std::vector<Coefficients> joints;
  for (py::ssize_t k = 0; k < a.shape(0); ++k) {
    Coefficients c;
    std::copy(a.data(k, 0), a.data(k, 0) + 8, c.begin());
    joints.push_back(c);
  }
  return joints;
}

JointPath path_of(py::handle coefficients) {
  return JointPath::single(rows_from(coefficients, "JointPath: coefficients"));
}

// A piecewise path from PathPieces, refused (ValueError) unless it is a valid tiling with C3
// knots (path_defect). The boundary conditions are the planner's and verify()'s to check.
JointPath path_of_pieces(const std::vector<PathPiece>& pieces) {
  JointPath path{pieces};
  if (const std::string defect = path_defect(path, path.dof()); !defect.empty())
    throw py::value_error("JointPath.from_pieces: " + defect);
  return with_exact_tiling(std::move(path));
}

// Pickled as the coefficients (a one-piece path, as always) or a list of (begin, end, rows).
py::object path_state(const JointPath& p) {
  if (!p.piecewise()) return coefficients_of(p);
  py::list pieces;
  for (const PathPiece& piece : p.pieces) pieces.append(py::make_tuple(piece.begin, piece.end, rows_of(piece.joints)));
  return pieces;
}

JointPath path_from_state(const py::object& state) {
  if (!py::isinstance<py::list>(state)) return path_of(state);
  std::vector<PathPiece> pieces;
  for (py::handle t : state.cast<py::list>()) {
    if (!py::isinstance<py::tuple>(t) || py::len(t) != 3)
      throw py::value_error("JointPath: a pickled piecewise path is a list of (begin, end, coefficients)");
    const auto piece = t.cast<py::tuple>();
    pieces.push_back({to_number(piece[0], "JointPath: begin"), to_number(piece[1], "JointPath: end"),
                      rows_from(piece[2], "JointPath: pieces")});
  }
  return path_of_pieces(pieces);
}

void bind_path_piece(py::module_& m) {
  py::class_<PathPiece>(m, "PathPiece",
                        "One interval [begin, end] of r of a piecewise JointPath and its polynomials, in the piece's "
                        "own u = (r - begin) / (end - begin): coefficients of shape (dof, 8), ascending powers of u.")
      .def(py::init([](double begin, double end, py::handle coefficients) {
             return PathPiece{begin, end, rows_from(coefficients, "PathPiece: coefficients")};
           }),
           py::arg("begin"), py::arg("end"), py::arg("coefficients"))
      .def_readonly("begin", &PathPiece::begin)
      .def_readonly("end", &PathPiece::end)
      .def_property_readonly(
          "coefficients", [](const PathPiece& p) { return rows_of(p.joints); }, "shape (dof, 8), powers of u")
      .def(py::pickle([](const PathPiece& p) { return py::make_tuple(p.begin, p.end, rows_of(p.joints)); },
                      [](const py::tuple& t) {
                        if (t.size() != 3) throw py::value_error("PathPiece: pickled as (begin, end, coefficients)");
                        return PathPiece{to_number(t[0], "PathPiece: begin"), to_number(t[1], "PathPiece: end"),
                                         rows_from(t[2], "PathPiece: coefficients")};
                      }))
      .def("__repr__", [](const PathPiece& p) {
        return "PathPiece(begin=" + py::repr(py::float_(p.begin)).cast<std::string>() +
               ", end=" + py::repr(py::float_(p.end)).cast<std::string>() + ", dof=" + std::to_string(p.joints.size()) +
               ")";
      });
}

std::string path_repr(const JointPath& p) {
  std::string out = "JointPath(dof=" + std::to_string(p.dof());
  if (p.piecewise()) out += ", pieces=" + std::to_string(p.pieces.size());
  return out + ")";
}

void bind_joint_path(py::module_& m) {
  py::class_<JointPath>(m, "JointPath",
                        "Per joint, one 7th-degree polynomial of normalised time r in [0, 1] (coefficients a0 .. a7), "
                        "or a chain of them over consecutive intervals of r joined with continuous angle, velocity, "
                        "acceleration and jerk (pieces).")
      .def(py::init(&path_of), py::arg("coefficients"), "The one-piece path from an array of shape (dof, 8).")
      .def_static("from_pieces", &path_of_pieces, py::arg("pieces"),
                  "A piecewise path from PathPieces that tile [0, 1] in order with C3 knots (within 1e-12 and "
                  "1e-9, as result.json asks); raises ValueError naming the defect otherwise.")
      .def_static(
          "from_genes",
          [](py::handle start, py::handle goal, py::handle genes) {
            const auto s = to_vector(start, "JointPath.from_genes: start"),
                       g = to_vector(goal, "JointPath.from_genes: goal"),
                       x = to_vector(genes, "JointPath.from_genes: genes");
            if (g.size() != s.size() || x.size() != 2 * s.size())
              throw py::value_error(
                  "JointPath.from_genes: start and goal need one angle per joint and genes two "
                  "numbers (a6, a7) per joint");
            return JointPath::from_genes(s, g, x);
          },
          py::arg("start"), py::arg("goal"), py::arg("genes"),
          "The path with these ends and genes (a6_1, a7_1, a6_2, a7_2, ...), the paper's chromosome.")
      .def_property_readonly("joints", &coefficients_of,
                             "coefficients, shape (dof, 8), of a one-piece path (ValueError for a piecewise one)")
      .def_property_readonly("dof", &JointPath::dof)
      .def_readonly("pieces", &JointPath::pieces, "the PathPieces (one, [0, 1], for the paper's path)")
      .def_property_readonly("piecewise", &JointPath::piecewise, "more than one piece")
      .def_property_readonly(
          "knots", [](const JointPath& p) { return array_of(p.knots()); }, "r where pieces meet (empty for one piece)")
      .def(
          "value",
          [](const JointPath& p, int joint, double r, int derivative) {
            check_joint(p, joint, derivative);
            return p.value(joint, r, derivative);
          },
          py::arg("joint"), py::arg("r"), py::arg("derivative") = 0, "d-th r-derivative of joint (0-based) at r.")
      .def(
          "evaluate",
          [](const JointPath& p, py::handle r_in, int derivative) {
            check_joint(p, 0, derivative);
            const auto r = to_array(r_in, "JointPath.evaluate: r");
            py::array_t<double> out(shape_plus(r, p.dof()));
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < r.size(); ++i, o += p.dof())
              p.evaluate(r.data()[i], derivative, std::span<double>(o, static_cast<std::size_t>(p.dof())));
            return out;
          },
          py::arg("r"), py::arg("derivative") = 0, "Every joint at r (any shape): shape r.shape + (dof,).")
      .def(
          "peak",
          [](const JointPath& p, int joint, int derivative) {
            check_joint(p, joint, derivative);
            return p.peak(joint, derivative);
          },
          py::arg("joint"), py::arg("derivative"), "Exact largest |d-th r-derivative| of joint over r in [0, 1].")
      .def(
          "range",
          [](const JointPath& p, int joint) {
            check_joint(p, joint, 0);
            return p.range(joint);
          },
          py::arg("joint"), "Exact (minimum, maximum) of joint's angle over r in [0, 1].")
      .def(py::pickle(&path_state, &path_from_state))
      .def("__repr__", &path_repr);
}

void bind_trajectory(py::module_& m) {
  py::class_<State>(m, "State", "The arm at one instant.")
      .def_readonly("time", &State::time, "s")
      .def_property_readonly(
          "angle", [](const State& s) { return array_of(s.angle); }, "rad, relative joint angles")
      .def_property_readonly(
          "velocity", [](const State& s) { return array_of(s.velocity); }, "rad/s")
      .def_property_readonly(
          "acceleration", [](const State& s) { return array_of(s.acceleration); }, "rad/s^2")
      .def_property_readonly(
          "jerk", [](const State& s) { return array_of(s.jerk); }, "rad/s^3")
      .def_property_readonly(
          "torque", [](const State& s) { return array_of(s.torque); }, "N m, inverse dynamics")
      .def_property_readonly(
          "tip", [](const State& s) { return array_of(s.tip); }, "m, the end of the last link")
      .def("__repr__", [](const State& s) { return "State(time=" + std::to_string(s.time) + ")"; });

  py::class_<Samples>(m, "Samples",
                      "States at many times, as arrays: time has the shape of t; angle, velocity, acceleration, "
                      "jerk and torque t.shape + (dof,); tip t.shape + (2,).")
      .def_readonly("time", &Samples::time, "s, clamped to [0, T]")
      .def_readonly("angle", &Samples::angle, "rad, relative joint angles")
      .def_readonly("velocity", &Samples::velocity, "rad/s")
      .def_readonly("acceleration", &Samples::acceleration, "rad/s^2")
      .def_readonly("jerk", &Samples::jerk, "rad/s^3")
      .def_readonly("torque", &Samples::torque, "N m")
      .def_readonly("tip", &Samples::tip, "m, end-effector position")
      .def("__repr__", [](const Samples& s) {
        return "Samples(shape=" + py::repr(s.time.attr("shape")).cast<std::string>() + ")";
      });

  py::class_<Trajectory>(m, "Trajectory",
                         "The motion in time: a joint path followed at constant speed along r = t / T.")
      .def(py::init<Robot, JointPath, double>(), py::arg("robot"), py::arg("path"), py::arg("duration"))
      .def_property_readonly("robot", &Trajectory::robot, py::return_value_policy::copy, "the Robot (a copy)")
      .def_property_readonly("path", &Trajectory::path, py::return_value_policy::copy, "the JointPath (a copy)")
      .def_property_readonly("duration", &Trajectory::duration, "T, s")
      .def_property_readonly("dof", &Trajectory::dof)
      .def(
          "state", [](const Trajectory& tr, py::handle t) { return tr.state(to_number(t, "Trajectory.state: t")); },
          py::arg("t"), "The State at time t (s), clamped to [0, T].")
      .def("sample", &sample, py::arg("t"),
           "The states at the times in t (s; a number or an array of any shape, clamped to [0, T]) as a Samples "
           "of NumPy arrays; sample(t).angle[i] == state(t[i]).angle.")
      .def("__repr__", [](const Trajectory& tr) {
        return "Trajectory(dof=" + std::to_string(tr.dof()) + ", duration=" + std::to_string(tr.duration()) + ")";
      });
}

template <class T, class V>
auto numbers(std::vector<V> T::*member) {
  return [member](const T& t) { return array_of(t.*member); };
}

void bind_reports(py::module_& m) {
  py::class_<Individual>(m, "Individual",
                         "A GA's best individual and the generation (1-based) it first was the best in.")
      .def_property_readonly("genes", numbers(&Individual::genes))
      .def_readonly("fitness", &Individual::fitness)
      .def_readonly("generation", &Individual::generation)
      .def("__repr__", [](const Individual& i) {
        return "Individual(generation=" + std::to_string(i.generation) + ", fitness=" + std::to_string(i.fitness) + ")";
      });

  py::class_<Peaks>(m, "Peaks", "The largest |value| of each quantity over the whole motion, per joint.")
      .def_property_readonly("velocity", numbers(&Peaks::velocity), "rad/s")
      .def_property_readonly("acceleration", numbers(&Peaks::acceleration), "rad/s^2")
      .def_property_readonly("jerk", numbers(&Peaks::jerk), "rad/s^3")
      .def_property_readonly("torque", numbers(&Peaks::torque), "N m");

  py::class_<PathReport>(m, "PathReport", "Step 1: the joint path search.")
      .def_readonly("path", &PathReport::path, "the certified JointPath, or None")
      .def_readonly("fitness", &PathReport::fitness, "Eq. 8: 1 / (f_1 + ... + f_N)")
      .def_property_readonly("joint_distance", numbers(&PathReport::joint_distance), "f_k of Eq. 9")
      .def_property_readonly("history", numbers(&PathReport::history),
                             "best fitness after each step of the search (history_unit)")
      .def_readonly("history_unit", &PathReport::history_unit,
                    "what a step of history is: 'generation' (a GA, pagmo) or 'start' (structured)")
      .def_readonly("escape_evaluations", &PathReport::escape_evaluations,
                    "evaluations to the first certified path, where the search records it, or None")
      .def_readonly("escape", &PathReport::escape, "the first best with non-zero fitness, or None")
      .def_readonly("evolved", &PathReport::evolved, "the final best, or None")
      .def_readonly("evaluations", &PathReport::evaluations)
      .def_readonly("rejected", &PathReport::rejected, "best candidates the continuous certificate refused")
      .def_readonly("restarts", &PathReport::restarts, "pagmo optimizers: fresh populations after a stall")
      .def_readonly("samples_added", &PathReport::samples_added, "pagmo optimizers: points of r added at contacts")
      .def_readonly("violation", &PathReport::violation, "pagmo optimizers: the best's constraint violation, or None")
      .def_readonly("family", &PathReport::family,
                    "the PathFamily the path is of: 'single' (one polynomial per joint) or 'pieces'")
      .def_readonly("single_evaluations", &PathReport::single_evaluations,
                    "path family auto: evaluations the one-polynomial search tried first spent (0 if not tried)")
      .def_readonly("single_cut_short", &PathReport::single_cut_short,
                    "path family auto: the first try stopped at its half of the time limit")
      .def_readonly("waypoint_failure", &PathReport::waypoint_failure,
                    "why no chain of pieces was found where one was tried ('' otherwise)")
      .def_readonly("obstruction", &PathReport::obstruction,
                    "no path found: what stood in the way (Obstruction), or None")
      .def_property_readonly("escape_generation", &PathReport::escape_generation,
                             "the first generation whose best fitness is non-zero, or None");

  py::class_<DurationReport>(m, "DurationReport", "Step 2: the duration search.")
      .def_readonly("fitness", &DurationReport::fitness, "F2 of Eq. 11")
      .def_readonly("peak", &DurationReport::peak, "Peaks of the trajectory, or None")
      .def_property_readonly(
          "feasible", [](const DurationReport& d) { return tuple_of(d.feasible); },
          "(lo, hi), s: every T in it meets every limit")
      .def_readonly("binding", &DurationReport::binding, "the limit that sets the shortest feasible T")
      .def_readonly("torque_points_added", &DurationReport::torque_points_added)
      .def_property_readonly("history", numbers(&DurationReport::history),
                             "the paper's GA: best fitness per generation")
      .def_readonly("escape", &DurationReport::escape)
      .def_readonly("evolved", &DurationReport::evolved);

  py::class_<Certificates>(m, "Certificates", "What was proven of the trajectory.")
      .def_readonly("clearance", &Certificates::clearance, "m, certified lower bound; None without obstacles")
      .def_readonly("tolerance", &Certificates::tolerance, "m: the true clearance is at most this above `clearance`")
      .def_readonly("intervals", &Certificates::intervals, "sub-intervals of r the collision certificate examined")
      .def_readonly("torque", &Certificates::torque, "torque proven within its limit for all r");

  py::class_<Timings>(m, "Timings", "Wall time of the plan, s.")
      .def_readonly("path_seconds", &Timings::path_seconds)
      .def_readonly("duration_seconds", &Timings::duration_seconds)
      .def_readonly("total_seconds", &Timings::total_seconds);
}

std::string result_repr(const Result& r) {
  std::string out = "Result(problem=" + py::repr(py::str(r.problem)).cast<std::string>() + ", status='" +
                    heptaplan::to_string(r.status) + "'";
  if (r.trajectory) out += ", duration=" + std::to_string(r.trajectory->duration());
  return out + ")";
}

void bind_result_class(py::module_& m) {
  py::class_<Result>(m, "Result",
                     "What plan() returns: the status, the certified trajectory and the record of both searches.")
      .def_readonly("problem", &Result::problem, "the problem's name")
      .def_readonly("status", &Result::status, "a Status")
      .def_property_readonly("success", &Result::success, "True when there is a certified trajectory")
      .def_readonly("options", &Result::options, "the Options as used")
      .def_readonly("trajectory", &Result::trajectory, "the Trajectory, present exactly on success (else None)")
      .def_readonly("path", &Result::path, "PathReport")
      .def_readonly("duration", &Result::duration, "DurationReport")
      .def_readonly("certificates", &Result::certificates, "Certificates")
      .def_readonly("timing", &Result::timing, "Timings")
      .def_readonly("time_limit_reached", &Result::time_limit_reached, "options.time_limit cut a search short")
      .def(
          "to_json", [](const Result& r) { return to_json(r); }, "result.json's text.")
      .def_static(
          "from_json",
          [](std::string_view text, const Problem& problem, const std::string& source) {
            check_problem(problem);
            return from_json(text, problem, source);
          },
          py::arg("text"), py::arg("problem"), py::arg("source") = "result.json",
          "A Result from result.json's text, for `problem`. Raises ResultError when it is malformed or does "
          "not fit the problem.")
      .def("__repr__", &result_repr);
}

void bind_verify(py::module_& m) {
  py::class_<Check>(m, "Check", "One check of verify(): measured <relation> limit.")
      .def_readonly("name", &Check::name)
      .def_readonly("measured", &Check::measured)
      .def_readonly("limit", &Check::limit)
      .def_property_readonly(
          "relation", [](const Check& c) { return std::string(c.relation); }, "'<=', '>=' or '>'")
      .def_readonly("passed", &Check::passed)
      .def_readonly("detail", &Check::detail)
      .def("__repr__", [](const Check& c) {
        return std::string(c.passed ? "pass " : "FAIL ") + c.name + ": " + std::to_string(c.measured) + " " +
               c.relation + " " + std::to_string(c.limit);
      });
  py::class_<Verification>(m, "Verification", "The checks of verify(); passed when all passed.")
      .def_readonly("checks", &Verification::checks)
      .def_property_readonly("passed", &Verification::passed)
      .def("__repr__", [](const Verification& v) {
        return "Verification(passed=" + std::string(v.passed() ? "True" : "False") + ", " +
               std::to_string(v.checks.size()) + " checks)";
      });
  m.def(
      "verify",
      [](const Problem& problem, const Result& result) {
        check_problem(problem);
        check_fits(problem, result);
        const Problem p = problem;
        py::gil_scoped_release release;
        return verify(p, result);
      },
      py::arg("problem"), py::arg("result"),
      "Re-checks a result against its problem on its own: dense samples, the continuous collision certificate, "
      "exact kinematic peaks, torque on a dense grid, and the result's own claims.");
}

Result plan_problem(const Problem& problem, const std::optional<Options>& options, py::handle seed) {
  const Problem p = problem;  // copies, so another thread cannot change them while C++ plans
  Options o = options.value_or(Options{});
  if (!seed.is_none()) o.seed = to_seed(seed, "plan: seed");
  check_problem(p);
  check_options(o);
  check_family(p, o);
  py::gil_scoped_release release;
  return plan(p, o);
}

}  // namespace

void bind_result(py::module_& m) {
  bind_path_piece(m);
  bind_joint_path(m);
  bind_trajectory(m);
  bind_obstruction(m);
  bind_reports(m);
  bind_result_class(m);
  bind_verify(m);
  m.def("plan", &plan_problem, py::arg("problem"), py::arg("options") = py::none(), py::arg("seed") = py::none(),
        "Plans `problem` under `options` (default Options()), with `seed` replacing options.seed when given.\n\n"
        "Deterministic for a given seed; stops within about one GA generation of options.time_limit. Releases "
        "the GIL while it plans, so plans in several threads run in parallel. Raises ValueError when the problem "
        "or the options break a rule of the scene file (the message names the field).");
}

}  // namespace heptaplan::python
