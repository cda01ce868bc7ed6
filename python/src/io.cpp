// Files: scenes (load_scene, parse_scene), result.json, trajectory.csv, and the rows and
// table of a study, each as heptaplan's io writes them.
#include "bindings.hpp"

#include <heptaplan/io/result.hpp>
#include <heptaplan/io/scene.hpp>
#include <heptaplan/study.hpp>

#include <cerrno>
#include <filesystem>
#include <system_error>

namespace heptaplan::python {
namespace {

namespace fs = std::filesystem;

// A missing file is FileNotFoundError, as open() raises it; everything else the loader says.
Scene load(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    py::object error = py::module_::import("builtins")
                           .attr("FileNotFoundError")(
                               ENOENT, file.string() + ": cannot read: No such file or directory", file.string());
    PyErr_SetObject(PyExc_FileNotFoundError, error.ptr());
    throw py::error_already_set();
  }
  return load_scene(file);
}

void bind_scene(py::module_& m) {
  PlainData<Scene> scene(m, "Scene", "A scene file read: its Problem and the Options of its planner: section.");
  scene.nested("problem", &Scene::problem, "the Problem").nested("options", &Scene::options, "the Options").finish();
  m.def("load_scene", &load, py::arg("path"),
        "Reads and validates a scene file (YAML or JSON). Raises SceneError (a ValueError) whose message is the "
        "CLI's \"FILE:LINE: KEY: problem\", or FileNotFoundError.");
  m.def(
      "parse_scene", [](std::string_view text, const std::string& source) { return parse_scene(text, source); },
      py::arg("text"), py::arg("source") = "<string>",
      "A Scene from the text of a scene file (YAML, or JSON: json.dumps of a dict works); `source` names it in "
      "messages and gives the default problem name. Raises SceneError.");
}

void bind_result_files(py::module_& m) {
  m.def(
      "to_json", [](const Result& r) { return to_json(r); }, py::arg("result"),
      "result.json's text (= Result.to_json).");
  m.def(
      "from_json",
      [](std::string_view text, const Problem& problem, const std::string& source) {
        check_problem(problem);
        return from_json(text, problem, source);
      },
      py::arg("text"), py::arg("problem"), py::arg("source") = "result.json", "= Result.from_json.");
  m.def(
      "read_result",
      [](const fs::path& file, const Problem& problem) {
        check_problem(problem);
        return read_result(file, problem);
      },
      py::arg("path"), py::arg("problem"), "A Result from a result.json file, for `problem`. Raises ResultError.");
  m.def(
      "trajectory_csv",
      [](const Trajectory& trajectory, int rows) {
        if (rows < 2) throw py::value_error("trajectory_csv: rows must be >= 2, got " + std::to_string(rows));
        return trajectory_csv(trajectory, rows);
      },
      py::arg("trajectory"), py::arg("rows") = 1001, "trajectory.csv's text: rows evenly spaced in time from 0 to T.");
  m.def(
      "write_outputs",
      [](const fs::path& folder, const Result& result) {
        py::gil_scoped_release release;
        write_outputs(folder, result);
      },
      py::arg("folder"), py::arg("result"),
      "result.json and (on success) trajectory.csv into folder (created if missing), each written whole or not at "
      "all.");
  m.def("settings_text", &settings_text, py::arg("options"),
        "The settings of options as result.json writes them: (key, value text) pairs in key order.");
}

void bind_study_rows(py::module_& m) {
  m.def("study_csv_header", &study_csv_header, py::arg("dof"), "study.csv's header line for a dof-link arm.");
  m.def(
      "study_csv_row",
      [](std::uint64_t seed, const Result& result) {
        return study_csv_row({seed, result});
      },
      py::arg("seed"), py::arg("result"), "study.csv's line of one run.");
  m.def(
      "study_table",
      [](const std::vector<std::pair<std::uint64_t, Result>>& runs) { return study_table(study_runs(runs)); },
      py::arg("runs"), "heptaplan study's terminal table of (seed, Result) pairs: a row per run, then the medians.");
}

}  // namespace

std::vector<StudyRun> study_runs(const std::vector<std::pair<std::uint64_t, Result>>& runs) {
  std::vector<StudyRun> out;
  for (const auto& [seed, result] : runs) out.push_back({seed, result});
  return out;
}

void bind_io(py::module_& m) {
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError).attr("__doc__") =
      "A scene that cannot be used; str() is the CLI's \"FILE:LINE: KEY: problem\".";
  py::register_exception<ResultError>(m, "ResultError", PyExc_ValueError).attr("__doc__") =
      "A result.json that cannot be used (malformed, or of another problem); str() is \"FILE: KEY: problem\".";
  bind_scene(m);
  bind_result_files(m);
  bind_study_rows(m);
}

}  // namespace heptaplan::python
