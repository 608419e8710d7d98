// docs/validation.md §1.2.1: the CAMI seat's structure verdicts on the sample (SOM-TA's elastic
// members) and on its elastic–plastic variant (the listing's trilinear material cards).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/core/units.h"
#include "sim/core/verdict.h"
#include "tools/validation/markdown_table.h"
#include "tools/validation/recording_figures.h"
#include "tools/validation/tables/cami.h"
#include "tools/validation/tables/table_blocks.h"
#include "tools/validation/tolerances.h"

namespace validation {

namespace {

constexpr const char* kPlastic = "validation/cami-a83-085-plastic.yaml";

FigureText worst_stress(const sim::Recording& run) {
  const sim::ElementMargin& worst = *std::max_element(
      run.structure.elements.begin(), run.structure.elements.end(),
      [](const sim::ElementMargin& a, const sim::ElementMargin& b) { return std::abs(a.stress.value) < std::abs(b.stress.value); });
  return FigureText()
      .number(std::abs(worst.stress.value) / 1e6, 0, kStress)
      .text(" MPa (element " + std::to_string(worst.element) + ", " + (worst.stress.value < 0 ? "compression" : "tension") +
            ", at ")
      .number(worst.stress.time, 3, kEventTime)
      .text(" s)");
}

// A member verdict: "not assessed" with why, or pass/fail with the worst margin.
FigureText member_verdict(const sim::Recording& run, const std::string& id) {
  const bool ultimate = id == "seat.members.ultimate";
  const auto margin = [&](const sim::ElementMargin& e) { return ultimate ? e.margin_ultimate() : e.margin_elongation(); };
  size_t past = 0;
  std::vector<const sim::ElementMargin*> judged;
  for (const sim::ElementMargin& e : run.structure.elements) {
    past += e.elastic_past_yield() ? 1 : 0;
    if (margin(e)) judged.push_back(&e);
  }
  const auto verdict = std::find_if(run.verdicts.begin(), run.verdicts.end(), [&](const sim::Verdict& v) { return v.id == id; });
  if (verdict == run.verdicts.end()) throw std::runtime_error(run.facts.deck_path + " has no verdict " + id);
  FigureText t("**" + sim::verdict_word(verdict->pass) + "**");
  if (past > 0) return t.text(": ").number(static_cast<double>(past), 0, kExact).text(" elements elastic past yield");
  if (judged.empty()) return t;
  std::sort(judged.begin(), judged.end(), [&](auto* a, auto* b) { return *margin(*a) < *margin(*b); });
  const sim::ElementMargin& worst = *judged.front();
  const double ms = *margin(worst);
  if (ms < 0.0) {
    t.text(": elements");
    for (size_t i = 0; i < judged.size() && *margin(*judged[i]) < 0.0; ++i) t.text((i ? ", " : " ") + std::to_string(judged[i]->element));
    t.text(ultimate ? " above their Ftu" : " past their elongation at break");
  }
  t.text(ms < 0.0 ? " (the worst, element " : ": the worst, element ").text(std::to_string(worst.element) + ", ");
  if (ultimate)
    t.number(std::abs(worst.stress.value) / 1e6, 0, kStress).text(" against ").number(*worst.ultimate / 1e6, 0, kExact).text(" MPa");
  else
    t.number(100.0 * std::abs(worst.strain.value), 1, kStrain).text(" % against ").number(100.0 * *worst.elongation, 0, kExact).text(" %");
  return t.text(", MS ").signed_number(ms, 2, kMargin).text(ms < 0.0 ? ")" : "");
}

FigureText support_peaks(const sim::Recording& run) {
  FigureText t;
  for (const int node : {9, 13, 18, 22}) {
    const auto a = std::find_if(run.structure.attachments.begin(), run.structure.attachments.end(), [&](const sim::AttachmentLoad& l) {
      return l.kind == "support" && l.name == "node " + std::to_string(node);
    });
    if (a == run.structure.attachments.end()) throw std::runtime_error(run.facts.deck_path + " has no support at node " + std::to_string(node));
    t.text(node == 9 ? "" : " / ").number(a->peak / 1000.0, 1, kLoad);
  }
  return t.text(" kN");
}

FigureText permanent_set(const sim::Recording& run) {
  FigureText t;
  for (size_t i = 0; i < run.structure.permanent_set.size(); ++i)
    t.text(i == 0 ? "" : i == 2 ? "; " : " / ").number(run.structure.permanent_set[i].value / sim::kInch, 2, kLength);
  return t.text(" in");
}

}  // namespace

FigureText cami_structure(DeckRuns& runs) {
  const sim::Recording& elastic = runs.recording(cami::kSample);
  const sim::Recording& plastic = runs.recording(kPlastic);
  const auto row = [&](const char* label, auto figure) { return std::vector<FigureText>{label, figure(elastic), figure(plastic)}; };
  MarkdownTable table({"", "elastic (the sample)", "elastic–plastic (validation/cami-a83-085-plastic.yaml)"});
  table.row(row("solve", cami::solve))
      .row(row("members past yield", cami::members_past_yield))
      .row(row("worst stress", worst_stress))
      .row(row("`seat.members.ultimate`", [](const sim::Recording& r) { return member_verdict(r, "seat.members.ultimate"); }))
      .row(row("`seat.members.elongation`", [](const sim::Recording& r) { return member_verdict(r, "seat.members.elongation"); }))
      .row(row("EA strokes 21 / 24", cami::ea_strokes))
      .row(row("lumbar loads, aisle / centre / window", cami::lumbar_loads))
      .row(row("support peaks, nodes 9 / 13 / 18 / 22", support_peaks))
      .row(row("permanent set: pan front left / right of centre; back tops", permanent_set));
  return table.text();
}

}  // namespace validation
