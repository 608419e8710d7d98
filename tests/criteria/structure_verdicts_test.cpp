// sim/criteria/structure_verdicts.h and the margins of sim/core/structure_result.h: a verdict is
// pass only when every member or attachment it covers was checked, fail when one fails, and
// "not assessed" (naming them) when some lack their allowable.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/recording.h"
#include "sim/criteria/regulation.h"
#include "sim/criteria/structure_verdicts.h"

namespace sim {
namespace {

ElementMargin element(int id, double stress, std::optional<double> ultimate, bool elastic = false,
                      std::optional<double> yield = std::nullopt) {
  ElementMargin e;
  e.element = id;
  e.material = "2024-T3";
  e.declared_elastic = elastic;
  e.stress = {stress, 0.01 * id, 0, 0.01, 0.0};
  e.strain = {stress / 72e9, 0.01 * id, 0, 0.01, 0.0};
  e.ultimate = ultimate;
  e.yield = yield;
  e.yield_for_warning = yield;
  return e;
}

StructureResult fe_seat(std::vector<ElementMargin> elements) {
  StructureResult r;
  r.seat = SeatStructure::FiniteElement;
  r.elements = std::move(elements);
  return r;
}

const Regulation& part25() { return find_regulation("14cfr25.562"); }
const Regulation& none() { return find_regulation("none"); }

const Verdict& find(const std::vector<Verdict>& v, const std::string& id) {
  for (const Verdict& x : v)
    if (x.id == id) return x;
  throw std::out_of_range(id);
}

TEST(Margins, MarginOfSafetyIsAllowableOverActualMinusOne) {
  const ElementMargin e = element(1, -300e6, 450e6, false, 350e6);
  EXPECT_DOUBLE_EQ(*e.margin_ultimate(), 450.0 / 300.0 - 1.0);  // compression judged by |σ|
  EXPECT_DOUBLE_EQ(*e.margin_yield(), 350.0 / 300.0 - 1.0);
  EXPECT_FALSE(e.margin_elongation().has_value());  // no elongation given
  EXPECT_DOUBLE_EQ(*e.margin_failure(), *e.margin_ultimate());
  EXPECT_TRUE(std::isinf(*element(2, 0.0, 450e6).margin_ultimate()));  // an unloaded member
  AttachmentLoad a;
  a.peak = 2000.0;
  a.allowable = 3000.0;
  a.fitting_factor = 1.33;
  EXPECT_DOUBLE_EQ(*a.margin(), 3000.0 / (1.33 * 2000.0) - 1.0);
}

TEST(Margins, ElementsSortWorstFirstAndUnassessedLast) {
  const StructureResult r = fe_seat({element(1, 100e6, 400e6), element(2, 390e6, 400e6), element(3, 900e6, std::nullopt),
                                     element(4, 500e6, 400e6)});
  std::vector<int> order;
  for (const ElementMargin* e : by_margin(r)) order.push_back(e->element);
  EXPECT_EQ(order, (std::vector<int>{4, 2, 1, 3}));
}

TEST(StructureVerdicts, AllMembersWithinUltimatePass) {
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({element(1, 100e6, 400e6), element(2, 390e6, 400e6)}), part25(), v, w);
  const Verdict& u = find(v, "seat.members.ultimate");
  ASSERT_TRUE(u.pass.has_value());
  EXPECT_TRUE(*u.pass);
  EXPECT_DOUBLE_EQ(*u.value, 390e6);  // the worst member gives the value, limit, time and place
  EXPECT_DOUBLE_EQ(*u.limit, 400e6);
  EXPECT_DOUBLE_EQ(u.time, 0.02);
  EXPECT_EQ(u.where.rfind("element 2, end i", 0), 0u) << u.where;
  EXPECT_TRUE(w.empty());
}

TEST(StructureVerdicts, OneMemberPastUltimateFailsEvenWithOthersUnassessed) {
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({element(1, 500e6, 400e6), element(2, 100e6, std::nullopt)}), part25(), v, w);
  const Verdict& u = find(v, "seat.members.ultimate");
  EXPECT_EQ(u.pass, std::optional<bool>(false));
  EXPECT_NE(u.note.find("also not assessed: elements 2 have no ultimate strength"), std::string::npos) << u.note;
}

TEST(StructureVerdicts, AMemberWithoutAllowableIsNotAssessedNeverPass) {
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({element(1, 100e6, 400e6), element(7, 100e6, std::nullopt)}), part25(), v, w);
  const Verdict& u = find(v, "seat.members.ultimate");
  EXPECT_FALSE(u.pass.has_value());
  EXPECT_NE(u.note.find("not assessed: elements 7 have no ultimate strength"), std::string::npos) << u.note;
  EXPECT_FALSE(find(v, "seat.members.elongation").pass.has_value());  // no elongation anywhere
  EXPECT_FALSE(find(v, "25.562(c)(7)").pass.has_value());  // no supports listed: nothing was checked
}

