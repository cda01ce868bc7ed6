#include "report/placeholders.hpp"

#include <set>
#include <stdexcept>

namespace heptaplan::report {
namespace {

std::logic_error template_error(const std::string& what) { return std::logic_error("report template: " + what); }

}  // namespace

std::string fill_placeholders(std::string_view page, const Placeholders& texts) {
  std::string out;
  std::size_t size = page.size();  // when each appears once: the page is ~130 kB, fresh memory costs page faults
  for (const auto& [name, text] : texts) size += text.size();
  out.reserve(size);
  std::set<std::string_view> filled;
  std::size_t from = 0;
  for (std::size_t open; (open = page.find("{{", from)) != std::string_view::npos;) {
    const std::size_t close = page.find("}}", open + 2);
    if (close == std::string_view::npos) throw template_error("unclosed " + std::string(page.substr(open, 24)));
    const std::string_view name = page.substr(open + 2, close - open - 2);
    const auto text = texts.find(name);
    if (text == texts.end()) throw template_error("{{" + std::string(name) + "}} has no text");
    out.append(page.substr(from, open - from)).append(text->second);
    filled.insert(name);
    from = close + 2;
  }
  for (const auto& [name, text] : texts)
    if (!filled.count(name)) throw template_error("{{" + std::string(name) + "}} is not in the template");
  return out.append(page.substr(from));
}

}  // namespace heptaplan::report
