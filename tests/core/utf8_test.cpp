// Tests sim/core/utf8.cpp: which byte sequences are well-formed UTF-8, and where the first bad one starts.
#include "sim/core/utf8.h"

#include <gtest/gtest.h>

#include <string>

namespace sim {
namespace {

using namespace std::string_literals;

TEST(Utf8, AcceptsAsciiAndWellFormedMultibyte) {
  EXPECT_EQ(first_invalid_utf8(""), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("HEAD0000H3ACXA"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("k·(ℓ − ℓ₀) ω"), std::nullopt);                   // 2- and 3-byte
  EXPECT_EQ(first_invalid_utf8("\xF0\x9F\x98\x80 ok"), std::nullopt);            // U+1F600, 4-byte
  EXPECT_EQ(first_invalid_utf8("\xF4\x8F\xBF\xBF"), std::nullopt);               // U+10FFFF, the last
  EXPECT_EQ(first_invalid_utf8("\xED\x9F\xBF"), std::nullopt);                   // U+D7FF, below surrogates
  EXPECT_EQ(first_invalid_utf8("\xEE\x80\x80"), std::nullopt);                   // U+E000, above them
}

TEST(Utf8, RejectsOverlongEncodings) {
  EXPECT_EQ(first_invalid_utf8("ab\xC0\x80"), 2u);          // NUL as two bytes
  EXPECT_EQ(first_invalid_utf8("\xC1\xBF"), 0u);            // '\x7F' as two bytes
  EXPECT_EQ(first_invalid_utf8("x\xE0\x80\xAF"), 1u);       // '/' as three bytes
  EXPECT_EQ(first_invalid_utf8("\xF0\x80\x80\xAF"), 0u);    // '/' as four bytes
  EXPECT_EQ(first_invalid_utf8("\xF0\x8F\xBF\xBF"), 0u);    // U+FFFF as four bytes
}

TEST(Utf8, RejectsSurrogates) {
  EXPECT_EQ(first_invalid_utf8("ok \xED\xA0\x80"), 3u);     // U+D800
  EXPECT_EQ(first_invalid_utf8("\xED\xBF\xBF"), 0u);        // U+DFFF
}

TEST(Utf8, RejectsTruncatedSequences) {
  EXPECT_EQ(first_invalid_utf8("\xE2\x82"), 0u);            // end of text inside a sequence
  EXPECT_EQ(first_invalid_utf8("a\xE2\x82z"), 1u);          // a non-continuation byte inside one
  EXPECT_EQ(first_invalid_utf8("ab\xF0\x9F\x98"), 2u);
  EXPECT_EQ(first_invalid_utf8("\xC3"), 0u);
}

TEST(Utf8, RejectsStrayAndImpossibleBytes) {
  EXPECT_EQ(first_invalid_utf8("abc\x80"), 3u);             // continuation without a lead
  EXPECT_EQ(first_invalid_utf8("CODE\xFF\xFE\xFD"), 4u);    // never in UTF-8
  EXPECT_EQ(first_invalid_utf8("\xF5\x80\x80\x80"), 0u);    // lead of a code point > U+10FFFF
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);    // U+110000
}

TEST(Utf8, CountsNulAsInvalid) {
  EXPECT_EQ(first_invalid_utf8("ab\0cd"s), 2u);
  EXPECT_EQ(first_invalid_utf8("\0"s), 0u);
}

TEST(Utf8, ReportsTheFirstOfSeveralBadBytes) {
  EXPECT_EQ(first_invalid_utf8("é\xFF\0"s), 2u);
}

TEST(Utf8, LineAtOffsetIsOneBased) {
  const std::string text = "line 1\nline 2\n\xFF";
  EXPECT_EQ(line_at_offset(text, 0), 1);
  EXPECT_EQ(line_at_offset(text, 6), 1);   // the '\n' belongs to line 1
  EXPECT_EQ(line_at_offset(text, 7), 2);
  EXPECT_EQ(line_at_offset(text, *first_invalid_utf8(text)), 3);
  EXPECT_EQ(line_at_offset(text, 999), 3);
}

}  // namespace
}  // namespace sim
