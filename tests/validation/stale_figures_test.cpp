// Tests tools/validation/stale_figures.cpp: a committed table is stale when a number lies beyond
// its figure's tolerance of the regenerated value (after the half unit of its printed last digit),
// when its decimals or its literal text differ, or when it has lines too many or too few; it is
// current within the tolerance.
#include "tools/validation/stale_figures.h"

#include <gtest/gtest.h>

#include "tools/validation/markdown_table.h"

namespace validation {
namespace {

// A two-line table of the kind the generator writes: a force at 0.5 %, a count printed the same.
FigureText table(double force_N, double steps) {
  MarkdownTable t({"run", "lumbar", "steps"});
  t.row({"dopri5", FigureText().number(force_N, 0, {0.005, 0.0}).text(" N"), FigureText().number(steps, 0, {})});
  return t.text();
}

TEST(StaleFigures, TheGeneratedTableItselfIsCurrent) {
  const FigureText t = table(1258.4, 3342);
  EXPECT_EQ(t.str(), "| run | lumbar | steps |\n|---|---|---|\n| dopri5 | 1,258 N | 3,342 |\n");
  EXPECT_TRUE(stale_figures(t.str(), t).empty());
}

TEST(StaleFigures, ANumberWithinItsToleranceIsCurrent) {
  // 1,258 against 1,264.3 now: 0.50 % less the rounding, within 0.5 % of 1,264.3 (6.3) + 0.5.
  EXPECT_TRUE(stale_figures(table(1258.4, 3342).str(), table(1264.3, 3342)).empty());
}

TEST(StaleFigures, ANumberBeyondItsToleranceIsStale) {
  // The figure issue 16 found stale: 1,194 N committed, 1,258.4 N measured (5.4 %).
  const std::vector<StaleFigure> s = stale_figures(table(1194.0, 3342).str(), table(1258.4, 3342));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].line, 3u);
  EXPECT_NE(s[0].why.find("1,194 against 1258.4 now, within 0.5 % asked"), std::string::npos) << s[0].why;
  EXPECT_EQ(s[0].committed, "| dopri5 | 1,194 N | 3,342 |");
  EXPECT_EQ(s[0].generated, "| dopri5 | 1,258 N | 3,342 |");
  // Just past the edge: 0.5 % of 1,270.0 is 6.35, plus 0.5 for the rounding: 1,263.15 is the least.
  EXPECT_TRUE(stale_figures(table(1263.0, 3342).str(), table(1270.0, 3342)).size() == 1u);
  EXPECT_TRUE(stale_figures(table(1264.0, 3342).str(), table(1270.0, 3342)).empty());
}

TEST(StaleFigures, AnExactFigureMustPrintTheSame) {
  // "277 adaptive steps" against 283 on main; a count printed the same allows no difference.
  EXPECT_EQ(stale_figures(table(1258.4, 277).str(), table(1258.4, 283)).size(), 1u);
  EXPECT_EQ(stale_figures(table(1258.4, 3341).str(), table(1258.4, 3342)).size(), 1u);
  // 0.4 from the unrounded value still prints the same.
  EXPECT_TRUE(stale_figures(table(1258.4, 3342).str(), table(1258.4, 3342.4)).empty());
}

TEST(StaleFigures, OtherDecimalsOrOtherTextAreStale) {
  const FigureText now = table(1258.4, 3342);
  EXPECT_EQ(stale_figures("| run | lumbar | steps |\n|---|---|---|\n| dopri5 | 1,258.4 N | 3,342 |\n", now).size(), 1u);
  EXPECT_EQ(stale_figures("| run | lumbar | steps |\n|---|---|---|\n| dopri5 | 1,258 kN | 3,342 |\n", now).size(), 1u);
  EXPECT_EQ(stale_figures("| run | lumbar | steps |\n|---|---|---|\n| dopri5 | 1,258 N | 3,342 | x |\n", now).size(), 1u);
  EXPECT_EQ(stale_figures("| run | lumbar | steps |\n|---|---|---|\n", now).size(), 1u);
  EXPECT_EQ(stale_figures(now.str() + "| bs3 | 1,200 N | 3,000 |\n", now).size(), 1u);
  // Trailing blanks are no difference.
  EXPECT_TRUE(stale_figures("| run | lumbar | steps |  \n|---|---|---|\n| dopri5 | 1,258 N | 3,342 |\n", now).empty());
}

TEST(StaleFigures, SignsAndThousandsAreReadAsTheGeneratorPrintsThem) {
  FigureText now;
  now.text("gaps ").number(-0.24, 2, {0.0, 0.02}).text(" / ").number(12345.6, 1, {}).text("; MS ").signed_number(0.56, 2, {0.0, 0.01});
  EXPECT_EQ(now.str(), "gaps \u22120.24 / 12,345.6; MS +0.56");
  EXPECT_TRUE(stale_figures("gaps \u22120.25 / 12,345.6; MS +0.57", now).empty());
  EXPECT_EQ(stale_figures("gaps 0.24 / 12,345.6; MS +0.56", now).size(), 1u);       // the sign
  EXPECT_EQ(stale_figures("gaps \u22120.24 / 12,345.7; MS +0.56", now).size(), 1u);  // an exact figure
  EXPECT_EQ(stale_figures("gaps \u22120.24 / 12,345.6; MS \u22120.56", now).size(), 1u);
  // A margin that rounds to zero prints without a sign; a signed figure may cross zero within its tolerance.
  FigureText zero;
  zero.signed_number(-0.001, 2, {0.0, 0.01});
  EXPECT_EQ(zero.str(), "0.00");
  EXPECT_TRUE(stale_figures("+0.01", zero).empty());
}

TEST(StaleFigures, LiteralDigitsMustBeTheSame) {
  FigureText now("element 19 (rear leg), ");
  now.number(4.25, 2, {0.005, 0.0}).text(" × its yield");
  EXPECT_TRUE(stale_figures("element 19 (rear leg), 4.26 × its yield", now).empty());
  EXPECT_EQ(stale_figures("element 20 (rear leg), 4.25 × its yield", now).size(), 1u);
}

}  // namespace
}  // namespace validation
