// Tests sim/core/display_text.cpp: headings cut to a stated number of characters, between characters.
#include "sim/core/display_text.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

namespace sim {
namespace {

TEST(ShortenForDisplay, KeepsShortTextAndCutsLongTextWithAnEllipsis) {
  EXPECT_EQ(shorten_for_display("", 5), "");
  EXPECT_EQ(shorten_for_display("abcde", 5), "abcde");
  EXPECT_EQ(shorten_for_display("abcdef", 5), "abcd\u2026");
  EXPECT_EQ(shorten_for_display("abcdef", 1), "\u2026");
  EXPECT_EQ(shorten_for_display("abcdef", 0), "");
  EXPECT_EQ(shorten_for_display(std::string(kMaxShownTitleChars, 'x')), std::string(kMaxShownTitleChars, 'x'));
  EXPECT_EQ(shorten_for_display(std::string(kMaxShownTitleChars + 1, 'x')),
            std::string(kMaxShownTitleChars - 1, 'x') + "\u2026");
}

TEST(ShortenForDisplay, CountsCharactersNotBytes) {
  // "§°≤ω" is 2 + 2 + 3 + 2 bytes, 4 characters.
  EXPECT_EQ(shorten_for_display("\u00a7\u00b0\u2264\u03c9", 4), "\u00a7\u00b0\u2264\u03c9");
  EXPECT_EQ(shorten_for_display("\u00a7\u00b0\u2264\u03c9x", 4), "\u00a7\u00b0\u2264\u2026");
}

TEST(ShortenForDisplay, TenMillionCharactersCostOnlyThePartKept) {
  const std::string huge(10'000'000, 'y');
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 1000; ++k) EXPECT_EQ(shorten_for_display(huge).size(), kMaxShownTitleChars - 1 + 3);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

}  // namespace
}  // namespace sim
