#include "sim/solver/requirements_model.h"

#include <algorithm>
#include <cctype>

#include "sim/core/error.h"
#include "sim/criteria/criterion_catalogue.h"

namespace sim::solver {
namespace {

[[noreturn]] void fail(const RequirementSpec& e, const std::string& message) { throw InputError(e.where, e.key_path, message); }

// What the entry names, as the deck wrote it.
std::string named(const RequirementSpec& e) { return e.paragraph.empty() ? e.criterion : e.paragraph; }

void apply(const RequirementSpec& e, Requirement& row) {
  if (e.limit) row.limit = e.limit, row.source = e.source;
  else if (!e.source.empty()) row.source = e.source;
  if (!e.title.empty()) row.title = e.title;
}

Requirement new_requirement(const RequirementSpec& e) {
  const CriterionInfo& info = *find_criterion(e.criterion);
  Requirement r;
  r.key = r.paragraph = e.id;
  r.citation = "the deck" + (e.source.empty() ? std::string() : " (" + e.source + ")");
  std::string what(info.what);
  if (!what.empty()) what[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(what[0])));
  r.title = e.title.empty() ? what : e.title;
  r.judges = Judges::Criterion;
  r.check = e.criterion;
  r.limit = e.limit;
  r.higher_is_worse = info.higher_is_worse;
  r.unit = std::string(info.unit);
  r.atd = "the deck's occupants";
  r.source = e.source.empty() ? "the deck (reported only)" : e.source;
  return r;
}

bool has_key(const Regulation& rule, const std::string& key) {
  return std::any_of(rule.requirements.begin(), rule.requirements.end(), [&](const Requirement& r) { return r.key == key; });
}

// Entry `e` applied to `rule`: the rows it changed or added.
std::vector<Requirement> apply_entry(const RequirementSpec& e, Regulation& rule) {
  std::vector<Requirement> rows;
  if (!e.criterion.empty()) {
    rows.push_back(new_requirement(e));
  } else if (e.rule == rule.name) {  // its own paragraph: the rows take the entry's limit in place
    std::vector<std::string> keys;
    for (const Requirement* r : rule.paragraph(e.paragraph)) keys.push_back(r->key);
    for (Requirement& r : rule.requirements)
      if (std::find(keys.begin(), keys.end(), r.key) != keys.end()) apply(e, r), rows.push_back(r);
    return rows;
  } else {  // another rule's paragraph: its rows are added
    for (const Requirement* r : find_regulation(e.rule).paragraph(e.paragraph)) {
      rows.push_back(*r);
      rows.back().key = e.rule + "/" + r->key;
      apply(e, rows.back());
    }
  }
  for (const Requirement& r : rows)
    if (has_key(rule, r.key))
      fail(e, "expected a requirement not already in the rule (" + requirement_keys(rule) + "), found '" + r.key + "'");
  rule.requirements.insert(rule.requirements.end(), rows.begin(), rows.end());
  return rows;
}

// "has no seat-pan accelerometer channel (give it a seat_pan_node on an fe seat)"
std::string missing_role(const CriterionInfo& info) {
  std::string text = "has no " + role_text(info) + " channel";
  if (info.body == Body::SeatPan) text += " (a seat-pan accelerometer needs a rigid seat place or an fe seat_pan_node)";
  return text;
}

bool has_role(const CriteriaMapping& mapping, const std::string& occupant, const CriterionInfo& info) {
  return std::all_of(info.kinds.begin(), info.kinds.end(), [&](Kind k) {
    return std::any_of(mapping.roles.begin(), mapping.roles.end(), [&](const ChannelRole& r) {
      return r.occupant == occupant && r.body == info.body && r.kind == k;
    });
  });
}

void check_roles(const RequirementSpec& e, const std::vector<Requirement>& rows, const Model& m,
                 const CriteriaMapping& mapping) {
  for (const Requirement& r : rows) {
    if (r.judges != Judges::Criterion || r.applies != Applies::Always) continue;
    const CriterionInfo& info = *find_criterion(r.check);
    if (info.seat) continue;
    for (const OccupantModel& o : m.occupants)
      if (!has_role(mapping, o.name, info))
        fail(e, "expected a requirement the occupants' channels can give: occupant '" + o.name + "' (" + o.model_name +
                    ") " + missing_role(info) + " for " + r.check + ", found '" + named(e) + "'");
  }
}

}  // namespace

Regulation deck_rule(const DeckSpec& deck, const Model& m, const CriteriaMapping& mapping) {
  Regulation rule = find_regulation(deck.regulation);
  for (const RequirementSpec& e : deck.requirements) check_roles(e, apply_entry(e, rule), m, mapping);
  return rule;
}

}  // namespace sim::solver
