// The figures and the page of a plan, and study.svg, as heptaplan's report draws them.
#include "bindings.hpp"

#include <heptaplan/report/report.hpp>

namespace heptaplan::python {

void bind_report(py::module_& m) {
  m.def(
      "write_report",
      [](const std::filesystem::path& folder, const Problem& problem, const Result& result, bool png) {
        check_problem(problem);
        check_fits(problem, result);
        const Problem p = problem;
        py::gil_scoped_release release;
        return write_report(folder, p, result, png);
      },
      py::arg("folder"), py::arg("problem"), py::arg("result"), py::arg("png") = false,
      "motion.svg, joints.svg (with a trajectory), search.svg and report.html into folder, each written "
      "atomically (and their PNGs when png); returns the paths written.");
  m.def(
      "report_html",
      [](const Problem& problem, const Result& result) {
        check_problem(problem);
        check_fits(problem, result);
        return report_html(problem, result);
      },
      py::arg("problem"), py::arg("result"), "report.html's text: one self-contained page.");
  m.def(
      "study_svg",
      [](const std::vector<std::pair<std::uint64_t, Result>>& runs) { return study_svg(study_runs(runs)); },
      py::arg("runs"), "study.svg's text for (seed, Result) pairs.");
}

}  // namespace heptaplan::python
