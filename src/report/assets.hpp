// The report page's files, src/report/assets/*, embedded at build time (cmake/embed_assets.cmake).
#pragma once

#include <string_view>

namespace heptaplan::report::assets {

extern const std::string_view report_css;  // the page's style, inlined: the page fetches nothing
extern const std::string_view report_js;   // the page's script: the animation and its controls

}  // namespace heptaplan::report::assets
