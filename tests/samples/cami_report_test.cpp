// The report of real runs (issue #6): `seatsim run samples/cami-a83-085/deck.yaml` with frames and
// report, checked the way tests/report/report_output_test.cpp checks the synthetic recording: the
// PDF has its sections, every page is A4 with nothing outside the text block, every plot has axis
// labels, the HTML parses, references only files that exist and renders in headless Chromium (when
// installed) to a non-blank page, and a second run gives the same bytes. Then a standard-pulse deck
// (samples/far25-562-test2): its report draws the 14 CFR 25.562 minimum pulse, also when rebuilt
// by `seatsim report OUT` from the recording alone.
// Needs poppler-utils (pdftotext, pdfinfo, pdftoppm) and libxml2-utils (xmllint), which
// scripts/install-deps.sh installs; Chromium is optional.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "fe_run_util.h"
#include "page_image.h"
#include "report/pdf_writer.h"
#include "report/test_files.h"

namespace fe_samples {
namespace {

namespace fs = std::filesystem;
using report_samples::GrayImage;
using report_test::count;
using report_test::read_file;

struct ReportRun {
  fs::path dir;
  CommandResult result;
  std::string html, pdf_text;
};

ReportRun run_deck(const std::string& sample, const fs::path& dir, const std::string& flags) {
  ReportRun r;
  r.dir = dir;
  fs::remove_all(dir);
  r.result = run_seatsim("--quiet run " + quoted(sample_deck(sample)) + " -o " + quoted(dir.string()) + " " + flags);
  r.html = read_file(dir / "report.html");
  r.pdf_text = report_test::run("pdftotext -enc UTF-8 " + quoted((dir / "report.pdf").string()) + " - 2>/dev/null");
  return r;
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("seatsim_cami_report_" + std::to_string(getpid())) / name;
}

class CamiReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = new ReportRun(run_deck("cami-a83-085", scratch("first"), "")); }
  static void TearDownTestSuite() {
    if (!std::getenv("SEATSIM_KEEP_TEST_OUTPUT")) fs::remove_all(run_->dir.parent_path());
    delete run_;
  }
  void SetUp() override {
    ASSERT_EQ(run_->result.exit_code, 0) << run_->result.output;
    ASSERT_TRUE(fs::exists(run_->dir / "report.pdf"));
  }
  static ReportRun* run_;
};
ReportRun* CamiReport::run_ = nullptr;

TEST_F(CamiReport, PdfHasTheExpectedSections) {
  const std::string& t = run_->pdf_text;
  for (const char* s : {"Summary", "Run manifest", "Crash pulse", "Frames", "Injury and load criteria", "Time histories",
                        "Seat results", "Deck hash (SHA-256)", "Energy balance error", "Occupant aisle", "Occupant center",
                        "Occupant window", "Sled acceleration (sled.accel.x)", "Time [ms]", "Acceleration [g]",
                        "Requirements of 14 CFR 25.562(c), then the seat's model checks",
                        "Margins of safety per beam element, worst first",
                        "Attachment loads (seat axes)", "NOT ASSESSED", "WARNING: element 19 (2024-T3 Al, declared elastic)",
                        "Impact prediction: first contacts",
                        "head_legs_center", "Page 1 of"})
    EXPECT_NE(t.find(s), std::string::npos) << s;
  // Frames were rendered (OSMesa is a build dependency): no "skipped" note, one sheet per view.
  EXPECT_EQ(t.find("Frames skipped"), std::string::npos);
  for (const char* view : {"left", "right", "front", "oblique"})
    EXPECT_NE(run_->html.find("report_assets/frame_" + std::string(view) + "_"), std::string::npos) << view;
  // A tabulated pulse has no minimum pulse behind it.
  EXPECT_EQ(t.find("minimum:"), std::string::npos);
}