TEST(StructureVerdicts, AttachmentsAreJudgedAfterTheirFittingFactor) {
  StructureResult r = fe_seat({});
  AttachmentLoad a;
  a.kind = "support";
  a.name = "node 9";
  a.peak = 10e3;
  a.allowable = 12.5e3;
  r.attachments.push_back(a);
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(r, part25(), v, w);
  EXPECT_EQ(find(v, "25.562(c)(7)").pass, std::optional<bool>(true));  // 10 kN ≤ 12.5 kN
  r.attachments[0].fitting_factor = 1.33;                              // 13.3 kN > 12.5 kN
  v.clear();
  judge_structure(r, part25(), v, w);
  const Verdict& c7 = find(v, "25.562(c)(7)");
  EXPECT_EQ(c7.pass, std::optional<bool>(false));
  EXPECT_DOUBLE_EQ(*c7.value, 13.3e3);
  EXPECT_EQ(c7.requirement, "14 CFR 25.562(c)(7)");
  EXPECT_THROW(find(v, "seat.belt_anchors"), std::out_of_range);  // no anchors: not listed
}

TEST(StructureVerdicts, ARigidSeatCannotBeJudgedForAttachment) {
  StructureResult r;
  r.seat = SeatStructure::Rigid;
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(r, part25(), v, w);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].id, "25.562(c)(7)");
  EXPECT_FALSE(v[0].pass.has_value());
  EXPECT_NE(v[0].note.find("rigid"), std::string::npos);
  v.clear();
  judge_structure(StructureResult{}, part25(), v, w);  // no seat at all: no seat requirement
  EXPECT_TRUE(v.empty());
  judge_structure(r, none(), v, w);  // a rule that does not ask for them: a rigid seat's attachments are not listed
  EXPECT_TRUE(v.empty());
  judge_structure(r, find_regulation("14cfr27.562"), v, w);  // 27.562 numbers them (c)(2)
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].id, "27.562(c)(2)");
  EXPECT_EQ(v[0].requirement, "14 CFR 27.562(c)(2)");
}

// A check the rule does not name keeps its own key; one it names takes the paragraph.
TEST(StructureVerdicts, TheRuleNamesTheChecksItAsksFor) {
  StructureResult r = fe_seat({element(1, 100e6, 400e6)});
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(r, none(), v, w);
  EXPECT_NO_THROW(find(v, "seat.attachments"));
  EXPECT_THROW(find(v, "seat.permanent_set"), std::out_of_range);  // no points and not asked: not listed
  v.clear();
  judge_structure(r, find_regulation("14cfr29.562"), v, w);
  EXPECT_EQ(find(v, "29.562(c)(1)").pass, std::optional<bool>(true));  // the members' ultimate check is (c)(1)
  EXPECT_NO_THROW(find(v, "29.562(c)(2)"));
  EXPECT_EQ(find(v, "29.562(c)(1)").title, "The seating device system stays intact (no seat member breaks)");
}

AbsorberStroke absorber(int element, double peak, std::optional<double> available, bool bottomed = false) {
  return {element, peak, 0.05, available, bottomed};
}

// MIL-S-85510 (troop seat, cabin): at least 12 in of stroke available, and none bottoms.
TEST(StructureVerdicts, AbsorbersAreJudgedForTheStrokeTheyHaveAndTheStrokeTheyUse) {
  const Regulation& troop = find_regulation("mil-s-85510");
  StructureResult r = fe_seat({});
  r.absorbers = {absorber(11, 0.03, 0.254), absorber(12, 0.05, 0.3048)};
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(r, troop, v, w);
  const Verdict& available = find(v, "stroke-available");
  EXPECT_EQ(available.pass, std::optional<bool>(false));  // 10 in < 12 in
  EXPECT_DOUBLE_EQ(*available.value, 0.254);
  EXPECT_DOUBLE_EQ(*available.limit, 12 * 0.0254);
  EXPECT_FALSE(available.higher_is_worse);
  EXPECT_EQ(available.where, "absorber element 11");
  const Verdict& used = find(v, "stroke-used");
  EXPECT_EQ(used.pass, std::optional<bool>(true));
  EXPECT_DOUBLE_EQ(*used.value, 0.05);  // the larger fraction of its stroke: 0.05 / 0.3048 > 0.03 / 0.254
  r.absorbers[0].bottomed = true;
  r.absorbers[0].peak = 0.254;
  r.absorbers[1].available.reset();
  v.clear();
  judge_structure(r, troop, v, w);
  EXPECT_EQ(find(v, "stroke-used").pass, std::optional<bool>(false));  // bottomed
  EXPECT_NE(find(v, "stroke-used").note.find("also not assessed: absorber elements 12"), std::string::npos);
  EXPECT_FALSE(find(v, "stroke-available").pass.has_value() && *find(v, "stroke-available").pass);
  v.clear();
  judge_structure(r, none(), v, w);  // not asked: not listed
  EXPECT_THROW(find(v, "seat.absorber_travel"), std::out_of_range);
}

