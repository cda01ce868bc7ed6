#include "report/placeholders.hpp"

#include <set>
#include <stdexcept>
#include <vector>

namespace heptaplan::report {
namespace {

std::logic_error template_error(const std::string& what) { return std::logic_error("report template: " + what); }

// The filled page as pieces in order, checked whole before any is used.
std::vector<std::string_view> filled_pieces(std::string_view page, const Placeholders& texts) {
  std::vector<std::string_view> pieces;
  std::set<std::string_view> filled;
  std::size_t from = 0;
  for (std::size_t open; (open = page.find("{{", from)) != std::string_view::npos;) {
    const std::size_t close = page.find("}}", open + 2);
    if (close == std::string_view::npos) throw template_error("unclosed " + std::string(page.substr(open, 24)));
    const std::string_view name = page.substr(open + 2, close - open - 2);
    const auto text = texts.find(name);
    if (text == texts.end()) throw template_error("{{" + std::string(name) + "}} has no text");
    pieces.push_back(page.substr(from, open - from));
    pieces.push_back(text->second);
    filled.insert(name);
    from = close + 2;
  }
  for (const auto& [name, text] : texts)
    if (!filled.count(name)) throw template_error("{{" + std::string(name) + "}} is not in the template");
  pieces.push_back(page.substr(from));
  return pieces;
}

}  // namespace

void fill_placeholders(std::string_view page, const Placeholders& texts, const TextSink& out) {
  for (std::string_view piece : filled_pieces(page, texts))
    if (!piece.empty()) out(piece);
}

std::string fill_placeholders(std::string_view page, const Placeholders& texts) {
  const std::vector<std::string_view> pieces = filled_pieces(page, texts);
  std::size_t size = 0;
  for (std::string_view piece : pieces) size += piece.size();
  std::string out;
  out.reserve(size);
  for (std::string_view piece : pieces) out.append(piece);
  return out;
}

}  // namespace heptaplan::report
