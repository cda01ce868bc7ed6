// What `heptaplan study`, its figures and report.html say about searches with and without
// generations: T and F2 on every row, no "fail" where a search simply has no escape to report,
// and each search's own unit of progress.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/report/report.hpp"
#include "heptaplan/study.hpp"
#include "report/figures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>

using namespace heptaplan;

namespace {

Scene paper_case_1() { return load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml"); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Text and a number, appended (GCC 12 warns, wrongly, on "literal" + std::to_string(n)).
std::string cat(std::string text, long n, const std::string& tail = "") {
  return text.append(std::to_string(n)).append(tail);
}

std::string fixed(const char* format, double x) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

std::vector<std::string> texts(const Figure& f) {
  std::vector<std::string> out;
  for (const Group& g : f.groups)
    for (const auto& m : g.marks)
      if (const auto* t = std::get_if<TextMark>(&m)) out.push_back(t->text);
  return out;
}

bool has_text(const Figure& f, const std::string& text) {
  const auto all = texts(f);
  return std::find(all.begin(), all.end(), text) != all.end();
}

TEST(StudyTable, TheExactSolverHasNoEscapeButEveryRowHasTAndF2) {
  const Scene s = paper_case_1();  // the default searches: structured (by starts), the exact duration
  const auto runs = run_study(s.problem, s.options, 3, 1);
  const std::string table = study_table(runs);
  const auto lines = lines_of(table);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(table.find("fail"), std::string::npos) << table;
  for (const char* header :
       {"path escape (start)", "path evolved (start)", "duration", "T s", "F2", "path evaluations", "time ms"})
    EXPECT_NE(lines[0].find(header), std::string::npos) << header;
  EXPECT_EQ(lines[0].find("duration escape"), std::string::npos);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Result& r = runs[i].result;
    ASSERT_TRUE(r.success());
    const std::string& row = lines[i + 1];
    EXPECT_NE(row.find("exact optimum"), std::string::npos) << row;
    EXPECT_NE(row.find(fixed("%.4f", r.trajectory->duration())), std::string::npos) << row;
    EXPECT_NE(row.find(fixed("%.5f", r.duration.fitness)), std::string::npos) << row;
    ASSERT_TRUE(r.path.escape_evaluations);
    EXPECT_NE(row.find(cat(" ", *r.path.escape_evaluations, cat(" of ", r.path.evaluations, " "))), std::string::npos)
        << row;
  }
  EXPECT_NE(lines.back().find("success 3/3"), std::string::npos);
  EXPECT_NE(lines.back().find(", T "), std::string::npos);
}

// The paper's method keeps its Table 2 cells: escape and evolved of both GAs, "fail" where a GA
// never escaped (seeds 1-6 of paper case 1 never do).
TEST(StudyTable, ThePapersMethodKeepsTable2) {
  Scene s = paper_case_1();
  s.options.path.optimizer = Optimizer::paper_ga;
  s.options.duration.search = DurationSearch::ga;
  const auto runs = run_study(s.problem, s.options, 2, 6);  // seeds 6 and 7
  const auto lines = lines_of(study_table(runs));
  for (const char* header :
       {"path escape (generation)", "duration escape (generation)", "duration evolved (generation)", "T s", "F2"})
    EXPECT_NE(lines[0].find(header), std::string::npos) << header;
  ASSERT_FALSE(runs[0].result.path.escape);
  std::istringstream row6(lines[1]);
  std::string seed, escape;
  row6 >> seed >> escape;
  EXPECT_EQ(seed + " " + escape, "6 fail") << lines[1];
  const Result& r = runs[1].result;
  ASSERT_TRUE(r.success() && r.duration.escape && r.duration.evolved);
  char cell[80];
  std::snprintf(cell, sizeof cell, "(%d, %.5f) T=%.4f", r.duration.evolved->generation, r.duration.evolved->fitness,
                r.duration.evolved->genes[0]);
  EXPECT_NE(lines[2].find(cell), std::string::npos) << lines[2];
}

TEST(StudyCsv, FitnessAndEvaluationsForEverySearch) {
  const Scene s = paper_case_1();
  const auto runs = run_study(s.problem, s.options, 1, 1);
  const std::string header = study_csv_header(3), row = study_csv_row(runs[0]);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  EXPECT_NE(header.find(",duration,trajectory_fitness,path_evaluations,path_escape_evaluations,path_seconds"),
            std::string::npos);
  std::ostringstream expected;
  expected.precision(10);
  expected << ',' << runs[0].result.trajectory->duration() << ',' << runs[0].result.duration.fitness << ','
           << runs[0].result.path.evaluations << ',' << *runs[0].result.path.escape_evaluations << ',';
  EXPECT_NE(row.find(expected.str()), std::string::npos) << row;
}

// A multi-start search (the unit "start", and the evaluations to its first certified path)
// reads as such in the table, both figures, report.html and result.json.
TEST(SearchUnits, AMultiStartSearchIsLabelledByItsStarts) {
  const Scene structured = paper_case_1();  // the default
  const std::string own = to_json(plan(structured.problem, structured.options));
  EXPECT_NE(own.find("\"history_unit\": \"start\""), std::string::npos);
  EXPECT_NE(own.find("\"escape_evaluations\""), std::string::npos);

  Scene s = paper_case_1();
  s.options.path.optimizer = Optimizer::sade;
  StudyRun run{1, plan(s.problem, s.options)};
  ASSERT_TRUE(run.result.success() && run.result.path.escape);
  const int escape = run.result.path.escape->generation;
  const std::string plain = to_json(run.result);
  EXPECT_EQ(plain.find("history_unit"), std::string::npos);  // the GA and pagmo results as they were
  EXPECT_EQ(plain.find("escape_evaluations"), std::string::npos);

  Result& r = run.result;
  r.path.history_unit = "start";
  r.path.escape_evaluations = 123;
  const auto lines = lines_of(study_table({run}));
  EXPECT_NE(lines[0].find("path escape (start)"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find(cat("123 of ", r.path.evaluations)), std::string::npos) << lines[1];

  const Result back = from_json(to_json(r), s.problem);
  EXPECT_EQ(back.path.history_unit, "start");
  EXPECT_EQ(back.path.escape_evaluations, 123);

  const Figure search = search_figure(back);
  EXPECT_TRUE(has_text(search, cat("escape: start ", escape)));
  EXPECT_TRUE(has_text(search, "start"));  // the x axis
  EXPECT_FALSE(has_text(search, cat("escape: generation ", escape)));
  const Figure study = study_figure({run});
  EXPECT_TRUE(has_text(study, "Path search: escape start"));
  EXPECT_TRUE(has_text(study, "escape start"));

  const std::string page = report_html(s.problem, back);
  EXPECT_NE(page.find(cat("start ", escape)), std::string::npos);
  EXPECT_NE(page.find(cat("123 to the first certified path, ", r.path.evaluations, " in all")), std::string::npos);
}

TEST(SearchUnits, ResultJsonRefusesAnEmptyUnit) {
  const Scene s = paper_case_1();
  nlohmann::json j = nlohmann::json::parse(to_json(plan(s.problem, s.options)));
  j["path"]["history_unit"] = "";
  EXPECT_THROW(from_json(j.dump(), s.problem), ResultError);
  j["path"]["history_unit"] = "start";
  j["path"]["escape_evaluations"] = -1;
  EXPECT_THROW(from_json(j.dump(), s.problem), ResultError);
}

}  // namespace