TEST(StructureVerdicts, AnElasticMemberPastYieldWarnsWithTheRatio) {
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({element(19, 1379e6, std::nullopt, true, 307.5e6), element(2, 300e6, std::nullopt, true, 307.5e6),
                           element(3, 400e6, std::nullopt, false, 307.5e6)}),
                  part25(), v, w);
  ASSERT_EQ(w.size(), 1u);  // element 2 is below yield, element 3 is elastic-plastic (yielding is modelled)
  EXPECT_EQ(w[0].id, "seat.elastic_past_yield");
  EXPECT_EQ(w[0].where, "element 19");
  EXPECT_NEAR(w[0].ratio, 1379.0 / 307.5, 1e-12);
  EXPECT_NE(w[0].message.find("1379 MPa"), std::string::npos) << w[0].message;
}

// A plastic member at 802 MPa against a 655 MPa Ftu with a strain of 0.05 below its 0.10 elongation:
// the curve hardened past what the material carries (the plastic CAMI seat's element 12).
TEST(StructureVerdicts, APlasticMemberPastUltimateBeforeItsElongationWarnsOfItsCurve) {
  ElementMargin past = element(12, 802e6, 655e6, false, 517e6);
  past.elongation = 0.10;
  past.strain.value = 0.05;
  ElementMargin broken = past;  // past its elongation too: it broke, and the margins say so
  broken.element = 13;
  broken.strain.value = 0.12;
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({past, broken, element(14, 600e6, 655e6, false, 517e6)}), part25(), v, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].id, "seat.curve_past_ultimate");
  EXPECT_EQ(w[0].where, "element 12");
  EXPECT_NEAR(w[0].ratio, 802.0 / 655.0, 1e-12);
  EXPECT_EQ(find(v, "seat.members.ultimate").pass, false);  // the warning does not soften the verdict
}

// With a rupture law: no rupture passes, any rupture fails with the first one's numbers; without
// any law the verdict is not listed. Element-end fittings are judged like the attachments.
TEST(StructureVerdicts, RuptureAndFittingVerdicts) {
  StructureResult r = fe_seat({element(1, 100e6, 400e6)});
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(r, part25(), v, w);
  EXPECT_THROW(find(v, "seat.rupture"), std::out_of_range);
  EXPECT_THROW(find(v, "seat.fittings"), std::out_of_range);

  r.breakable_elements = 2;
  AttachmentLoad fitting;
  fitting.kind = "fitting";
  fitting.name = "element 1 end j";
  fitting.peak = 9000.0;
  fitting.allowable = 10000.0;
  fitting.fitting_factor = 1.15;  // 10,350 N > 10,000 N
  r.attachments.push_back(fitting);
  v.clear();
  judge_structure(r, part25(), v, w);
  EXPECT_EQ(find(v, "seat.rupture").pass, true);
  EXPECT_EQ(find(v, "seat.fittings").pass, false);
  EXPECT_NEAR(*find(v, "seat.fittings").value, 10350.0, 1e-9);

  r.ruptures.push_back({1, "j", "fitting", 10350.0, 10000.0, "N", 0.084, Eigen::Vector3d::Zero(), "fitting at element 1 end j"});
  r.ruptures.push_back({2, "i", "stress", 410e6, 400e6, "Pa", 0.090, Eigen::Vector3d::Zero(), "element 2, end i"});
  v.clear();
  judge_structure(r, part25(), v, w);
  const Verdict& broke = find(v, "seat.rupture");
  EXPECT_EQ(broke.pass, false);
  EXPECT_EQ(*broke.value, 10350.0);
  EXPECT_EQ(broke.unit, "N");
  EXPECT_EQ(broke.time, 0.084);
  EXPECT_NE(broke.note.find("2 elements broke"), std::string::npos) << broke.note;
}

// An elastic model past yield cannot decide failure either way: 1.38 GPa in an elastic member is
// not evidence that it broke, nor is the verdict a pass.
TEST(StructureVerdicts, AnElasticMemberPastYieldLeavesTheStrengthVerdictOpen) {
  std::vector<Verdict> v;
  std::vector<ModelWarning> w;
  judge_structure(fe_seat({element(19, 1379e6, 440e6, true, 307.5e6), element(2, 100e6, 440e6, true, 307.5e6)}), part25(), v, w);
  const Verdict& u = find(v, "seat.members.ultimate");
  EXPECT_FALSE(u.pass.has_value());
  EXPECT_NE(u.note.find("elements 19 are declared elastic and passed their yield"), std::string::npos) << u.note;
  EXPECT_DOUBLE_EQ(*u.value, 100e6);  // the credible members still give the worst credible value
  EXPECT_EQ(w.size(), 1u);
  v.clear();
  w.clear();
  judge_structure(fe_seat({element(19, 1379e6, 440e6, false, 307.5e6)}), part25(), v, w);  // elastic-plastic: it does fail
  EXPECT_EQ(find(v, "seat.members.ultimate").pass, std::optional<bool>(false));
}

}  // namespace
}  // namespace sim
