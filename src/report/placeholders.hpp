// {{name}} placeholders of a page template, each replaced by its text (private to the report).
#pragma once

#include "io/text_sink.hpp"

#include <map>
#include <string>
#include <string_view>

namespace heptaplan::report {

using Placeholders = std::map<std::string_view, std::string_view>;  // name (no braces) -> text

// The template with every {{name}} replaced by its text, which is not searched again, handed to
// `out` in pieces (views into `page` and the texts). A placeholder without a text, a text
// without its placeholder, or an unclosed {{ is a programming error: std::logic_error, before
// anything reaches `out`.
void fill_placeholders(std::string_view page, const Placeholders& texts, const TextSink& out);
std::string fill_placeholders(std::string_view page, const Placeholders& texts);

}  // namespace heptaplan::report
