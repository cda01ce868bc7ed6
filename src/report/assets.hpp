// The report page's files, src/report/assets/*, embedded at build time (cmake/embed_assets.cmake).
#pragma once

#include <string_view>

namespace heptaplan::report::assets {

// The page, with {{name}} placeholders for fill_placeholders. A placeholder for a block (the
// verdict, the tables, a section) stands at a line's start and the block ends in a newline.
extern const std::string_view report_html;
extern const std::string_view report_css;  // the page's style, inlined: the page fetches nothing
extern const std::string_view report_js;   // the page's script: the animation and its controls

}  // namespace heptaplan::report::assets
