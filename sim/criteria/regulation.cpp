#include "sim/criteria/regulation.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "sim/core/units.h"
#include "sim/criteria/criterion_catalogue.h"

namespace sim {

namespace {

constexpr double kLb = kPoundForce;
constexpr double kInLb = kPoundForce * kInch;
constexpr double kG = kStandardGravity;

// ---------------------------------------------------------------------------------------------
// Row builders: a row's unit and sense come from what it judges, never typed twice.
// ---------------------------------------------------------------------------------------------

struct Row {
  std::string key, paragraph, title;
  std::optional<double> limit;
  std::string source;
  Applies applies = Applies::Always;
};

Requirement criterion_row(const Row& r, std::string criterion, const std::string& atd) {
  const CriterionInfo* info = find_criterion(criterion);
  if (!info) throw std::logic_error("requirement " + r.key + ": no criterion '" + criterion + "'");
  return {r.key, r.paragraph, "", r.title, Judges::Criterion, std::move(criterion), r.limit, info->higher_is_worse,
          std::string(info->unit), r.applies, atd, r.source};
}

// A check of the seat (structure_verdicts.h names the keys). `minimum`: the limit is a minimum.
Requirement seat_row(const Row& r, std::string check, std::string unit, bool minimum = false) {
  return {r.key, r.paragraph, "", r.title, Judges::Seat, std::move(check), r.limit, !minimum, std::move(unit), r.applies,
          "", r.source};
}

// A paragraph seatsim does not evaluate: `missing` says what it would need.
Requirement open_row(const Row& r, std::string missing, const std::string& atd) {
  return {r.key, r.paragraph, "", r.title, Judges::NotModelled, std::move(missing), std::nullopt, true, "", r.applies,
          atd, r.source};
}

// Every row cited as `prefix` + its paragraph ("14 CFR " + "25.562(c)(2)").
Regulation cited(Regulation rule, const std::string& prefix) {
  for (Requirement& r : rule.requirements) r.citation = prefix + r.paragraph;
  return rule;
}

// ---------------------------------------------------------------------------------------------
// 14 CFR 2x.562(c). The digests quote no paragraph of these sections (helicopter-seat digest
// §1.3 and Ambiguities 6); the paragraphs, their numbers and the pound limits are from the text of
// the rules as the author knows it, to be checked against the eCFR. The one limit a digest gives
// is the lumbar 6.67 kN (= 1,500 lb) of the helicopter-seat digest §1.3.
// ---------------------------------------------------------------------------------------------

const char* kFarAtd = "170 lb ATD: 49 CFR Part 572 Subpart B 50th male, or an equivalent (the FAA Hybrid III)";

std::string far_source(const std::string& part) {
  return "14 CFR " + part + ".562(c) (paragraph and limit from the rule's text as known; not in the digests)";
}

// Rows of the upper torso straps: one strap 1,750 lb, two or more 2,000 lb in total.
void strap_rows(std::vector<Requirement>& out, const std::string& paragraph, const std::string& source) {
  out.push_back(criterion_row({paragraph + "-single", paragraph, "Upper torso strap tension (one strap)", 1750.0 * kLb,
                               source, Applies::OneUpperTorsoStrap},
                              "upper_torso_strap", kFarAtd));
  out.push_back(criterion_row({paragraph + "-dual", paragraph, "Upper torso straps, total tension (two straps)",
                               2000.0 * kLb, source, Applies::TwoUpperTorsoStraps},
                              "upper_torso_strap_total", kFarAtd));
}

Requirement lumbar_row(const std::string& paragraph, const std::string& source) {
  return criterion_row({paragraph, paragraph, "Compressive load between the pelvis and the lumbar column",
                        1500.0 * kLb, source + "; 6.67 kN in the helicopter-seat digest §1.3"},
                       "lumbar_load", kFarAtd);
}

Requirement hic_row(const std::string& paragraph, const std::string& source) {
  return criterion_row({paragraph, paragraph, "Head injury criterion where the head can strike structure", 1000.0, source},
                       "hic", kFarAtd);
}

// The belts stay in place: the least margin over the event of the strap on the shoulder (neck to
// shoulder tip) and of the lap belt on the pelvis (thighs to iliac crests), at least 0.
void belt_position_rows(std::vector<Requirement>& out, const std::string& strap_paragraph,
                        const std::string& belt_paragraph, const std::string& source) {
  out.push_back(criterion_row({strap_paragraph, strap_paragraph, "The upper torso straps stay on the shoulder", 0.0,
                               source + "; the zone between neck and shoulder tip is the occupant file's",
                               Applies::UpperTorsoStraps},
                              "upper_torso_strap_on_shoulder", kFarAtd));
  out.push_back(criterion_row({belt_paragraph, belt_paragraph, "The lap belt stays on the pelvis", 0.0,
                               source + "; the zone between thighs and iliac crests is the occupant file's",
                               Applies::LapBelt},
                              "lap_belt_on_pelvis", kFarAtd));
}

Regulation part_25() {
  Regulation r{"14cfr25.562", "14 CFR 25.562(c)", {}, ClipDefinition::Cumulative, DummySize::Hybrid3Male50};
  const std::string s = far_source("25");
  r.hic_over_head_contact = true;
  auto& q = r.requirements;
  strap_rows(q, "25.562(c)(1)", s);
  q.push_back(lumbar_row("25.562(c)(2)", s));
  belt_position_rows(q, "25.562(c)(3)", "25.562(c)(4)", s);
  q.push_back(hic_row("25.562(c)(5)", s));
  q.push_back(criterion_row({"25.562(c)(6)-left", "25.562(c)(6)", "Axial compression in the left femur", 2250.0 * kLb, s},
                            "femur_left", kFarAtd));
  q.push_back(criterion_row({"25.562(c)(6)-right", "25.562(c)(6)", "Axial compression in the right femur", 2250.0 * kLb, s},
                            "femur_right", kFarAtd));
  q.push_back(seat_row({"25.562(c)(7)", "25.562(c)(7)", "The seat stays attached at all points of attachment",
                        std::nullopt, s},
                       "seat.attachments", "N"));
  q.push_back(seat_row({"25.562(c)(8)", "25.562(c)(8)", "The seat does not deform so as to impede evacuation",
                        std::nullopt, s + "; the permanent-set limits are the deck's (AC 25.562-1B)"},
                       "seat.permanent_set", "m"));
  return cited(r, "14 CFR ");
}

// 23.562(c) before amendment 23-64, and 27.562(c) / 29.562(c): the seat holds together and stays
// attached, the belts stay in place, HIC, straps, lumbar. No femur paragraph.
Regulation like_part_27(const std::string& part, const std::string& intact_title) {
  Regulation r{"14cfr" + part + ".562", "14 CFR " + part + ".562(c)", {}, ClipDefinition::Cumulative,
               DummySize::Hybrid3Male50};
  const std::string s = far_source(part);
  const std::string p = part + ".562(c)";
  r.hic_over_head_contact = true;
  auto& q = r.requirements;
  q.push_back(seat_row({p + "(1)", p + "(1)", intact_title, std::nullopt, s}, "seat.members.ultimate", "Pa"));
  q.push_back(seat_row({p + "(2)", p + "(2)", "The attachment of the seat to the airframe stays intact", std::nullopt, s},
                       "seat.attachments", "N"));
  belt_position_rows(q, p + "(3)", p + "(4)", s);
  q.push_back(hic_row(p + "(5)", s));
  strap_rows(q, p + "(6)", s);
  q.push_back(lumbar_row(p + "(7)", s));
  return cited(r, "14 CFR ");
}

// ---------------------------------------------------------------------------------------------
// MIL-S-58095A(AV) and MIL-S-85510(AS): the helicopter-seat digest gives no paragraph numbers,
// so the keys name what is judged. Limits from its §1.3 (lumbar 6.67 kN; troop seat 14.5 G) and
// Table 1.2 note 3 (Crash Survival Design Guide: stroke 12 in cabin, 6 in cockpit).
// ---------------------------------------------------------------------------------------------

Regulation military(bool troop) {
  const std::string name = troop ? "mil-s-85510" : "mil-s-58095a";
  const std::string title = troop ? "MIL-S-85510(AS)" : "MIL-S-58095A(AV)";
  const std::string atd = troop ? "50th-percentile occupant, 77.5 kg (170.85 lb) (helicopter-seat digest Table 1.2)"
                                : "95th-percentile occupant, 105 kg (230 lb) (helicopter-seat digest Table 1.2)";
  Regulation r{name, title, {}, ClipDefinition::Cumulative, DummySize::Hybrid3Male50};
  auto& q = r.requirements;
  const std::string digest = "helicopter-seat digest";
  q.push_back(criterion_row({"lumbar", "lumbar load", "Lumbar compressive load", 6670.0,
                             digest + " §1.3 (Astori's \"restrictive criterion\"; no paragraph of the specification named)"},
                            "lumbar_load", atd));
  if (troop) {
    const std::string s = digest + " §1.3 and Table 1.2 (troop seat occupant deceleration 14.5 G; no paragraph named)";
    q.push_back(criterion_row({"seat-pan-deceleration", "deceleration", "Seat-pan deceleration along the spine", 14.5 * kG, s},
                              "seat_pan_accel_z", atd));
    q.push_back(criterion_row({"occupant-deceleration", "deceleration", "Occupant (pelvis) deceleration along the spine",
                               14.5 * kG, s},
                              "pelvis_accel_z", atd));
  }
  const double minimum = (troop ? 12.0 : 6.0) * kInch;
  q.push_back(seat_row({"stroke-available", "stroke", std::string("Energy-absorber stroke available: at least ") +
                                                          (troop ? "12 in (cabin seat)" : "6 in (cockpit seat)"),
                        minimum, digest + " Table 1.2 note 3 (Aircraft Crash Survival Design Guide minimums)"},
                       "seat.absorber_stroke", "m", true));
  q.push_back(seat_row({"stroke-used", "stroke", "The energy absorbers do not bottom (stroke used below the stroke available)",
                        std::nullopt, digest + " §5 item 5 (EA stroke against the stroke available)"},
                       "seat.absorber_travel", "m"));
  q.push_back(criterion_row({"dri", "DRI", "Dynamic response index (reported: no limit in the sources)", std::nullopt,
                             "SOM-TA digest §6.6 eqs. 104-105 (no limit given)"},
                            "dri", atd));
  return cited(r, title + ", ");
}

// ---------------------------------------------------------------------------------------------
// FMVSS 208 (49 CFR 571.208) in-position limits. Paragraph numbers and limits from the rule's
// text as known to the author (the digests quote only the chest 60 g / 3 ms and the 2,250 lb femur
// of SOM-TA's time, SOM-TA digest §6.6); to be checked against the current eCFR.
// ---------------------------------------------------------------------------------------------

Regulation fmvss_208(bool female5) {
  const std::string atd = female5 ? "Hybrid III 5th female (49 CFR 572 subpart O)" : "Hybrid III 50th male (49 CFR 572 subpart E)";
  Regulation r{female5 ? "fmvss208-5th" : "fmvss208", female5 ? "FMVSS 208 S15.3 (Hybrid III 5th female)" : "FMVSS 208 S6",
               {}, ClipDefinition::Cumulative, female5 ? DummySize::Hybrid3Female5 : DummySize::Hybrid3Male50};
  const std::string s = "49 CFR 571.208 (paragraph and limit from the rule's text as known; not in the digests)";
  const std::string p = female5 ? "S15.3." : "S6.";
  auto& q = r.requirements;
  auto row = [&](const std::string& para, const std::string& title, std::optional<double> limit, const char* criterion) {
    q.push_back(criterion_row({para, para, title, limit, s}, criterion, atd));
  };
  if (!female5)
    q.push_back(open_row({"S6.1", "S6.1", "The dummy stays inside the passenger compartment", std::nullopt, s},
                         "a vehicle passenger compartment", atd));
  row(p + (female5 ? "1" : "2"), "HIC, 15 ms window", 700.0, "hic15");
  row(p + (female5 ? "2" : "3"), "Chest resultant acceleration beyond 3 ms", 60.0 * kG, "chest_a3ms");
  const std::string deflection = p + (female5 ? "3" : "4");
  q.push_back(open_row({deflection, deflection, std::string("Chest deflection at most ") + (female5 ? "52" : "63") + " mm",
                        std::nullopt, s},
                       "chest deflection (no occupant model predicts it)", atd));
  const std::string femur = p + (female5 ? "4" : "5");
  const double femur_limit = female5 ? 6805.0 : 10008.0;
  q.push_back(criterion_row({femur + "-left", femur, "Left femur axial compression", femur_limit, s}, "femur_left", atd));
  q.push_back(criterion_row({femur + "-right", femur, "Right femur axial compression", femur_limit, s}, "femur_right", atd));
  const std::string neck = p + (female5 ? "5" : "6");
  row(neck + "(a)", "Nij", 1.0, "nij");
  row(neck + "(b)", "Upper neck tension", female5 ? 2620.0 : 4170.0, "neck_tension");
  row(neck + "(c)", "Upper neck compression", female5 ? 2520.0 : 4000.0, "neck_compression");
  return cited(r, "FMVSS 208 ");
}

// ---------------------------------------------------------------------------------------------
// The Hybrid III limits of the FAA's later rules: the special conditions for single-occupant
// oblique (side-facing) seats, applied in addition to 25.562 (Federal Register special conditions
// since about 2013; PS-ANM-25-03). From their text as known to the author; not in the digests.
// ---------------------------------------------------------------------------------------------

Regulation faa_oblique_seat() {
  const char* atd = "FAA Hybrid III 50th male";
  Regulation r{"faa-oblique-seat", "FAA special conditions, oblique seats (FAA Hybrid III)", {},
               ClipDefinition::Cumulative, DummySize::Hybrid3Male50};
  const std::string s = "FAA special conditions for oblique seats, neck and spine criteria (from their text as known; "
                        "not in the digests)";
  auto& q = r.requirements;
  q.push_back(criterion_row({"neck-nij", "neck (Nij)", "Nij with the FMVSS 208 intercepts", 1.0, s}, "nij", atd));
  q.push_back(criterion_row({"neck-tension", "neck (tension)", "Upper neck tension, 937 lb", 4170.0, s}, "neck_tension", atd));
  q.push_back(criterion_row({"neck-compression", "neck (compression)", "Upper neck compression, 899 lb", 4000.0, s},
                            "neck_compression", atd));
  q.push_back(open_row({"head-rotation", "neck (head rotation)", "Head rotation about its vertical axis, relative to the "
                        "torso, at most 105 deg", std::nullopt, s},
                       "the head's rotation relative to the torso", atd));
  q.push_back(criterion_row({"lumbar-tension", "spine (lumbar tension)", "Lumbar spine tension, 1,200 lb", 1200.0 * kLb, s},
                            "lumbar_tension", atd));
  return cited(r, "FAA special conditions, oblique seats: ");
}

// ---------------------------------------------------------------------------------------------
// SOM-TA 4.4.2: the tolerances the program prints against (SOM-TA digest §6.6). A report's
// list, not a rule: a deck borrows its rows (criteria.requirements: {rule: somta, ...}).
// ---------------------------------------------------------------------------------------------

Regulation somta() {
  const char* atd = "SOM-TA's 50th-percentile Part 572 dummy or human";
  Regulation r{"somta", "SOM-TA 4.4.2 injury tolerances (DOT/FAA/CT-86/25)", {}, ClipDefinition::Cumulative,
               DummySize::Hybrid3Male50};
  const std::string d = "SOM-TA digest §6.6, ";
  auto& q = r.requirements;
  q.push_back(criterion_row({"hic", "4.4.2.1", "HIC", 1000.0, d + "eq. 103"}, "hic", atd));
  q.push_back(criterion_row({"head-si", "4.4.2.1", "Head severity index (frontal impact; 1500 for distributed loading)",
                             1000.0, d + "eq. 102, reference 19"},
                            "head_si", atd));
  q.push_back(criterion_row({"chest-3ms", "4.4.2.2", "Chest resultant acceleration beyond 3 ms", 60.0 * kG,
                             d + "4.4.2.2 (the FMVSS 208 criterion as SOM-TA quotes it)"},
                            "chest_a3ms", atd));
  q.push_back(criterion_row({"chest-si", "4.4.2.2", "Chest severity index", 1000.0, d + "4.4.2.2"}, "chest_si", atd));
  q.push_back(criterion_row({"neck-flexion", "4.4.2.3", "Neck flexion moment, 1,700 in-lb", 1700.0 * kInLb,
                             d + "4.4.2.3 (cadaver tolerance, references 20-21)"},
                            "neck_flexion", atd));
  q.push_back(criterion_row({"neck-extension", "4.4.2.3", "Neck extension moment, 500 in-lb", 500.0 * kInLb,
                             d + "4.4.2.3 (the OCR reads \"500 in.-lb ft-lb\"; in-lb taken)"},
                            "neck_extension", atd));
  q.push_back(criterion_row({"lumbar", "4.4.2.3", "Lumbar load (reported: SOM-TA had no tolerance)", std::nullopt,
                             d + "4.4.2.3 (\"lumbar tolerance was not yet established\")"},
                            "lumbar_load", atd));
  q.push_back(criterion_row({"dri", "4.4.2.3", "Dynamic response index (reported: no limit given)", std::nullopt,
                             d + "eqs. 104-105"},
                            "dri", atd));
  q.push_back(criterion_row({"femur-left", "4.4.2.4", "Left femur axial compression", 2250.0 * kLb, d + "4.4.2.4"},
                            "femur_left", atd));
  q.push_back(criterion_row({"femur-right", "4.4.2.4", "Right femur axial compression", 2250.0 * kLb, d + "4.4.2.4"},
                            "femur_right", atd));
  return cited(r, "SOM-TA ");
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

}  // namespace

const Requirement* Regulation::find(std::string_view criterion) const {
  for (const Requirement& r : requirements)
    if (r.judges == Judges::Criterion && r.check == criterion) return &r;
  return nullptr;
}

std::vector<const Requirement*> Regulation::paragraph(std::string_view key_or_paragraph) const {
  std::vector<const Requirement*> out;
  for (const Requirement& r : requirements)
    if (r.key == key_or_paragraph) return {&r};
  for (const Requirement& r : requirements)
    if (r.paragraph == key_or_paragraph) out.push_back(&r);
  return out;
}

const std::vector<Regulation>& regulations() {
  static const std::vector<Regulation> all = {
      part_25(),
      like_part_27("23", "The seating system restrains the ATD (no seat member breaks)"),
      like_part_27("27", "The seating device system stays intact (no seat member breaks)"),
      like_part_27("29", "The seating device system stays intact (no seat member breaks)"),
      military(false),
      military(true),
      fmvss_208(false),
      fmvss_208(true),
      faa_oblique_seat(),
      somta(),
      Regulation{"none", "no regulation (reported only)", {}, ClipDefinition::Cumulative, DummySize::Hybrid3Male50},
  };
  return all;
}

const Regulation& find_regulation(std::string_view name) {
  std::string key = lower(name);
  for (const char* prefix : {"14cfr", "14 cfr ", "cfr", "far", "cs", "far "})
    if (key.rfind(prefix, 0) == 0 && key.size() > std::string_view(prefix).size() &&
        std::isdigit(static_cast<unsigned char>(key[std::string_view(prefix).size()]))) {
      key = key.substr(std::string_view(prefix).size());
      break;
    }
  if (key == "25" || key == "23" || key == "27" || key == "29") key += ".562";
  if (key.size() == 6 && key[2] == '.' && std::isdigit(static_cast<unsigned char>(key[0]))) key = "14cfr" + key;
  for (const Regulation& r : regulations())
    if (r.name == key) return r;
  std::string known;
  for (const Regulation& r : regulations()) known += (known.empty() ? "" : ", ") + r.name;
  throw std::invalid_argument("unknown regulation '" + std::string(name) + "' (known: " + known + ")");
}

std::string requirement_keys(const Regulation& rule) {
  std::string out;
  for (const Requirement& r : rule.requirements) out += (out.empty() ? "" : ", ") + r.key;
  return out.empty() ? "none" : out;
}

}  // namespace sim