TEST_F(CamiReport, EveryPageIsA4AndNumbered) {
  const std::string info = report_test::run("pdfinfo -f 1 -l 999 " + quoted((run_->dir / "report.pdf").string()));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(info, m, std::regex(R"(Pages:\s+(\d+))")));
  const int pages = std::stoi(m[1]);
  EXPECT_GE(pages, 10);
  const std::regex size_re(R"(Page\s+\d+ size:\s+([\d.]+) x ([\d.]+) pts)");
  int sized = 0;
  for (auto it = std::sregex_iterator(info.begin(), info.end(), size_re); it != std::sregex_iterator(); ++it) {
    ++sized;
    EXPECT_NEAR(std::stod((*it)[1]), report::kPageWidth, 0.01);
    EXPECT_NEAR(std::stod((*it)[2]), report::kPageHeight, 0.01);
  }
  EXPECT_EQ(sized, pages);
  EXPECT_NE(run_->pdf_text.find("Page " + std::to_string(pages) + " of " + std::to_string(pages)), std::string::npos);
}

// Every word lies inside the text block, header and footer included (pdftotext -bbox: boxes in pt).
TEST_F(CamiReport, PdfTextStaysInsideTheMargins) {
  const std::string boxes = report_test::run("pdftotext -bbox " + quoted((run_->dir / "report.pdf").string()) + " - 2>/dev/null");
  const std::regex word_re(R"re(<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)<)re");
  int words = 0;
  for (auto it = std::sregex_iterator(boxes.begin(), boxes.end(), word_re); it != std::sregex_iterator(); ++it) {
    ++words;
    // 1 pt slack: glyph boxes overhang their advance slightly.
    EXPECT_GE(std::stod((*it)[1]), report::kMarginX - 1.0) << (*it)[5];
    EXPECT_LE(std::stod((*it)[3]), report::kPageWidth - report::kMarginX + 1.0) << (*it)[5];
    EXPECT_GE(std::stod((*it)[2]), 20.0) << (*it)[5];
    EXPECT_LE(std::stod((*it)[4]), report::kPageHeight - 15.0) << (*it)[5];
  }
  EXPECT_GT(words, 1000);
}

