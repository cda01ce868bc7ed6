// The report page's template and assets: placeholders filled by name, a mismatch caught, the
// embedded files equal to those in src/report/assets, and those files kept clean.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"

#include "report/assets.hpp"
#include "report/placeholders.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

using namespace heptaplan;
namespace fs = std::filesystem;

namespace {

const fs::path kAssets = fs::path(HEPTAPLAN_SOURCE_DIR) / "src/report/assets";

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string message_of(std::string_view page, const report::Placeholders& texts) {
  try {
    report::fill_placeholders(page, texts);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(FillPlaceholders, ReplacesEachByItsText) {
  EXPECT_EQ(report::fill_placeholders("<h1>{{name}}</h1><p>{{n}} of {{name}}</p>\n", {{"name", "A"}, {"n", "2"}}),
            "<h1>A</h1><p>2 of A</p>\n");
  EXPECT_EQ(report::fill_placeholders("no placeholder", {}), "no placeholder");
  EXPECT_EQ(report::fill_placeholders("{{empty}}", {{"empty", ""}}), "");
}

TEST(FillPlaceholders, ASinkGetsThePageInPiecesOrNothing) {
  std::string page;
  const report::Placeholders texts{{"name", "A"}, {"n", "2"}};
  const auto into_page = [&page](std::string_view piece) {
    EXPECT_FALSE(piece.empty());
    page.append(piece);
  };
  report::fill_placeholders("<h1>{{name}}</h1><p>{{n}} of {{name}}</p>\n", texts, into_page);
  EXPECT_EQ(page, report::fill_placeholders("<h1>{{name}}</h1><p>{{n}} of {{name}}</p>\n", texts));
  // A mismatch found at the end of the template reaches the sink before anything else does.
  page.clear();
  EXPECT_THROW(report::fill_placeholders("<h1>{{name}}</h1><p>{{title</p>", texts, into_page), std::logic_error);
  EXPECT_EQ(page, "");
}

TEST(FillPlaceholders, DoesNotSearchTheTextsAgain) {
  // A scene named "{{style}}" is shown as that name, not as the style sheet.
  EXPECT_EQ(report::fill_placeholders("<h1>{{name}}</h1>", {{"name", "{{style}}"}}), "<h1>{{style}}</h1>");
}

TEST(FillPlaceholders, AMismatchIsAProgrammingError) {
  EXPECT_EQ(message_of("{{title}} {{verdict}}", {{"title", "t"}}), "report template: {{verdict}} has no text");
  EXPECT_EQ(message_of("{{title}}", {{"title", "t"}, {"verdcit", "v"}}),
            "report template: {{verdcit}} is not in the template");
  EXPECT_EQ(message_of("<p>{{title</p>", {{"title", "t"}}), "report template: unclosed {{title</p>");
}

TEST(ReportAssets, EmbeddedByteForByte) {
  EXPECT_EQ(report::assets::report_html, read(kAssets / "report.html"));
  EXPECT_EQ(report::assets::report_css, read(kAssets / "report.css"));
  EXPECT_EQ(report::assets::report_js, read(kAssets / "report.js"));
}

TEST(ReportAssets, LinesEndCleanly) {
  for (const char* name : {"report.html", "report.css", "report.js"}) {
    const std::string text = read(kAssets / name);
    ASSERT_FALSE(text.empty()) << name;
    EXPECT_EQ(text.back(), '\n') << name << ": no newline at the end";
    std::istringstream lines(text);
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      EXPECT_EQ(line.find_first_of("\t\r"), std::string::npos) << name << ":" << number << ": a tab or CR";
      EXPECT_TRUE(line.empty() || line.back() != ' ') << name << ":" << number << ": trailing white space";
    }
  }
}

TEST(ReportPage, FillsEveryPlaceholderOfTheTemplate) {
  // report_page fills the template through fill_placeholders, so a name the template and the
  // code do not share throws here; with and without a trajectory.
  const Scene scene = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/free_space.yaml");
  const Result found = plan(scene.problem, scene.options);
  Result none = found;  // as a blocked scene leaves it
  none.status = Status::no_collision_free_path, none.trajectory.reset(), none.path.path.reset();
  for (const Result& r : {found, none}) {
    std::string page;
    ASSERT_NO_THROW(page = report_html(scene.problem, r)) << to_string(r.status);
    EXPECT_EQ(page.find("{{"), std::string::npos) << to_string(r.status);
    EXPECT_NE(page.find(std::string(report::assets::report_css)), std::string::npos);
    EXPECT_NE(page.find(std::string(report::assets::report_js)), std::string::npos);
  }
}
