#pragma once
// Verdicts on the seat structure from its margins (sim/core/structure_result.h). Each check has a
// key; a rule's requirement that judges it (regulation.h, Judges::Seat) gives the verdict its id,
// title and citation ("25.562(c)(7)", "27.562(c)(2)"); a check no requirement names keeps its key:
//
//   seat.members.ultimate    no beam element reaches its ultimate strength Ftu (|σ| ≤ Ftu)
//   seat.members.elongation  no beam element reaches its elongation at break (|ε| ≤ e)
//   seat.permanent_set       the permanent set after springback within the deck's limits
//   seat.attachments         every seat support holds: fitting factor × peak load ≤ allowable
//   seat.fittings            every element-end fitting holds, the same way (where the deck has one)
//   seat.belt_anchors        every belt anchor holds, the same way
//   seat.rupture             no element or fitting broke (where a rupture law is declared): any
//                            rupture fails it, with the first one's value, limit, time and place
//   seat.absorber_travel     no energy absorber bottoms: its stroke stays below what it has
//   seat.absorber_stroke     every absorber has at least the requirement's stroke (a minimum)
//
// The members, attachments and anchors of an FE seat are always checked (the deck's allowables
// are the model's); the permanent set when the rule asks or the deck names points; a rigid seat's
// attachments and the absorbers only when the rule asks; the fittings and the rupture where the
// deck declares them.
//
// Each is pass only when every member (attachment) it covers was checked: one that fails makes it
// fail, one without its allowable (and none failing) makes it "not assessed", naming them; so
// does a member declared elastic that passed its yield (its stress no longer decides anything:
// the elastic model is past its assumption). A rigid
// seat has no modelled supports: its attachments are not assessed; without a seat, nothing is listed.
//
// Warnings: an element declared elastic whose |σ| passed its yield (the allowable Fty, else the
// material curve's yield1) — the elastic model no longer describes it; a plastic element whose
// |σ| passed Ftu before its |ε| reached the elongation at break — its curve hardens past what the
// material can carry.
#include <vector>

#include "sim/core/structure_result.h"
#include "sim/core/verdict.h"
#include "sim/criteria/regulation.h"

namespace sim {

// The check keys above, in that order (what a Judges::Seat requirement may name).
const std::vector<std::string>& seat_check_keys();

void judge_structure(const StructureResult& result, const Regulation& rule, std::vector<Verdict>& verdicts,
                     std::vector<ModelWarning>& warnings);

// "element 12, end i, fibre (y, z) = (9.5, 0) mm"
std::string section_point_text(int element, const SectionPeak& peak);

}  // namespace sim
