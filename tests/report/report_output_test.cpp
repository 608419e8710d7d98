// Tests report/write_report.cpp end to end on the synthetic three-occupant run: the PDF has its
// sections and stays inside A4, the HTML is well-formed and self-contained, every plot has axis
// labels, test data bring the ISO/TS 18571 table, and equal input gives equal bytes.
// Needs poppler-utils (pdftotext, pdfinfo, pdftoppm) and libxml2-utils (xmllint).
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include "report/pdf_writer.h"
#include "report/report.h"
#include "synthetic_recording.h"
#include "test_util.h"

namespace report {
namespace {

namespace fs = std::filesystem;
using report_test::count;
using report_test::read_file;
using report_test::run;

// Writes frames/side/frame_NNNN.png for every snapshot, as render/ would.
void write_frames(const fs::path& out, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", i);
    report_test::write_frame_png(out / "frames" / "side" / name, static_cast<int>(i));
  }
}

struct Written {
  fs::path dir;
  std::string html, pdf_text;
};

Written write(const std::string& name, const sim::Recording& rec, bool frames) {
  Written w;
  w.dir = report_test::fresh_dir(name);
  ReportOptions opt;
  if (frames) {
    write_frames(w.dir, rec.snapshots.size());
    opt.frames = find_frames(w.dir / "frames");
  }
  opt.minimum_pulse = MinimumPulse{"14 CFR 25.562(b)(2) minimum", 0.0, 0.09, 0.18, 16.0 * sim::kStandardGravity, 13.4};
  write_report(rec, w.dir, opt);
  w.html = read_file(w.dir / "report.html");
  w.pdf_text = run("pdftotext -enc UTF-8 " + (w.dir / "report.pdf").string() + " - 2>/dev/null");
  return w;
}

class ReportOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    with_test_ = new Written(write("with_test", report_test::make_recording(), true));
    without_test_ = new Written(write("without_test", report_test::make_recording({.test_data = false}), false));
  }
  static void TearDownTestSuite() {
    delete with_test_;
    delete without_test_;
  }
  static Written* with_test_;
  static Written* without_test_;
};
Written* ReportOutput::with_test_ = nullptr;
Written* ReportOutput::without_test_ = nullptr;