// Rendered pages are white outside the text block (no line, image or fill is cut off there) and
// none is blank inside it.
TEST_F(CamiReport, PdfDrawsNothingOutsideTheTextBlock) {
  const fs::path dir = run_->dir / "pages";
  fs::create_directories(dir);
  int status = -1;
  const double dpi = 36.0;
  report_test::run("pdftoppm -gray -r 36 " + quoted((run_->dir / "report.pdf").string()) + " " + quoted((dir / "p").string()), &status);
  ASSERT_EQ(status, 0);
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const GrayImage img = report_samples::read_pgm(e.path());
    ASSERT_FALSE(img.pixels.empty()) << e.path();
    const double px_per_pt = dpi / 72.0;
    // The band 40 pt wide at the left and right, 20 pt at top and bottom must be white.
    const int xl = static_cast<int>((report::kMarginX - 10.0) * px_per_pt);
    const int xr = static_cast<int>((report::kPageWidth - report::kMarginX + 10.0) * px_per_pt);
    const int yt = static_cast<int>(20.0 * px_per_pt), yb = static_cast<int>((report::kPageHeight - 20.0) * px_per_pt);
    int outside = 0, inside = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const bool in_block = x >= xl && x <= xr && y >= yt && y <= yb;
        if (img.at(x, y) != 255) ++(in_block ? inside : outside);
      }
    EXPECT_EQ(outside, 0) << e.path();
    EXPECT_GT(inside, 500) << "blank page " << e.path();  // a header and footer alone darken more
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST_F(CamiReport, EveryPlotHasAxisLabels) {
  int plots = 0;
  for (const auto& e : fs::directory_iterator(run_->dir / "report_assets")) {
    if (e.path().extension() != ".svg") continue;
    ++plots;
    const std::string svg = read_file(e.path());
    const bool x_label = svg.find(">Time [ms]</text>") != std::string::npos ||
                         std::regex_search(svg, std::regex(R"re(>x \(forward\) \[[a-z]+\]</text>)re"));
    EXPECT_TRUE(x_label) << e.path();
    const std::regex y_re(R"re(transform="rotate\(-90[^"]*">[A-Z][^<]*\[[^<\]]+\]</text>)re");
    EXPECT_TRUE(std::regex_search(svg, y_re)) << "no y-axis label with a unit in " << e.path();
    EXPECT_GE(count(svg, "<text "), 8u) << e.path();  // title, tick labels, axis labels, legend
    EXPECT_GE(count(svg, "<path ") + count(svg, "<polyline "), 1u) << "no curve in " << e.path();
  }
  EXPECT_GE(plots, 20);
}

TEST_F(CamiReport, HtmlParsesAndReferencesOnlyFilesThatExist) {
  int status = -1;
  const std::string errors = report_test::run("xmllint --noout " + quoted((run_->dir / "report.html").string()) + " 2>&1", &status);
  EXPECT_EQ(status, 0) << errors;
  const std::regex ref_re(R"re((?:src|href)="([^"]*)")re");
  std::set<std::string> refs;
  for (auto it = std::sregex_iterator(run_->html.begin(), run_->html.end(), ref_re); it != std::sregex_iterator(); ++it) {
    const std::string ref = (*it)[1];
    EXPECT_EQ(ref.find("//"), std::string::npos) << "external URL " << ref;
    if (ref.rfind("#", 0) == 0) continue;  // an anchor on the page
    refs.insert(ref);
    EXPECT_TRUE(fs::exists(run_->dir / ref)) << ref;
  }
  EXPECT_GT(refs.size(), 40u);  // css, ~25 plots, 4 contact sheets of 8 frames
  const std::string svgs = report_test::run("xmllint --noout " + quoted((run_->dir / "report_assets").string()) + "/*.svg 2>&1", &status);
  EXPECT_EQ(status, 0) << svgs.substr(0, 500);
}

TEST_F(CamiReport, HtmlRendersInHeadlessChromium) {
  if (report_test::run("command -v chromium 2>/dev/null").empty()) GTEST_SKIP() << "chromium is not on PATH";
  const fs::path shot = run_->dir / "screenshot.png";
  int status = -1;
  const std::string log = report_test::run("chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --screenshot=" +
                                               quoted(shot.string()) + " --window-size=1200,3000 " +
                                               quoted("file://" + (run_->dir / "report.html").string()) + " 2>&1",
                                           &status);
  ASSERT_EQ(status, 0) << log;
  const GrayImage img = report_samples::read_png_gray(shot);
  ASSERT_EQ(img.width, 1200) << log;
  ASSERT_EQ(img.height, 3000);
  // Not blank: text and plots darken a good share of the pixels (the header, the manifest table,
  // the pulse plot and the first frames are within the first 3000 px), and many rows hold ink.
  long dark = 0;
  int inked_rows = 0;
  for (int y = 0; y < img.height; ++y) {
    int row_dark = 0;
    for (int x = 0; x < img.width; ++x) row_dark += img.at(x, y) < 160;
    dark += row_dark;
    inked_rows += row_dark > 0;
  }
  EXPECT_GT(dark, 20000) << "too few dark pixels: a blank or unstyled page";
  EXPECT_GT(inked_rows, 600);
}

// The same deck run again gives the same HTML and PDF, byte for byte (no creation date in the
// PDF, no wall time in either; summary.json keeps the wall time and is not compared).
TEST_F(CamiReport, SameRunGivesIdenticalHtmlAndPdf) {
  const ReportRun again = run_deck("cami-a83-085", scratch("again"), "");
  ASSERT_EQ(again.result.exit_code, 0) << again.result.output;
  EXPECT_TRUE(read_file(run_->dir / "report.html") == read_file(again.dir / "report.html"));
  EXPECT_TRUE(read_file(run_->dir / "report.pdf") == read_file(again.dir / "report.pdf"));
  for (const auto& e : fs::directory_iterator(run_->dir / "report_assets")) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(read_file(e.path()) == read_file(again.dir / "report_assets" / name)) << name;
  }
}

// 14 CFR 25.562(b)(2) Test 2 (a standard pulse): the pulse plot is along the impact direction and
// the minimum pulse is drawn behind it; `seatsim report OUT` rebuilds the same from recording.json.
TEST(StandardPulseReport, DrawsTheMinimumPulseAlsoWhenRebuilt) {
  const ReportRun t2 = run_deck("far25-562-test2", scratch("far25-562-test2"), "--no-frames");
  ASSERT_EQ(t2.result.exit_code, 0) << t2.result.output;
  const char* minimum = "14 CFR 25.562(b)(2) Test 2 minimum: 16 g within 90 ms";
  EXPECT_NE(t2.pdf_text.find(minimum), std::string::npos) << t2.pdf_text.substr(0, 3000);
  EXPECT_NE(t2.pdf_text.find("with the standard's minimum pulse behind it"), std::string::npos);
  EXPECT_NE(t2.pdf_text.find("Crash pulse: sled acceleration along the impact direction u (sled axes)"), std::string::npos);
  const std::string svg = read_file(t2.dir / "report_assets" / "pulse_accel.svg");
  EXPECT_NE(svg.find(minimum), std::string::npos);
  EXPECT_NE(svg.find("u = (0.985, \u2212" "0.174, 0)"), std::string::npos);  // cos 10°, −sin 10°: yawed left

  fs::remove(t2.dir / "report.pdf");
  fs::remove(t2.dir / "report.html");
  const CommandResult rebuilt = run_seatsim("--quiet report " + quoted(t2.dir.string()));
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  const std::string text = report_test::run("pdftotext -enc UTF-8 " + quoted((t2.dir / "report.pdf").string()) + " - 2>/dev/null");
  EXPECT_NE(text.find(minimum), std::string::npos);
  EXPECT_EQ(read_file(t2.dir / "report_assets" / "pulse_accel.svg"), svg);  // the same plot, from the recording alone
  if (!std::getenv("SEATSIM_KEEP_TEST_OUTPUT")) fs::remove_all(t2.dir);
}

}  // namespace
// The CAMI seat runs elastic, as SOM-TA 5.3 did (docs/validation.md 1.2.1): its members pass
// their yield, so the member verdicts are not assessed, never passed; SOM-TA gives no fitting
// allowables, so neither are the attachments; the run is "incomplete", and the worst elastic
// member is the rear leg at 4.25 × its yield.
TEST_F(CamiReport, ElasticSeatPastYieldIsNotAssessedAndWarned) {
  std::ifstream in(run_->dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["verdict"], "incomplete");
  EXPECT_EQ(s["pass"], false);
  for (const nlohmann::json& v : s["verdicts"]) {
    const std::string id = v["id"];
    if (id == "seat.members.ultimate" || id == "seat.members.elongation") {
      EXPECT_TRUE(v["pass"].is_null()) << id;
      EXPECT_NE(v["note"].get<std::string>().find("declared elastic and passed their yield"), std::string::npos) << v;
    }
    if (id == "25.562(c)(7)" || id == "seat.belt_anchors") EXPECT_TRUE(v["pass"].is_null()) << id;
  }
  // 21 members past yield, and nothing else: every surface faces its occupants.
  size_t members = 0;
  for (const nlohmann::json& w : s["warnings"]) members += w["id"] == "seat.elastic_past_yield";
  EXPECT_EQ(members, 21u);
  ASSERT_EQ(s["warnings"].size(), 21u);
  double worst = 0.0;
  std::string where;
  for (const nlohmann::json& w : s["warnings"])
    if (w["ratio"].get<double>() > worst) worst = w["ratio"], where = w["where"];
  EXPECT_EQ(where, "element 19");
  EXPECT_NEAR(worst, 3.98, 0.01);
  // The stress-ratio figure draws the last shape only: its legend names no initial shape.
  const std::string svg = read_file(run_->dir / "report_assets" / "seat_stress_ratio.svg");
  EXPECT_NE(svg.find("Peak |σ| / yield [%]"), std::string::npos);
  EXPECT_EQ(svg.find("grey: initial"), std::string::npos);
}

}  // namespace fe_samples
