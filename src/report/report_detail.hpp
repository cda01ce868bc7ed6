// The page around figures already drawn (private: write_report draws each figure once).
#pragma once

#include "heptaplan/report/report.hpp"
#include "io/text_sink.hpp"

namespace heptaplan::detail {

// A result drawn over another arm would mislead: throws std::invalid_argument, before anything
// is drawn, when the result's path has another number of joints than the problem's arm.
void check_fits(const Problem& problem, const Result& result);

// report.html around the figures' SVG text (joints_svg empty without a trajectory), handed to
// `out` in pieces.
void report_page(const Problem& scene, const Result& result, std::string_view motion_svg, std::string_view joints_svg,
                 std::string_view search_svg, const TextSink& out);

}  // namespace heptaplan::detail
