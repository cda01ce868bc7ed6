// The page around figures already drawn (private: write_report draws each figure once).
#pragma once

#include "heptaplan/report/report.hpp"

namespace heptaplan::detail {

std::string report_page(const Problem& scene, const Result& result, const std::string& motion_svg,
                        const std::string& joints_svg, const std::string& search_svg);

}  // namespace heptaplan::detail
