// Writing the figures and the page of a result: the figures drawn before any file is written,
// and no file renamed into place before all are written.
#include "heptaplan/report/report.hpp"

#include "io/atomic_file.hpp"
#include "report/figures.hpp"
#include "report/report_detail.hpp"

#include <deque>
#include <optional>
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
  const Figure motion = motion_figure(s, r), search = search_figure(r);
  std::optional<Figure> joints;
  if (r.trajectory) joints = joints_figure(s, r);
  const std::string motion_svg = to_svg(motion), joints_svg = joints ? to_svg(*joints) : "",
                    search_svg = to_svg(search);
  std::vector<std::pair<const char*, std::string>> pngs;
  if (png) {
    pngs.emplace_back("motion.png", to_png(motion));
    if (joints) pngs.emplace_back("joints.png", to_png(*joints));
    pngs.emplace_back("search.png", to_png(search));
  }

  // Everything but the page is drawn before the folder is touched. Every file is written whole
  // to its temporary before any is renamed; the page goes out as it is filled, never held whole.
  std::filesystem::create_directories(folder);
  std::deque<AtomicFile> files;
  const auto open = [&](const char* name) -> AtomicFile& { return files.emplace_back(folder / name); };
  open("motion.svg").write(motion_svg);
  if (joints) open("joints.svg").write(joints_svg);
  open("search.svg").write(search_svg);
  detail::report_page(s, r, motion_svg, joints_svg, search_svg, open("report.html").sink());
  for (const auto& [name, content] : pngs) open(name).write(content);
  for (AtomicFile& file : files) file.finish(/*sync=*/false);  // redrawn from result.json at will
  std::vector<std::filesystem::path> written;
  for (AtomicFile& file : files) file.commit(), written.push_back(file.file());
  if (!joints) {  // figures of an earlier run would mislead
    std::error_code ignored;
    for (const char* stale : {"joints.svg", "joints.png"}) std::filesystem::remove(folder / stale, ignored);
  }
  return written;
}

}  // namespace heptaplan
