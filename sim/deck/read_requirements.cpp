// criteria.requirements: each entry names a paragraph of a rule, or a criterion to judge, and is
// checked here against the requirement tables (sim/criteria/regulation.h), where the deck still
// knows file, line and column. Whether the occupants' channels can give it is checked when the
// model is built (sim/solver/requirements_model.h).
#include "sim/criteria/criterion_catalogue.h"
#include "sim/criteria/regulation.h"
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

// The quantity a limit in `unit` (an SI unit, as the rule tables write it) is written as.
Quantity quantity_of_unit(const std::string& unit) {
  for (Quantity q : {Quantity::Force, Quantity::Moment, Quantity::Acceleration, Quantity::Length, Quantity::Stress})
    if (unit == quantity_info(q).si_unit) return q;
  return Quantity::Dimensionless;
}

// The rows `paragraph` names in `rule`, or a failure at the key listing what it may name.
std::vector<const Requirement*> rows_of(const Value& at, const Regulation& rule, const std::string& paragraph) {
  std::vector<const Requirement*> rows = rule.paragraph(paragraph);
  if (rows.empty())
    at.fail("expected a paragraph of " + rule.name + " (" + requirement_keys(rule) + "), found '" + paragraph + "'");
  return rows;
}

RequirementSpec read_requirement(const Value& v, const std::string& deck_rule) {
  RequirementSpec r;
  const bool by_paragraph = v["paragraph"].present(), by_criterion = v["criterion"].present();
  if (by_paragraph == by_criterion)
    v.fail(std::string("expected a paragraph (of a rule) or a criterion (a new requirement), found ") +
           (by_paragraph ? "both" : "neither"));
  const Value key = by_paragraph ? v["paragraph"] : v["criterion"];
  r.where = key.where();
  r.key_path = key.path();
  r.title = v["title"].present() ? v["title"].text() : "";
  r.source = v["source"].present() ? v["source"].text() : "";
  Quantity q = Quantity::Dimensionless;
  if (by_paragraph) {
    r.rule = v["rule"].present() ? find_regulation(v["rule"].choice()).name : deck_rule;
    r.paragraph = v["paragraph"].text();
    if (v["id"].present()) v["id"].fail("expected no id with a paragraph (its key is the paragraph's), found '" + v["id"].text() + "'");
    const std::vector<const Requirement*> rows = rows_of(v["paragraph"], find_regulation(r.rule), r.paragraph);
    if (v["limit"].present()) {
      for (const Requirement* row : rows)
        if (row->judges == Judges::NotModelled)
          v["limit"].fail("expected no limit: " + row->key + " is a paragraph seatsim does not model");
      q = quantity_of_unit(rows.front()->unit);
    }
  } else {
    if (v["rule"].present()) v["rule"].fail("expected no rule with a criterion (a rule names paragraphs), found '" + v["rule"].choice() + "'");
    r.criterion = v["criterion"].choice();
    const CriterionInfo* info = find_criterion(r.criterion);
    r.id = v["id"].present() ? v["id"].text() : r.criterion;
    q = info->quantity;
  }
  if (v["limit"].present()) {
    r.limit = v["limit"].child_quantity(v["limit"].node(), q);
    if (r.source.empty()) v["limit"].fail("expected a source beside the limit (where it comes from), found none");
  }
  return r;
}

}  // namespace

std::vector<RequirementSpec> read_requirements(const Value& criteria) {
  std::vector<RequirementSpec> out;
  const std::string rule = find_regulation(criteria["regulation"].choice()).name;
  for (const Value& v : criteria["requirements"].items()) out.push_back(read_requirement(v, rule));
  return out;
}

}  // namespace sim::deck
