// Tests sim/criteria/judge_requirements.cpp and the requirement tables of regulation.cpp: every
// requirement of a rule gives one verdict per occupant it applies to, in the rule's order, with
// the seat's verdicts at their paragraphs; a requirement without a limit is reported, never a pass.
#include "sim/criteria/judge_requirements.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/core/units.h"
#include "sim/criteria/criterion_catalogue.h"
#include "sim/criteria/structure_verdicts.h"

namespace sim {
namespace {

CriterionResult criterion(const std::string& occupant, const std::string& id, double value) {
  CriterionResult c;
  c.occupant = occupant;
  c.id = id;
  c.value = value;
  c.channel = occupant + "." + id;
  c.t_start = 0.05;
  return c;
}

// Occupant "a" in a harness (two straps and a lap belt), "b" in a lap belt only; an FE seat
// judged by 25.562.
Recording two_occupants() {
  Recording r;
  r.scene.occupants = {{"a", "hybrid3-50th", 77.0}, {"b", "hybrid3-50th", 77.0}};
  r.criteria = {criterion("a", "lumbar_load", 7000.0), criterion("a", "upper_torso_strap_total", 8000.0),
                criterion("a", "lap_belt", 5000.0),    criterion("a", "hic", 500.0),
                criterion("b", "lumbar_load", 5000.0), criterion("b", "lap_belt", 6000.0),
                criterion("b", "femur_left", 3000.0),  criterion("b", "femur_right", 3100.0)};
  StructureResult seat;
  seat.seat = SeatStructure::FiniteElement;
  std::vector<ModelWarning> warnings;
  judge_structure(seat, find_regulation("14cfr25.562"), r.verdicts, warnings);
  return r;
}

const Verdict* find(const Recording& r, const std::string& id) {
  for (const Verdict& v : r.verdicts)
    if (v.id == id) return &v;
  return nullptr;
}

std::vector<std::string> ids(const Recording& r) {
  std::vector<std::string> out;
  for (const Verdict& v : r.verdicts) out.push_back(v.id);
  return out;
}

TEST(JudgeRequirements, EveryParagraphOfTheRuleForEachOccupantItAppliesTo) {
  Recording r = two_occupants();
  const Regulation& rule = find_regulation("14cfr25.562");
  judge_requirements(rule, r);
  EXPECT_EQ(ids(r), (std::vector<std::string>{
                        "a.25.562(c)(1)-dual", "a.25.562(c)(2)", "b.25.562(c)(2)", "a.25.562(c)(3)", "a.25.562(c)(4)",
                        "b.25.562(c)(4)", "a.25.562(c)(5)", "b.25.562(c)(5)", "a.25.562(c)(6)-left", "b.25.562(c)(6)-left",
                        "a.25.562(c)(6)-right", "b.25.562(c)(6)-right", "25.562(c)(7)", "25.562(c)(8)", "seat.members.ultimate",
                        "seat.members.elongation"}));
  const Verdict& lumbar = *find(r, "a.25.562(c)(2)");
  EXPECT_EQ(lumbar.pass, std::optional<bool>(false));  // 7000 N > 1,500 lb = 6672 N
  EXPECT_NEAR(*lumbar.limit, 1500.0 * kPoundForce, 1e-9);
  EXPECT_EQ(lumbar.requirement, "14 CFR 25.562(c)(2)");
  EXPECT_EQ(lumbar.where, "a.lumbar_load");
  EXPECT_DOUBLE_EQ(lumbar.time, 0.05);
  EXPECT_EQ(find(r, "b.25.562(c)(2)")->pass, std::optional<bool>(true));
  EXPECT_EQ(find(r, "a.25.562(c)(1)-dual")->pass, std::optional<bool>(true));  // 8 kN ≤ 2,000 lb
  // What the occupant's channels do not give is not assessed, naming the role.
  const Verdict& femur = *find(r, "a.25.562(c)(6)-left");
  EXPECT_FALSE(femur.pass.has_value());
  EXPECT_FALSE(femur.reported);
  EXPECT_EQ(femur.note, "not assessed: a has no left femur load cell channel to give femur_left");
  EXPECT_EQ(find(r, "b.25.562(c)(6)-right")->pass, std::optional<bool>(true));
  // A belt-position paragraph without the occupant file's zone: not assessed, saying what is missing.
  EXPECT_EQ(find(r, "a.25.562(c)(3)")->note,
            "not assessed: a has no upper torso strap position on the shoulder (the occupant file's "
            "belt_zones.shoulder) channel to give upper_torso_strap_on_shoulder");
  // The seat's attachment verdict sits at (c)(7), titled by the rule.
  EXPECT_EQ(find(r, "25.562(c)(7)")->title, "The seat stays attached at all points of attachment");
  EXPECT_EQ(overall_verdict(r), "fail");
  // b has no upper torso strap: (c)(1) and (c)(3) do not apply to b, and say so (a's (c)(1) is
  // judged by its dual-strap row).
  EXPECT_EQ(not_applicable(rule, r), (std::vector<std::string>{"b: 25.562(c)(1), 25.562(c)(3) (no upper torso strap)"}));
  Recording three = r;
  three.scene.occupants.push_back({"c", "hybrid3-50th", 77.0});
  three.criteria.push_back(criterion("c", "lap_belt", 1.0));
  EXPECT_EQ(not_applicable(rule, three), (std::vector<std::string>{"b, c: 25.562(c)(1), 25.562(c)(3) (no upper torso strap)"}));
}

// 25.562(c)(3), (c)(4) on the least margin of the belts on their zones: on the zone passes; off it,
// in a frictionless belt model whose slide bounds the real one from above, is not assessed (the
// note says why), never a fail the model cannot show.
TEST(JudgeRequirements, BeltPositionPassesOnItsZoneAndIsNotAssessedOffIt) {
  Recording r;
  r.scene.occupants = {{"a", "hybrid3-50th", 77.0}};
  r.criteria = {criterion("a", "upper_torso_strap", 5000.0), criterion("a", "lap_belt", 5000.0),
                criterion("a", "upper_torso_strap_on_shoulder", 0.012), criterion("a", "lap_belt_on_pelvis", -0.03)};
  judge_requirements(find_regulation("14cfr25.562"), r);
  const Verdict& strap = *find(r, "a.25.562(c)(3)");
  EXPECT_EQ(strap.pass, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(*strap.value, 0.012);
  EXPECT_EQ(*strap.limit, 0.0);
  EXPECT_FALSE(strap.higher_is_worse);
  EXPECT_EQ(strap.unit, "m");
  EXPECT_DOUBLE_EQ(strap.time, 0.05);
  const Verdict& lap = *find(r, "a.25.562(c)(4)");
  EXPECT_FALSE(lap.pass.has_value());
  EXPECT_DOUBLE_EQ(*lap.value, -0.03);
  EXPECT_EQ(lap.note.rfind("not assessed: the belt slides over a frictionless body", 0), 0u) << lap.note;
}

// A requirement without a limit is reported: it is listed with its value, it is neither a pass
// nor "not assessed", and a run judged by nothing else is "reported", not a pass.
TEST(JudgeRequirements, ACriterionWithoutALimitIsReportedNotPassed) {
  Recording r;
  r.scene.occupants = {{"trooper", "somta-part572-50th-3d", 75.0}};
  r.criteria = {criterion("trooper", "dri", 14.2)};
  Regulation rule = find_regulation("none");
  rule.requirements.push_back(*find_regulation("mil-s-85510").find("dri"));
  judge_requirements(rule, r);
  ASSERT_EQ(r.verdicts.size(), 1u);
  const Verdict& v = r.verdicts[0];
  EXPECT_EQ(v.id, "trooper.dri");
  EXPECT_TRUE(v.reported);
  EXPECT_FALSE(v.pass.has_value());
  EXPECT_DOUBLE_EQ(*v.value, 14.2);
  EXPECT_EQ(verdict_word(v), "reported");
  const VerdictCounts n = count_verdicts(r.verdicts);
  EXPECT_EQ(n.passed, 0);
  EXPECT_EQ(n.not_assessed, 0);
  EXPECT_EQ(n.reported, 1);
  EXPECT_EQ(overall_verdict(r), "reported");
  Verdict met;  // one requirement met beside it makes a pass; the reported one does not hold it up
  met.id = "x";
  met.pass = true;
  r.verdicts.push_back(met);
  EXPECT_EQ(overall_verdict(r), "pass");
  Verdict open;
  open.id = "y";
  r.verdicts.push_back(open);
  EXPECT_EQ(overall_verdict(r), "incomplete");
}

// The tables as data: keys unique in their rule, every criterion row names a catalogued
// criterion and carries its unit, every seat row a check judge_structure makes, every row a
// title, citation and source; the paragraphs of (c) are all there.
TEST(RequirementTables, RowsAreWellFormed) {
  for (const Regulation& rule : regulations()) {
    std::vector<std::string> keys;
    for (const Requirement& q : rule.requirements) {
      SCOPED_TRACE(rule.name + " " + q.key);
      EXPECT_EQ(std::count(keys.begin(), keys.end(), q.key), 0);
      keys.push_back(q.key);
      EXPECT_FALSE(q.title.empty());
      EXPECT_FALSE(q.source.empty());
      EXPECT_EQ(q.citation.rfind(q.paragraph), q.citation.size() - q.paragraph.size());
      if (q.judges == Judges::Criterion) {
        const CriterionInfo* info = find_criterion(q.check);
        ASSERT_NE(info, nullptr);
        EXPECT_EQ(q.unit, info->unit);
        EXPECT_EQ(q.higher_is_worse, info->higher_is_worse);
        EXPECT_FALSE(q.atd.empty());
      } else if (q.judges == Judges::Seat) {
        EXPECT_EQ(std::count(seat_check_keys().begin(), seat_check_keys().end(), q.check), 1);
      } else {
        EXPECT_FALSE(q.limit.has_value());
      }
    }
  }
  auto paragraphs = [](const char* name) {
    std::vector<std::string> out;
    for (const Requirement& q : find_regulation(name).requirements)
      if (out.empty() || out.back() != q.paragraph) out.push_back(q.paragraph);
    return out;
  };
  EXPECT_EQ(paragraphs("14cfr25.562"), (std::vector<std::string>{"25.562(c)(1)", "25.562(c)(2)", "25.562(c)(3)",
                                                                  "25.562(c)(4)", "25.562(c)(5)", "25.562(c)(6)",
                                                                  "25.562(c)(7)", "25.562(c)(8)"}));
  for (const char* part : {"23", "27", "29"}) {
    std::vector<std::string> want;
    for (int k = 1; k <= 7; ++k) want.push_back(std::string(part) + ".562(c)(" + std::to_string(k) + ")");
    EXPECT_EQ(paragraphs(("14cfr" + std::string(part) + ".562").c_str()), want) << part;
  }
}

// docs/criteria.md prints every rule's table: each row's key under its rule's heading.
TEST(RequirementTables, DocsListEveryRow) {
  std::ifstream in(std::string(SEATSIM_SOURCE_DIR) + "/docs/criteria.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const Regulation& rule : regulations()) {
    if (rule.requirements.empty()) continue;
    const size_t at = doc.find("#### `" + rule.name + "`");
    ASSERT_NE(at, std::string::npos) << rule.name;
    const size_t end = doc.find("\n#", at + 1);
    for (const Requirement& q : rule.requirements)
      EXPECT_NE(doc.substr(at, end - at).find("| `" + q.key + "` |"), std::string::npos) << rule.name << " " << q.key;
  }
}

TEST(RequirementTables, LimitsInTheRulesOwnUnits) {
  const Regulation& p27 = find_regulation("27.562");
  EXPECT_NEAR(*p27.paragraph("27.562(c)(7)")[0]->limit, 1500.0 * 4.4482216152605, 1e-9);
  EXPECT_EQ(p27.paragraph("27.562(c)(6)").size(), 2u);  // one strap, two straps
  const Regulation& troop = find_regulation("mil-s-85510");
  EXPECT_NEAR(*troop.find("seat_pan_accel_z")->limit, 14.5 * 9.80665, 1e-12);
  EXPECT_NEAR(*troop.paragraph("stroke-available")[0]->limit, 0.3048, 1e-15);  // 12 in, cabin
  EXPECT_NEAR(*find_regulation("mil-s-58095a").paragraph("stroke-available")[0]->limit, 0.1524, 1e-15);  // 6 in, cockpit
  const Regulation& somta = find_regulation("somta");
  EXPECT_NEAR(*somta.find("neck_flexion")->limit, 1700.0 * 4.4482216152605 * 0.0254, 1e-9);  // 192.1 N·m
  EXPECT_NEAR(*somta.find("neck_extension")->limit, 500.0 * 4.4482216152605 * 0.0254, 1e-9);  // 56.5 N·m
  EXPECT_FALSE(somta.find("dri")->limit.has_value());
  const Regulation& oblique = find_regulation("faa-oblique-seat");
  EXPECT_NEAR(*oblique.find("lumbar_tension")->limit, 1200.0 * 4.4482216152605, 1e-9);
  EXPECT_DOUBLE_EQ(*oblique.find("neck_tension")->limit, 4170.0);
  EXPECT_TRUE(find_regulation("none").requirements.empty());
}

}  // namespace
}  // namespace sim
