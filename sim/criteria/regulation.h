#pragma once
// The requirement tables: for each rule, every paragraph seatsim knows of its occupant and seat
// performance measures (14 CFR 2x.562(c), FMVSS 208 S6/S15.3, ...), as data: what it judges (a
// criterion of each occupant, a check of the seat, or a paragraph seatsim does not model), its
// limit, the ATD it applies to and where the paragraph and limit come from. Values are SI
// (converted from the rule's own units with units.h constants: 1 lb = 4.4482216152605 N,
// 1 in = 0.0254 m, 1 g = 9.80665 m/s²). docs/criteria.md prints the tables.
//
//   name                name of the rule
//   14cfr25.562         14 CFR 25.562(c)  transport airplanes
//   14cfr23.562         14 CFR 23.562(c)  normal category airplanes (text before amendment 23-64)
//   14cfr27.562         14 CFR 27.562(c)  normal category rotorcraft
//   14cfr29.562         14 CFR 29.562(c)  transport category rotorcraft
//   mil-s-58095a        MIL-S-58095A(AV)  military crew (cockpit) seats
//   mil-s-85510         MIL-S-85510(AS)   military troop (cabin) seats
//   fmvss208            FMVSS 208 S6      Hybrid III 50th male, in-position
//   fmvss208-5th        FMVSS 208 S15.3   Hybrid III 5th female, in-position
//   faa-oblique-seat    FAA special conditions for oblique seats: the FAA Hybrid III 50th limits
//   somta               SOM-TA 4.4.2 tolerances (a report's list, not a rule)
//   none                no requirements: every criterion reported only
//
// A requirement either has a limit (pass or fail once its value is computed, "not assessed" while
// it is not) or none ("reported": its value is shown and judges nothing).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/criteria/acceleration_clip.h"
#include "sim/criteria/nij.h"

namespace sim {

// What a requirement judges.
enum class Judges {
  Criterion,    // a criterion of each occupant: `check` is a criterion_catalogue() id
  Seat,         // a check of the seat: `check` is a structure verdict key (structure_verdicts.h)
  NotModelled,  // a paragraph seatsim does not evaluate yet: always "not assessed", `check` says what is missing
};

// When a paragraph applies to an occupant at all ("where upper torso straps are used").
enum class Applies {
  Always,
  OneUpperTorsoStrap,   // the occupant's restraint has exactly one upper torso strap
  TwoUpperTorsoStraps,  // two or more (the dual-strap limit)
  UpperTorsoStraps,     // one or more
  LapBelt,              // the occupant has a lap belt
};

struct Requirement {
  std::string key;        // unique in its rule, what a deck names: "25.562(c)(2)", "25.562(c)(6)-left"
  std::string paragraph;  // the paragraph as the rule numbers it: "25.562(c)(6)"
  std::string citation;   // how a verdict cites it: "14 CFR 25.562(c)(6)"
  std::string title;      // "Femur axial compression, left"
  Judges judges = Judges::Criterion;
  std::string check;      // criterion id, seat check key, or what is not modelled
  std::optional<double> limit;  // SI, in `unit`; empty: reported only
  bool higher_is_worse = true;  // the limit is a maximum (false: a minimum)
  std::string unit;             // of the value and the limit: the criterion's, or the seat check's
  Applies applies = Applies::Always;
  std::string atd;        // the ATD it applies to; empty for a seat check
  std::string source;     // where the paragraph and the limit come from, and how sure that is
};

struct Regulation {
  std::string name;        // selection key, lower case
  std::string title;       // "14 CFR 25.562(c)"
  std::vector<Requirement> requirements;  // in the rule's order
  ClipDefinition chest_clip = ClipDefinition::Cumulative;  // how "3 ms" is read
  DummySize dummy = DummySize::Hybrid3Male50;              // Nij intercepts when the mapping names none
  // HIC over the interval the head touches structure, where its contacts are mapped (14 CFR
  // 2x.562(c), AC 25.562-1B); else over the whole record (FMVSS 208 S6.2).
  bool hic_over_head_contact = false;

  // The first requirement that judges criterion `id` (nullptr: none does). Its limit, if any, is
  // the one evaluate_criteria attaches to the criterion.
  const Requirement* find(std::string_view criterion) const;
  // The requirements with this key, or with this paragraph (all of its rows); empty: none.
  std::vector<const Requirement*> paragraph(std::string_view key_or_paragraph) const;
};

// Every built-in rule, in the order of the table above.
const std::vector<Regulation>& regulations();

// Case-insensitive; "25.562", "far25" and "cs25.562"-style aliases of the names above are accepted.
// Throws std::invalid_argument listing the known names.
const Regulation& find_regulation(std::string_view name);

// "25.562(c)(1)-single, 25.562(c)(1)-dual, ..." (what a deck may name).
std::string requirement_keys(const Regulation& rule);

}  // namespace sim
