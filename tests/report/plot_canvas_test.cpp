// Tests report/plot_canvas.cpp: Canvas::wrap keeps every line within the width, loses no
// character, and costs time linear in the text (it used to re-measure ever shorter prefixes of
// an unbroken word: 1,000 characters 1.7 s, 10,000 over 120 s in a title).
#include "report/plot_canvas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>

namespace report {
namespace {

class MeasureCanvas : public ::testing::Test {
 protected:
  MeasureCanvas()
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4)), cr_(cairo_create(surface_)), canvas_(cr_) {}
  ~MeasureCanvas() override {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  cairo_surface_t* surface_;
  cairo_t* cr_;
  Canvas canvas_;
};

// Best of five trials of `repeats` wraps at 300 pt, 9 pt.
double seconds_to_wrap(const Canvas& c, const std::string& text, int repeats) {
  double best = 1e300;
  for (int trial = 0; trial < 5; ++trial) {
    const auto start = std::chrono::steady_clock::now();
    size_t lines = 0;
    for (int k = 0; k < repeats; ++k) lines += c.wrap(text, 300.0, 9.0).size();
    EXPECT_GT(lines, 0u);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

TEST_F(MeasureCanvas, LinesStayWithinTheWidthAndLoseNothing) {
  const std::string unbroken(3000, 'W');
  const std::string words = [] {
    std::string s;
    for (int k = 0; k < 400; ++k) s += (k % 7 == 0 ? "Überschlag" : "seat") + std::string(k % 5 == 0 ? "\u2264" : "") + " ";
    return s + std::string(500, 'm') + " end";
  }();
  for (const std::string& text : {unbroken, words, std::string("\u00a7\u00b0\u2264\u03c9") + std::string(800, 'i')})
    for (const double width : {40.0, 120.0, 300.0})
      for (const bool bold : {false, true}) {
        const std::vector<std::string> lines = canvas_.wrap(text, width, 9.0, bold);
        std::string joined;
        for (const std::string& line : lines) {
          EXPECT_LE(canvas_.text_width(line, 9.0, bold), width) << line;
          joined += line;
        }
        // Nothing is lost: the lines hold every character but the spaces at the breaks.
        auto without_spaces = [](std::string t) {
          std::erase(t, ' ');
          return t;
        };
        EXPECT_EQ(without_spaces(joined), without_spaces(text)) << width;
        EXPECT_GE(lines.size(), static_cast<size_t>(canvas_.text_width(text, 9.0, bold) / width));
      }
}

TEST_F(MeasureCanvas, SameBreaksAsMeasuringEachCandidate) {
  // The width of a line is the sum of its characters' advances (Cairo's toy text has no
  // kerning), so the advance sums break where measuring the whole candidate line did.
  const std::string text = "Occupant center: HIC15 412 (limit 1000), lumbar load 5.9 kN (limit 6.67 kN), "
                           "femur 2.1 kN; belt loads 7.4 and 6.8 kN. W\u00e4rme \u2264 20 \u00b0C.";
  for (const double width : {60.0, 150.0, 260.0}) {
    std::vector<std::string> expected;
    std::string line;
    size_t i = 0;
    while (i <= text.size()) {
      size_t j = text.find(' ', i);
      if (j == std::string::npos) j = text.size();
      const std::string word = text.substr(i, j - i);
      const std::string candidate = line.empty() ? word : line + " " + word;
      if (canvas_.text_width(candidate, 9.0) <= width) {
        line = candidate;
      } else {
        if (!line.empty()) expected.push_back(line);
        line = word;
      }
      i = j + 1;
    }
    expected.push_back(line);
    EXPECT_EQ(canvas_.wrap(text, width, 9.0), expected) << width;
  }
}

TEST_F(MeasureCanvas, CostIsLinearInTheTextLength) {
  const std::string short_word(1000, 'x'), long_word(100000, 'x');
  std::string short_words, long_words;
  for (int k = 0; k < 100; ++k) short_words += "abcdefgh ";
  for (int k = 0; k < 10000; ++k) long_words += "abcdefgh ";
  canvas_.wrap(short_word, 300.0, 9.0);  // warm the font cache
  // 100 times the text, wrapped a hundredth as often: the same time when linear. Quadratic would
  // be 100 times; 10 leaves room for timer noise and cache effects on a loaded machine.
  const double unbroken = seconds_to_wrap(canvas_, long_word, 20) / seconds_to_wrap(canvas_, short_word, 2000);
  const double spaced = seconds_to_wrap(canvas_, long_words, 20) / seconds_to_wrap(canvas_, short_words, 2000);
  EXPECT_LT(unbroken, 10.0);
  EXPECT_LT(spaced, 10.0);
}

// Canvas::fit (legend labels, the PDF running head): the longest prefix of whole characters that
// fits with "…", the text itself when it fits; linear, so a 1-million-character label is quick.
TEST_F(MeasureCanvas, FitCutsWholeCharactersWithAnEllipsis) {
  EXPECT_EQ(canvas_.fit("short", 200.0, 8.0), "short");
  const std::string label = std::string(1'000'000, 'L') + "\u2264";
  const auto start = std::chrono::steady_clock::now();
  const std::string fitted = canvas_.fit(label, 150.0, 8.0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_LE(canvas_.text_width(fitted, 8.0), 150.0);
  EXPECT_EQ(fitted.substr(fitted.size() - 3), "\u2026");
  EXPECT_GT(canvas_.text_width(fitted.substr(0, fitted.size() - 3) + "L\u2026", 8.0), 150.0);  // the longest
  const std::string accents = "\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9";
  const std::string cut = canvas_.fit(accents, canvas_.text_width("\u00e9\u00e9\u00e9\u2026", 8.0) + 0.01, 8.0);
  EXPECT_EQ(cut, "\u00e9\u00e9\u00e9\u2026");
}

TEST_F(MeasureCanvas, TenMillionCharactersDoNotHang) {
  const std::string huge(10'000'000, 'n');
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> lines = canvas_.wrap(huge, 495.0, 9.0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  size_t total = 0;
  for (const std::string& l : lines) total += l.size();
  EXPECT_EQ(total, huge.size());
}

}  // namespace
}  // namespace report
