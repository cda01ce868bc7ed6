// The page around figures already drawn (private: write_report draws each figure once).
#pragma once

#include "heptaplan/report/report.hpp"

namespace heptaplan::detail {

// A result drawn over another arm would mislead: throws std::invalid_argument, before anything
// is drawn, when the result's path has another number of joints than the problem's arm.
void check_fits(const Problem& problem, const Result& result);

std::string report_page(const Problem& scene, const Result& result, const std::string& motion_svg,
                        const std::string& joints_svg, const std::string& search_svg);

}  // namespace heptaplan::detail
