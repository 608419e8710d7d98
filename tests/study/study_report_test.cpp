// Tests study_report/ on results made here (no runs): study.html and study.pdf are written, the PDF
// has the sections and the page count the layout gives, the HTML's design table has every point,
// a failed point shows as failed, the main-effect figure shows the hand-computed effects, and a
// certification matrix's envelope says which points fail and on what.
#include "study_report/study_report.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "report/pdf_writer.h"
#include "sim/study/certification_matrix.h"
#include "sim/study/design.h"
#include "tests/app/cli_runner.h"

namespace study_report {
namespace {

namespace fs = std::filesystem;
using namespace sim::study;

// pdftotext of the whole file (layout mode keeps a table's row on one line).
std::string pdf_text(const fs::path& pdf) {
  std::string text;
  FILE* p = ::popen(("pdftotext -layout '" + pdf.string() + "' -").c_str(), "r");
  char buffer[4096];
  for (size_t n; p && (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) text.append(buffer, n);
  if (p) ::pclose(p);
  return text;
}

// A 2 × 3 full factorial whose response y is 1 … 6 in point order (point 4 failed: no value).
StudySpec factorial_spec() {
  StudySpec s;
  s.file = "study.yaml", s.base = "deck.yaml", s.title = "A known response";
  Factor a, b;
  a.name = "A", a.key = "seat.materials.0.E", a.levels = {"190 GPa", "210 GPa"};
  b.name = "B", b.key = "seat.sections.0.Iz", b.levels = {"1", "2", "3"};
  s.factors = {a, b};
  Response y;
  y.name = "y", y.unit = "mm";
  s.responses = {y};
  return s;
}

std::vector<PointOutcome> outcomes_of(const std::vector<double>& y, size_t failed) {
  std::vector<PointOutcome> out;
  for (size_t i = 0; i < y.size(); ++i) {
    PointOutcome o;
    if (i == failed) o.exit_code = 1, o.message = "error: the seat solve did not converge";
    else o.responses.values = {y[i]}, o.responses.units = {"m"}, o.verdict.verdict = "pass";
    out.push_back(o);
  }
  return out;
}

TEST(StudyReport, WritesHtmlAndPdfWithEverySectionAndPoint) {
  const StudySpec s = factorial_spec();
  const std::vector<Point> points = design_points(s);
  ASSERT_EQ(points.size(), 6u);
  const std::vector<PointOutcome> outcomes = outcomes_of({1, 2, 3, 4, 5, 6}, 4);
  const StudyResults res{s, points, outcomes};
  const fs::path dir = cli_test::fresh_dir("study-report");
  write_study_report(res, dir);
  ASSERT_TRUE(fs::exists(dir / "study.html"));
  ASSERT_TRUE(fs::exists(dir / "study.pdf"));
  ASSERT_TRUE(fs::exists(dir / "study_assets/report.css"));
  EXPECT_TRUE(fs::exists(dir / "study_assets/effects_r0.svg"));

  const std::string pdf = pdf_text(dir / "study.pdf");
  const int pages = report::pdf_page_count(study_document(res));
  EXPECT_NE(pdf.find("Page " + std::to_string(pages) + " of " + std::to_string(pages)), std::string::npos);
  for (const char* section : {"1 Study", "2 Design table", "3 Statistics", "4 Responses against factors",
                              "5 Main effects and sensitivities", "6 Quadratic response surfaces"})
    EXPECT_NE(pdf.find(section), std::string::npos) << section;
  // The unit the study gives wins over the channel's.
  EXPECT_NE(pdf.find("y [mm]"), std::string::npos);
  // Five points that finished are fewer than a quadratic in two factors has terms (six).
  EXPECT_NE(pdf.find("Too few points, or a factor that does not vary, for a quadratic surface."), std::string::npos);
  EXPECT_NE(pdf.find("Point 4 failed (exit 1): error: the seat solve did not converge"), std::string::npos);

  const std::string html = cli_test::read_text(dir / "study.html");
  const std::string table = html.substr(html.find("Every point of the design"));
  const std::regex row(R"(<tr class="[^"]*"><td class="[^"]*">(\d+)</td>)");
  std::vector<std::string> indices;
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator() && indices.size() < 6; ++it)
    indices.push_back((*it)[1]);
  EXPECT_EQ(indices, (std::vector<std::string>{"0", "1", "2", "3", "4", "5"}));
  EXPECT_NE(html.find(R"(<tr class="fail-row"><td class="">4</td><td class="">210 GPa</td><td class="">2</td><td class="fail">failed</td>)"),
            std::string::npos);
  EXPECT_NE(html.find("INCOMPLETE"), std::string::npos);
}

TEST(StudyReport, MainEffectBarsAreTheHandComputedEffects) {
  // Without point 4 (y = 5): grand mean (1+2+3+4+6)/5 = 3.2; A = 190 GPa: 2 → −1.2; A = 210 GPa:
  // (4+6)/2 = 5 → 1.8; B = 1: 2.5 → −0.7; B = 2: 2 → −1.2 (only point 1); B = 3: 4.5 → 1.3.
  const StudySpec s = factorial_spec();
  const std::vector<Point> points = design_points(s);
  const std::vector<PointOutcome> outcomes = outcomes_of({1, 2, 3, 4, 5, 6}, 4);
  const report::Document d = study_document({s, points, outcomes});
  const report::BarSpec* effects = nullptr;
  for (const auto& section : d.sections)
    for (const auto& block : section.blocks)
      if (const auto* f = std::get_if<report::Figure>(&block); f && f->id == "effects_r0") effects = &std::get<report::BarSpec>(f->body);
  ASSERT_NE(effects, nullptr);
  EXPECT_EQ(effects->labels, (std::vector<std::string>{"A = 190 GPa", "A = 210 GPa", "B = 1", "B = 2", "B = 3"}));
  const std::vector<double> expected{-1.2, 1.8, -0.7, -1.2, 1.3};
  ASSERT_EQ(effects->values.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(effects->values[k], expected[k], 1e-12) << effects->labels[k];
}

TEST(StudyReport, TheEnvelopeOfAMatrixSaysWhichPointsFailAndOnWhat) {
  StudySpec s;
  s.file = "matrix.yaml", s.base = "deck.yaml";
  s.design.type = DesignType::CertificationMatrix, s.design.rule = "25.562";
  s.design.floor_warp = {"seat.supports", "[level]", "[left]", "[right]"};
  s.design.rule_factors = 3;
  s.factors = rule_factors(s.design);
  Factor place;
  place.name = "place", place.key = "occupants.0.place", place.levels = {"1", "2"};
  s.factors.push_back(place);
  Response r;
  r.name = "lumbar";
  s.responses = {r};
  const std::vector<Point> points = design_points(s);
  ASSERT_EQ(points.size(), 10u);
  std::vector<PointOutcome> outcomes = outcomes_of(std::vector<double>(10, 5000.0), 3);
  outcomes[7].verdict = {"fail", {"25.562(c)(7) lumbar"}};
  const fs::path dir = cli_test::fresh_dir("study-report-matrix");
  write_study_report({s, points, outcomes}, dir);
  const std::string pdf = pdf_text(dir / "study.pdf");
  EXPECT_NE(pdf.find("Certification envelope (25.562)"), std::string::npos);
  EXPECT_NE(pdf.find("FAIL: 8 of the 10 points pass every requirement; of the others, point 3"), std::string::npos);
  const std::string html = cli_test::read_text(dir / "study.html");
  EXPECT_NE(html.find("point 3 (Test 2, floor left, yaw left) the run failed"), std::string::npos);
  EXPECT_NE(html.find("point 7 (Test 2, floor right, yaw left) fails 25.562(c)(7) lumbar"), std::string::npos);
  EXPECT_NE(html.find("FAIL: 25.562(c)(7) lumbar"), std::string::npos);
}

}  // namespace
}  // namespace study_report
