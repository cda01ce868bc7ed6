// Writing the figures and the page of a result, all drawn before any file is written.
#include "heptaplan/report/report.hpp"

#include "io/atomic_file.hpp"
#include "report/figures.hpp"
#include "report/report_detail.hpp"

#include <stdexcept>
#include <system_error>

namespace heptaplan {

namespace detail {

void check_fits(const Problem& problem, const Result& result) {
  const auto rows = result.path.path ? result.path.path->dof() : problem.robot.dof();
  if (rows != problem.robot.dof())
    throw std::invalid_argument("the result's path has " + std::to_string(rows) + " joints but the problem's arm has " +
                                std::to_string(problem.robot.dof()));
}

}  // namespace detail

std::string study_svg(const std::vector<StudyRun>& runs) { return to_svg(study_figure(runs)); }

std::vector<std::filesystem::path> write_report(const std::filesystem::path& folder, const Problem& s, const Result& r,
                                                bool png) {
  detail::check_fits(s, r);
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  const Figure motion = motion_figure(s, r), search = search_figure(r);
  const bool trajectory = r.trajectory.has_value();
  files.emplace_back("motion.svg", to_svg(motion));
  std::optional<Figure> joints;
  if (trajectory) {
    joints = joints_figure(s, r);
    files.emplace_back("joints.svg", to_svg(*joints));
  }
  files.emplace_back("search.svg", to_svg(search));
  files.emplace_back("report.html", detail::report_page(s, r, files.front().second, trajectory ? files[1].second : "",
                                                        files[trajectory ? 2 : 1].second));
  if (png) {
    files.emplace_back("motion.png", to_png(motion));
    if (joints) files.emplace_back("joints.png", to_png(*joints));
    files.emplace_back("search.png", to_png(search));
  }
  std::filesystem::create_directories(folder);
  std::vector<std::filesystem::path> written;
  for (const auto& [name, content] : files) {
    write_atomically(folder / name, content, /*sync=*/false);  // redrawn from result.json at will
    written.push_back(folder / name);
  }
  if (!trajectory) {  // figures of an earlier run would mislead
    std::error_code ignored;
    for (const char* stale : {"joints.svg", "joints.png"}) std::filesystem::remove(folder / stale, ignored);
  }
  return written;
}

}  // namespace heptaplan
