// {{name}} placeholders of a page template, each replaced by its text (private to the report).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace heptaplan::report {

using Placeholders = std::map<std::string_view, std::string_view>;  // name (no braces) -> text

// The template with every {{name}} replaced by its text, which is not searched again. A
// placeholder without a text, a text without its placeholder, or an unclosed {{ is a
// programming error: std::logic_error.
std::string fill_placeholders(std::string_view page, const Placeholders& texts);

}  // namespace heptaplan::report