TEST_F(ReportOutput, WritesEveryFile) {
  for (const char* f : {"report.html", "report.pdf", "summary.json", "junit.xml", "report_assets/report.css",
                        "report_assets/pulse_accel.svg", "report_assets/head_accel_center.svg"})
    EXPECT_TRUE(fs::exists(with_test_->dir / f)) << f;
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(with_test_->dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(ReportOutput, PdfHasTheSections) {
  const std::string& t = with_test_->pdf_text;
  for (const char* s : {"Summary", "Run manifest", "Crash pulse", "Frames", "Injury and load criteria", "Time histories",
                        "Seat results", "Comparison with the test", "Deck hash (SHA-256)",
                        "Energy balance error", "Occupant center", "Lumbar compressive load", "FAIL",
                        "Support reactions", "Time [ms]",
                        "Acceleration [g]", "Force [kN]", "14 CFR 25.562(b)(2) minimum", "R = 0.894, good", "Page 1 of"})
    EXPECT_NE(t.find(s), std::string::npos) << s;
  EXPECT_EQ(t.find("Frames skipped"), std::string::npos);
  EXPECT_NE(without_test_->pdf_text.find("Frames skipped"), std::string::npos);
}

TEST_F(ReportOutput, PdfPagesAreA4AndNumbered) {
  const std::string info = run("pdfinfo -f 1 -l 999 " + (with_test_->dir / "report.pdf").string());
  const std::regex pages_re(R"(Pages:\s+(\d+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(info, m, pages_re));
  const int pages = std::stoi(m[1]);
  EXPECT_GE(pages, 8);
  const std::regex size_re(R"(Page\s+\d+ size:\s+([\d.]+) x ([\d.]+) pts)");
  int sized = 0;
  for (auto it = std::sregex_iterator(info.begin(), info.end(), size_re); it != std::sregex_iterator(); ++it) {
    ++sized;
    EXPECT_NEAR(std::stod((*it)[1]), kPageWidth, 0.01);
    EXPECT_NEAR(std::stod((*it)[2]), kPageHeight, 0.01);
  }
  EXPECT_EQ(sized, pages);
  EXPECT_NE(with_test_->pdf_text.find("Page " + std::to_string(pages) + " of " + std::to_string(pages)), std::string::npos);
  // No creation date (byte-identical output); the title is set.
  EXPECT_EQ(info.find("CreationDate"), std::string::npos);
  EXPECT_TRUE(std::regex_search(info, std::regex(R"(Title:\s+Three-place row)")));
  // Only DejaVu Sans, embedded (the "emb" column of pdffonts is "yes" on every font line).
  const std::string fonts = run("pdffonts " + (with_test_->dir / "report.pdf").string());
  std::istringstream lines(fonts);
  std::string line;
  int font_lines = 0;
  while (std::getline(lines, line)) {
    if (line.find('+') == std::string::npos) continue;  // header lines; subset names are XXXXXX+Name
    ++font_lines;
    EXPECT_NE(line.find("DejaVuSans"), std::string::npos) << line;
    EXPECT_TRUE(std::regex_search(line, std::regex(R"(\s+yes\s+yes\s+yes\s+)"))) << line;
  }
  EXPECT_GE(font_lines, 2);
}

// Every word the PDF holds lies inside the text block (header and footer included): nothing is
// cut off at the page edge. pdftotext -bbox gives each word's box in points.
TEST_F(ReportOutput, PdfTextStaysInsideTheMargins) {
  for (const Written* w : {with_test_, without_test_}) {
    const std::string boxes = run("pdftotext -bbox " + (w->dir / "report.pdf").string() + " - 2>/dev/null");
    const std::regex word_re(R"re(<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">)re");
    int words = 0;
    for (auto it = std::sregex_iterator(boxes.begin(), boxes.end(), word_re); it != std::sregex_iterator(); ++it) {
      ++words;
      // 1 pt slack: glyph boxes overhang their advance slightly.
      EXPECT_GE(std::stod((*it)[1]), kMarginX - 1.0);
      EXPECT_LE(std::stod((*it)[3]), kPageWidth - kMarginX + 1.0) << (*it).str();
      EXPECT_GE(std::stod((*it)[2]), 20.0);
      EXPECT_LE(std::stod((*it)[4]), kPageHeight - 15.0);
    }
    EXPECT_GT(words, 500);
  }
}

// Rendered pages are blank outside the text block: nothing (lines, images, fills) is drawn there.
TEST_F(ReportOutput, PdfDrawsNothingOutsideTheTextBlock) {
  const fs::path dir = with_test_->dir / "pages";
  fs::create_directories(dir);
  int status = -1;
  run("pdftoppm -png -r 36 " + (with_test_->dir / "report.pdf").string() + " " + (dir / "p").string(), &status);
  ASSERT_EQ(status, 0);
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    cairo_surface_t* img = cairo_image_surface_create_from_png(e.path().c_str());
    ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
    const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    const int stride = cairo_image_surface_get_stride(img);
    const unsigned char* data = cairo_image_surface_get_data(img);
    const double px_per_pt = 36.0 / 72.0;
    // The band 40 pt wide at the left and right, 20 pt at top and bottom must be white.
    const int xl = static_cast<int>((kMarginX - 10.0) * px_per_pt), xr = static_cast<int>((kPageWidth - kMarginX + 10.0) * px_per_pt);
    const int yt = static_cast<int>(20.0 * px_per_pt), yb = static_cast<int>((kPageHeight - 20.0) * px_per_pt);
    int dark = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (x >= xl && x <= xr && y >= yt && y <= yb) continue;
        const uint32_t p = *reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x);
        if ((p & 0xFFFFFF) != 0xFFFFFF) ++dark;
      }
    EXPECT_EQ(dark, 0) << e.path();
    cairo_surface_destroy(img);
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

TEST_F(ReportOutput, HtmlIsWellFormedAndSelfContained) {
  for (const Written* w : {with_test_, without_test_}) {
    int status = -1;
    const std::string errors = run("xmllint --noout " + (w->dir / "report.html").string() + " 2>&1", &status);
    EXPECT_EQ(status, 0) << errors;
    const std::regex ref_re(R"re((?:src|href)="([^"]*)")re");
    int refs = 0;
    for (auto it = std::sregex_iterator(w->html.begin(), w->html.end(), ref_re); it != std::sregex_iterator(); ++it) {
      const std::string ref = (*it)[1];
      EXPECT_EQ(ref.find("//"), std::string::npos) << "external URL " << ref;
      if (ref.rfind("#", 0) == 0) continue;  // an anchor on the page
      ++refs;
      EXPECT_TRUE(fs::exists(w->dir / ref)) << ref;
    }
    EXPECT_GT(refs, 20);
    // Every asset SVG is well-formed XML too.
    const std::string svgs = run("xmllint --noout " + (w->dir / "report_assets").string() + "/*.svg 2>&1", &status);
    EXPECT_EQ(status, 0) << svgs.substr(0, 500);
  }
}

TEST_F(ReportOutput, EveryPlotHasAxisLabels) {
  int plots = 0;
  for (const auto& e : fs::directory_iterator(with_test_->dir / "report_assets")) {
    if (e.path().extension() != ".svg") continue;
    ++plots;
    const std::string svg = read_file(e.path());
    const bool x_label = svg.find(">Time [ms]</text>") != std::string::npos || svg.find(">x (forward) [mm]</text>") != std::string::npos;
    EXPECT_TRUE(x_label) << e.path();
    const std::regex y_re(R"re(transform="rotate\(-90[^"]*">[A-Z][^<]*\[[^<\]]+\]</text>)re");
    EXPECT_TRUE(std::regex_search(svg, y_re)) << "no y-axis label with a unit in " << e.path();
    EXPECT_GE(count(svg, "<text "), 8u) << e.path();  // title, tick labels, axis labels, legend
  }
  EXPECT_GE(plots, 25);
}

TEST_F(ReportOutput, TestDataBringTheIsoTable) {
  EXPECT_NE(with_test_->html.find("<section id=\"correlation\">"), std::string::npos);
  EXPECT_NE(with_test_->html.find("11HEAD0000H3ACXA"), std::string::npos);
  EXPECT_NE(with_test_->html.find("excellent"), std::string::npos);
  EXPECT_EQ(without_test_->html.find("<section id=\"correlation\">"), std::string::npos);
  EXPECT_EQ(without_test_->html.find("18571 ratings"), std::string::npos);
  EXPECT_EQ(without_test_->pdf_text.find("Comparison with the test"), std::string::npos);
  // The rating and the comparison's filter are in the legend of the overlaid plot.
  const std::string head = read_file(with_test_->dir / "report_assets" / "head_accel_center.svg");
  EXPECT_NE(head.find("test 11HEAD0000H3ACXA (unfiltered; R = 0.894, good)"), std::string::npos);  // and its filter
}

TEST_F(ReportOutput, FailuresStandOutInWordAndColour) {
  EXPECT_NE(with_test_->html.find("<tr class=\"fail-row\">"), std::string::npos);
  EXPECT_NE(with_test_->html.find("<td class=\"fail\">FAIL</td>"), std::string::npos);
  EXPECT_NE(with_test_->html.find("<div class=\"verdict fail\">FAIL</div>"), std::string::npos);
}

TEST_F(ReportOutput, FramesAppearOrAreSaidToBeSkipped) {
  EXPECT_NE(with_test_->html.find("report_assets/frame_side_0005.png"), std::string::npos);
  EXPECT_NE(with_test_->html.find("t = 50.0 ms"), std::string::npos);
  EXPECT_NE(with_test_->html.find("report_assets/deformed_side.png"), std::string::npos);
  EXPECT_NE(without_test_->html.find("Frames skipped"), std::string::npos);
  // Without frames the deformed seat is drawn from the last snapshot.
  EXPECT_TRUE(fs::exists(without_test_->dir / "report_assets" / "seat_deformed.svg"));
  EXPECT_FALSE(fs::exists(with_test_->dir / "report_assets" / "seat_deformed.svg"));
}

TEST_F(ReportOutput, SameInputGivesIdenticalBytes) {
  const Written again = write("with_test_again", report_test::make_recording(), true);
  for (const char* f : {"report.html", "report.pdf", "summary.json", "junit.xml"})
    EXPECT_EQ(read_file(with_test_->dir / f), read_file(again.dir / f)) << f;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(with_test_->dir / "report_assets")) names.insert(e.path().filename().string());
  for (const std::string& n : names)
    EXPECT_EQ(read_file(with_test_->dir / "report_assets" / n), read_file(again.dir / "report_assets" / n)) << n;
}

TEST(WriteReport, RewritingRemovesStaleAssets) {
  const fs::path dir = report_test::fresh_dir("stale");
  write_report(report_test::make_recording(), dir, ReportOptions{});
  ASSERT_TRUE(fs::exists(dir / "report_assets" / "head_accel_center.svg"));
  sim::Recording fewer = report_test::make_recording({.test_data = false});
  std::erase_if(fewer.channels, [](const sim::Channel& c) { return c.name.find("center.head.accel") == 0; });
  write_report(fewer, dir, ReportOptions{});
  EXPECT_FALSE(fs::exists(dir / "report_assets" / "head_accel_center.svg"));
  EXPECT_TRUE(fs::exists(dir / "report_assets" / "head_accel_left.svg"));
}

TEST(WriteReport, EmptyAndNonFiniteRecordingsStillGiveAReport) {
  const fs::path dir = report_test::fresh_dir("empty");
  write_report(sim::Recording{}, dir / "empty", ReportOptions{});
  for (const char* f : {"report.html", "report.pdf", "summary.json", "junit.xml"}) EXPECT_TRUE(fs::exists(dir / "empty" / f)) << f;
  EXPECT_NE(read_file(dir / "empty" / "report.html").find("No channels match"), std::string::npos);
  // NaN and infinity in a channel (a run that blew up) neither crash nor wreck the axes.
  sim::Recording rec = report_test::make_recording({.test_data = false, .snapshots = 3});
  sim::Channel& ch = rec.channels[rec.find("center.lumbar.force.z") - rec.channels.data()];
  ch.values[100] = std::nan("");
  ch.values[101] = std::numeric_limits<double>::infinity();
  write_report(rec, dir / "nan", ReportOptions{});
  const std::string svg = read_file(dir / "nan" / "report_assets" / "lumbar_center.svg");
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_NE(svg.find(">Force [kN]</text>"), std::string::npos);
}

TEST(FindFrames, ReadsViewsInNameOrderAndFramesInIndexOrder) {
  const fs::path dir = report_test::fresh_dir("find_frames");
  report_test::write_frame_png(dir / "front" / "frame_0010.png", 10, 16, 12);
  report_test::write_frame_png(dir / "front" / "frame_0002.png", 2, 16, 12);
  report_test::write_frame_png(dir / "front" / "strip.png", 0, 16, 12);
  report_test::write_frame_png(dir / "side" / "frame_0000.png", 0, 16, 12);
  fs::create_directories(dir / "empty");
  const auto views = find_frames(dir);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].view, "front");
  ASSERT_EQ(views[0].frames.size(), 2u);
  EXPECT_EQ(views[0].frames[0].filename(), "frame_0002.png");
  EXPECT_EQ(views[0].strip.filename(), "strip.png");
  EXPECT_TRUE(views[1].strip.empty());
  EXPECT_TRUE(find_frames(dir / "missing").empty());
}

}  // namespace
}  // namespace report
