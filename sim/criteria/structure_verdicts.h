#pragma once
// Verdicts on the seat structure from its margins (sim/core/structure_result.h):
//
//   seat.members.ultimate    no beam element reaches its ultimate strength Ftu (|σ| ≤ Ftu)
//   seat.members.elongation  no beam element reaches its elongation at break (|ε| ≤ e)
//   25.562(c)(8)             the permanent set after springback within the deck's limits
//   25.562(c)(7)             every seat support holds: fitting factor × peak load ≤ allowable
//   seat.fittings            every element-end fitting holds, the same way (where the deck has one)
//   seat.belt_anchors        every belt anchor holds, the same way
//   seat.rupture             no element or fitting broke (where a rupture law is declared): any
//                            rupture fails it, with the first one's value, limit, time and place
//
// Each is pass only when every member (attachment) it covers was checked: one that fails makes it
// fail, one without its allowable (and none failing) makes it "not assessed", naming them; so
// does a member declared elastic that passed its yield (its stress no longer decides anything:
// the elastic model is past its assumption). A rigid
// seat has no modelled supports: 25.562(c)(7) is not assessed; without a seat it is not listed.
//
// Warnings: an element declared elastic whose |σ| passed its yield (the allowable Fty, else the
// material curve's yield1) — the elastic model no longer describes it; a plastic element whose
// |σ| passed Ftu before its |ε| reached the elongation at break — its curve hardens past what the
// material can carry.
#include <vector>

#include "sim/core/structure_result.h"
#include "sim/core/verdict.h"

namespace sim {

void judge_structure(const StructureResult& result, std::vector<Verdict>& verdicts, std::vector<ModelWarning>& warnings);

// "element 12, end i, fibre (y, z) = (9.5, 0) mm"
std::string section_point_text(int element, const SectionPeak& peak);

}  // namespace sim
