// Tests report/build_report.cpp: what the document says, independent of HTML or PDF: display
// units follow the deck system, divergence is stated, long tables split across PDF pages.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <regex>

#include "report/summary_json.h"
#include "sim/core/display_text.h"

#include "report/build_report.h"
#include "report/pdf_writer.h"
#include "synthetic_recording.h"
#include "test_util.h"

namespace report {
namespace {

const Section* find_section(const Document& d, const std::string& id) {
  for (const Section& s : d.sections)
    if (s.id == id) return &s;
  return nullptr;
}

std::string all_text(const Document& d) {
  std::string out;
  for (const Section& s : d.sections)
    for (const Block& b : s.blocks) {
      if (const auto* p = std::get_if<Paragraph>(&b)) out += p->text + "\n";
      if (const auto* t = std::get_if<Table>(&b))
        for (const auto& row : t->rows)
          for (const Cell& c : row) out += c.text + "\n";
      if (const auto* f = std::get_if<Figure>(&b))
        if (const auto* plot = std::get_if<PlotSpec>(&f->body)) out += plot->y_label + "\n";
    }
  return out;
}

TEST(BuildDocument, EnglishDeckShowsPoundsAndInches) {
  sim::Recording rec = report_test::make_recording({.test_data = false});
  rec.scene.deck_units = sim::UnitSystem::English;
  const std::string text = all_text(build_document(rec, ReportOptions{}));
  // 6672 N = 1500 lbf (the 14 CFR 25.562 lumbar limit is written as 1,500 lb).
  EXPECT_NE(text.find("1500 lbf"), std::string::npos);
  EXPECT_NE(text.find("Force [lbf]"), std::string::npos);
  EXPECT_NE(text.find("Acceleration [g]"), std::string::npos);
  EXPECT_NE(text.find(" in\n"), std::string::npos);  // head excursion in inches
  EXPECT_EQ(text.find("kN"), std::string::npos);
}

TEST(BuildDocument, SectionsInOrderAndCorrelationOnlyWithTestData) {
  const Document with = build_document(report_test::make_recording(), ReportOptions{});
  const std::vector<std::string> ids = {"summary", "manifest", "pulse", "frames", "criteria", "time_histories", "seat", "correlation"};
  ASSERT_EQ(with.sections.size(), ids.size());
  for (size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(with.sections[i].id, ids[i]);
  const Document without = build_document(report_test::make_recording({.test_data = false}), ReportOptions{});
  EXPECT_EQ(find_section(without, "correlation"), nullptr);
  EXPECT_EQ(with.verdict, "FAIL");
  EXPECT_FALSE(with.pass);
}

// Frames drawn but no film (no ffmpeg): the Frames section says so; with films it says nothing.
TEST(BuildDocument, FramesSectionCarriesTheVideoNote) {
  const sim::Recording rec = report_test::make_recording({.test_data = false});
  ReportOptions opt;
  ViewFrames v;
  v.view = "left";
  v.frames = {"frames/left/frame_0000.png", "frames/left/frame_0001.png"};
  opt.frames = {v};
  EXPECT_EQ(all_text(build_document(rec, opt)).find("Videos:"), std::string::npos);
  opt.video_note = "no video written: ffmpeg was not found on PATH";
  const Document d = build_document(rec, opt);
  const Section* frames = find_section(d, "frames");
  ASSERT_NE(frames, nullptr);
  bool said = false;
  for (const Block& b : frames->blocks)
    if (const auto* p = std::get_if<Paragraph>(&b)) said |= p->text == "Videos: " + opt.video_note + ".";
  EXPECT_TRUE(said);
}

TEST(BuildDocument, DivergedRunSaysSo) {
  sim::Recording rec = report_test::make_recording({.test_data = false});
  rec.criteria.clear();
  rec.facts.diverged = true;
  rec.facts.t_end = 0.0813;
  rec.facts.divergence_message = "step 8130: |qdd| > 1e9 at center.head";
  const Document d = build_document(rec, ReportOptions{});
  EXPECT_EQ(d.verdict, "DIVERGED");
  EXPECT_FALSE(d.pass);
  const std::string text = all_text(d);
  EXPECT_NE(text.find("DIVERGED: the solution diverged at t = 81.3 ms"), std::string::npos);
  EXPECT_NE(text.find("center.head"), std::string::npos);
}

TEST(BuildDocument, MinimumPulseDrawnBehindTheSledAcceleration) {
  ReportOptions opt;
  opt.minimum_pulse = MinimumPulse{"minimum", 0.0, 0.09, 0.18, 16.0 * sim::kStandardGravity, 13.4};
  const Document d = build_document(report_test::make_recording(), opt);
  const Figure& f = std::get<Figure>(find_section(d, "pulse")->blocks.at(0));
  const PlotSpec& plot = std::get<PlotSpec>(f.body);
  ASSERT_GE(plot.series.size(), 2u);
  EXPECT_TRUE(plot.series[0].filled);  // first, so drawn behind
  EXPECT_DOUBLE_EQ(plot.series[0].y[1], 16.0);  // g
  EXPECT_DOUBLE_EQ(plot.series[0].x[2], 180.0);  // ms
  EXPECT_NEAR(*std::max_element(plot.series[1].y.begin(), plot.series[1].y.end()), 16.2, 0.01);
}

// A standard pulse along a direction other than x (14 CFR 25.562 Test 1: 60° to the longitudinal
// axis) is plotted as the projection sled.accel · u, so that it lies over its minimum; a missing
// axis channel drops the curve instead of plotting a wrong one.
TEST(BuildDocument, MinimumPulseAlongItsDirectionProjectsTheSledChannels) {
  sim::Recording rec = report_test::make_recording();
  const sim::Channel x = *rec.find("sled.accel.x");
  for (const char* axis : {"y", "z"}) {
    const size_t k = rec.add_channel(std::string("sled.accel.") + axis, "m/s^2", "sled", "acceleration");
    rec.channels[k].values.assign(x.values.size(), axis[0] == 'z' ? -2.0 : 7.0);
  }
  ReportOptions opt;
  opt.minimum_pulse = MinimumPulse{"minimum", 0.0, 0.08, 0.155, -14.0 * sim::kStandardGravity, 10.67, {0.5, 0.0, -0.866}};
  const Document d = build_document(rec, opt);
  const Figure& f = std::get<Figure>(find_section(d, "pulse")->blocks.at(0));
  EXPECT_NE(f.caption.find("along the impact direction"), std::string::npos) << f.caption;
  const PlotSpec& plot = std::get<PlotSpec>(f.body);
  EXPECT_EQ(plot.title, "Sled acceleration along u = (0.500, 0, \u2212" "0.866) (sled.accel · u)");
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_DOUBLE_EQ(plot.series[0].y[1], -14.0);  // g, as given
  // 0.5 x − 0.866 z (y has weight 0), in g; 1e-12 g: round-off of the sum and the unit scale.
  const size_t i = x.values.size() / 10;
  EXPECT_NEAR(plot.series[1].y.at(i), (0.5 * x.values[i] - 0.866 * -2.0) / sim::kStandardGravity, 1e-12);
  // No sled.velocity.z: no velocity curve along u (and no velocity figure).
  EXPECT_EQ(find_section(d, "pulse")->blocks.size(), 1u);
}

// A criterion's limit goes on the time-history panel of its channel when the units agree, on the
// side of zero where the criterion found its peak (the synthetic lumbar load is compressive,
// negative); HIC (unit 1) is not drawn on the head acceleration.
TEST(BuildDocument, LimitsDrawnOnTheirChannelsPanels) {
  const Document d = build_document(report_test::make_recording(), ReportOptions{});
  const Section* s = find_section(d, "time_histories");
  ASSERT_NE(s, nullptr);
  int lumbar_limits = 0, head_limits = 0;
  for (const Block& b : s->blocks) {
    const Figure* f = std::get_if<Figure>(&b);
    if (!f) continue;
    const PlotSpec& plot = std::get<PlotSpec>(f->body);
    for (const Series& line : plot.series) {
      if (line.label.rfind("limit: ", 0) != 0) continue;
      if (line.label.find("Lumbar") != std::string::npos) {
        ++lumbar_limits;
        ASSERT_EQ(line.y.size(), 2u);
        EXPECT_NEAR(line.y[0], -6.672, 1e-9);  // kN: the synthetic deck is SI, forces shown in kN
        EXPECT_EQ(line.dash, Dash::Dashed);
      }
      if (line.label.find("HIC") != std::string::npos) ++head_limits;
    }
  }
  EXPECT_EQ(lumbar_limits, 3);  // one per occupant
  EXPECT_EQ(head_limits, 0);
}

// The manifest's Seat row names the seat (not the deck's description) and counts beams only when
// there is an FE seat.
TEST(BuildDocument, ManifestSeatRowNamesTheSeat) {
  auto seat_row = [](const Document& d) {
    for (const Block& b : find_section(d, "manifest")->blocks)
      if (const Table* t = std::get_if<Table>(&b))
        for (const auto& row : t->rows)
          if (!row.empty() && row[0].text == "Seat") return row[1].text;
    return std::string("(no row)");
  };
  sim::Recording fe = report_test::make_recording();
  fe.scene.seat = "triple seat";
  EXPECT_NE(seat_row(build_document(fe, ReportOptions{})).find("triple seat; "), std::string::npos);
  EXPECT_NE(seat_row(build_document(fe, ReportOptions{})).find("beam elements"), std::string::npos);
  sim::Recording planes = report_test::make_recording();
  planes.scene.seat = "none (surfaces only)";
  for (sim::Snapshot& snap : planes.snapshots) snap.beams.clear();
  EXPECT_EQ(seat_row(build_document(planes, ReportOptions{})), "none (surfaces only)");
}

// 150 seat elements make the margin table longer than a page: it must continue on the next
// page with its header repeated, and no row may run past the bottom margin.
TEST(PdfTables, LongTableSplitsWithRepeatedHeader) {
  sim::Recording rec = report_test::make_recording({.test_data = false, .snapshots = 3});
  rec.structure.seat = sim::SeatStructure::FiniteElement;
  for (int e = 7; e <= 150; ++e) {
    sim::ElementMargin m;
    m.element = e;
    m.material = "2024-T3";
    m.stress.value = 1e6 * e;
    m.ultimate = 440e6;
    rec.structure.elements.push_back(m);
  }
  const auto dir = report_test::fresh_dir("long_table");
  write_pdf(build_document(rec, ReportOptions{}), dir / "long.pdf");
  const std::string text = report_test::run("pdftotext " + (dir / "long.pdf").string() + " - 2>/dev/null");
  const std::string caption = "Margins of safety per beam element, worst first";
  EXPECT_NE(text.find(caption + " (continued)"), std::string::npos);
  EXPECT_GE(report_test::count(text, "Material"), 3u);  // header on each of >= 3 pages
  const std::string boxes = report_test::run("pdftotext -bbox " + (dir / "long.pdf").string() + " - 2>/dev/null");
  const std::regex word_re(R"re(yMax="([\d.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(boxes.begin(), boxes.end(), word_re); it != std::sregex_iterator(); ++it) {
    const std::string word = (*it)[2];
    if (word == "Page" || word == "of" || word.find("seatsim") != std::string::npos) continue;
    const double y = std::stod((*it)[1]);
    if (y > 800.0) continue;  // the footer line sits below the content on purpose
    EXPECT_LE(y, kContentBottom + 1.0) << word;
  }
}

// A table caption wider than the text column wraps onto more lines inside the margins.
TEST(PdfTables, LongCaptionWrapsInsideTheMargins) {
  const sim::Recording rec = report_test::make_recording({.test_data = false, .snapshots = 3});
  Document doc = build_document(rec, ReportOptions{});
  Table t;
  std::string caption;
  for (int k = 1; k <= 40; ++k) caption += "caption" + std::to_string(k) + " ";
  t.caption = caption + "lastword";
  t.header = {"A", "B"};
  t.widths = {1.0, 1.0};
  t.numeric = {false, true};
  t.rows.push_back({{"x"}, {"1"}});
  t.row_fail.push_back(false);
  doc.sections.front().blocks.push_back(t);
  const auto dir = report_test::fresh_dir("long_caption");
  write_pdf(doc, dir / "caption.pdf");
  const std::string boxes = report_test::run("pdftotext -bbox " + (dir / "caption.pdf").string() + " - 2>/dev/null");
  EXPECT_NE(boxes.find(">lastword<"), std::string::npos);
  EXPECT_NE(boxes.find(">caption40<"), std::string::npos);
  const std::regex word_re(R"re(xMin="([\d.]+)" yMin="[\d.]+" xMax="([\d.]+)" yMax="[\d.]+">(caption\d+|lastword)</word>)re");
  size_t words = 0;
  for (auto it = std::sregex_iterator(boxes.begin(), boxes.end(), word_re); it != std::sregex_iterator(); ++it) {
    ++words;
    EXPECT_LE(std::stod((*it)[2]), kPageWidth - kMarginX + 1.0) << (*it)[3];
  }
  EXPECT_EQ(words, 41u);
}

// An overlay that could not be rated shows "not rated" and the reason, never a number.
TEST(BuildDocument, UnratedOverlaySaysWhy) {
  sim::Recording rec = report_test::make_recording();
  ASSERT_FALSE(rec.test_data.empty());
  rec.test_data[0].rating.reset();
  rec.test_data[0].not_rated = "the reference curve is zero everywhere";
  const std::string text = all_text(build_document(rec, ReportOptions{}));
  EXPECT_NE(text.find("Not rated: " + rec.test_data[0].sim_channel + " against " + rec.test_data[0].test_channel +
                      ": the reference curve is zero everywhere."),
            std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

// A deck title or description of any length: the pages show at most kMaxShownTitleChars
// characters of it (cut with "…"); summary.json keeps it whole.
TEST(BuildDocument, LongTitleIsCutOnThePagesAndKeptInTheSummary) {
  sim::Recording rec = report_test::make_recording();
  rec.scene.title = std::string(10000, 'T');
  rec.scene.subtitle = std::string(10000, 'S');
  rec.scene.seat.clear();  // the manifest's Seat row then shows the subtitle
  const Document d = build_document(rec, ReportOptions{});
  const std::string cut_t = std::string(sim::kMaxShownTitleChars - 1, 'T') + "\u2026";
  EXPECT_EQ(d.title, cut_t);
  EXPECT_EQ(d.subtitle, std::string(sim::kMaxShownTitleChars - 1, 'S') + "\u2026");
  const std::string text = all_text(d);
  EXPECT_NE(text.find(cut_t + "\n"), std::string::npos);  // the manifest's Title row
  EXPECT_EQ(text.find(std::string(sim::kMaxShownTitleChars, 'T')), std::string::npos);
  EXPECT_EQ(text.find(std::string(sim::kMaxShownTitleChars, 'S')), std::string::npos);
  EXPECT_NE(summary_json(rec).find(rec.scene.title), std::string::npos);
}

double seconds_to_lay_out(const Document& d, int repeats) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) EXPECT_GT(pdf_page_count(d), 0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The PDF layout of a 10,000-character unbroken title costs about what a 100-character one does
// (it was 1.7 s for 1,000 characters, over 120 s for 10,000: quadratic, a ratio above 70). The
// best of five trials each, the two interleaved so that a busy machine slows both alike; the
// bound 3 leaves room for the noise of a shared 2-core machine (1.94 seen under a parallel
// build) and still catches any return of the quadratic cost by far.
TEST(PdfLayout, TenThousandCharacterTitleCostsLikeAHundred) {
  sim::Recording rec = report_test::make_recording();
  rec.scene.title = std::string(100, 'X');
  const Document short_title = build_document(rec, ReportOptions{});
  rec.scene.title = std::string(10000, 'X');
  const Document long_title = build_document(rec, ReportOptions{});
  seconds_to_lay_out(short_title, 2);  // fonts loaded
  double best_short = 1e300, best_long = 1e300;
  for (int trial = 0; trial < 5; ++trial) {
    best_short = std::min(best_short, seconds_to_lay_out(short_title, 40));
    best_long = std::min(best_long, seconds_to_lay_out(long_title, 40));
  }
  EXPECT_LT(best_long / best_short, 3.0);
  // A title given on the command line (--title) is cut the same way.
  ReportOptions opt;
  opt.title = std::string(10000, 'Y');
  EXPECT_EQ(sim::shorten_for_display(build_document(rec, opt).title), build_document(rec, opt).title);
}

// Nothing runs off the page: every word pdftotext finds lies within the margins, for unbroken
// and spaced titles and a 10-million-character description (which must not hang either).
TEST(PdfLayout, LongTitlesAndDescriptionsStayWithinTheTextWidth) {
  sim::Recording rec = report_test::make_recording({.test_data = false, .snapshots = 3});
  const auto dir = report_test::fresh_dir("long_title");
  std::string spaced;
  while (spaced.size() < 4000) spaced += "Seat row 3 ";
  const std::pair<std::string, std::string> cases[] = {
      {std::string(10000, 'W'), std::string(10'000'000, 'd')}, {spaced, spaced}};
  int n = 0;
  for (const auto& [title, description] : cases) {
    rec.scene.title = title;
    rec.scene.subtitle = description;
    const auto start = std::chrono::steady_clock::now();
    const std::filesystem::path pdf = dir / ("title" + std::to_string(++n) + ".pdf");
    write_pdf(build_document(rec, ReportOptions{}), pdf);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
    const std::string boxes = report_test::run("pdftotext -bbox " + pdf.string() + " - 2>/dev/null");
    const std::regex word_re(R"re(xMin="([\d.]+)" yMin="[\d.]+" xMax="([\d.]+)" yMax="[\d.]+">([^<]*)</word>)re");
    size_t words = 0;
    for (auto it = std::sregex_iterator(boxes.begin(), boxes.end(), word_re); it != std::sregex_iterator(); ++it) {
      ++words;
      EXPECT_GE(std::stod((*it)[1]), kMarginX - 1.0) << (*it)[3];
      EXPECT_LE(std::stod((*it)[2]), kPageWidth - kMarginX + 1.0) << (*it)[3];
    }
    EXPECT_GT(words, 100u);
  }
}

}  // namespace
}  // namespace report
