#include "sim/criteria/judge_requirements.h"

#include <algorithm>

#include "sim/criteria/criterion_catalogue.h"

namespace sim {
namespace {

const CriterionResult* criterion(const Recording& rec, const std::string& occupant, const std::string& id) {
  for (const CriterionResult& c : rec.criteria)
    if (c.occupant == occupant && c.id == id) return &c;
  return nullptr;
}

bool has_lap_belt(const Recording& rec, const std::string& occupant) {
  return std::any_of(rec.criteria.begin(), rec.criteria.end(), [&](const CriterionResult& c) {
    return c.occupant == occupant && c.id.rfind("lap_belt", 0) == 0;
  });
}

// Whether the requirement applies to the occupant at all, read from what its restraint gave.
bool applies(const Requirement& r, const Recording& rec, const std::string& occupant) {
  const bool one = criterion(rec, occupant, "upper_torso_strap"), two = criterion(rec, occupant, "upper_torso_strap_total");
  switch (r.applies) {
    case Applies::Always: return true;
    case Applies::OneUpperTorsoStrap: return one;
    case Applies::TwoUpperTorsoStraps: return two;
    case Applies::UpperTorsoStraps: return one || two;
    case Applies::LapBelt: return has_lap_belt(rec, occupant);
  }
  return true;
}

const char* condition_text(Applies a) {
  switch (a) {
    case Applies::Always: return "";
    case Applies::OneUpperTorsoStrap:
    case Applies::TwoUpperTorsoStraps:
    case Applies::UpperTorsoStraps: return "no upper torso strap";
    case Applies::LapBelt: return "no lap belt";
  }
  return "";
}

Verdict occupant_verdict(const Requirement& r, const std::string& occupant) {
  Verdict v;
  v.id = occupant + "." + r.key;
  v.requirement = r.citation;
  v.title = r.title;
  v.unit = r.unit;
  v.limit = r.limit;
  v.higher_is_worse = r.higher_is_worse;
  v.source = r.source;
  v.where = occupant;
  return v;
}

Verdict criterion_verdict(const Requirement& r, const Recording& rec, const std::string& occupant) {
  Verdict v = occupant_verdict(r, occupant);
  v.reported = !r.limit;
  const CriterionResult* c = criterion(rec, occupant, r.check);
  if (!c) {
    const CriterionInfo* info = find_criterion(r.check);
    v.note = std::string(v.reported ? "not computed: " : "not assessed: ") + occupant + " has no " +
             (info ? role_text(*info) : r.check) + " channel to give " + r.check;
    return v;
  }
  v.value = c->value;
  v.time = c->t_start;
  v.where = c->channel;
  if (v.reported) {
    v.note = "reported: the requirement sets no limit";
    return v;
  }
  v.pass = r.higher_is_worse ? c->value <= *r.limit : c->value >= *r.limit;
  const CriterionInfo* info = find_criterion(r.check);
  if (!*v.pass && info && !info->pass_only_why.empty()) {
    v.pass.reset();
    v.note = "not assessed: " + std::string(info->pass_only_why);
  }
  return v;
}

Verdict open_verdict(const Requirement& r, const std::string& occupant) {
  Verdict v = occupant_verdict(r, occupant);
  v.note = "not assessed: seatsim does not model " + r.check;
  return v;
}

}  // namespace

void judge_requirements(const Regulation& rule, Recording& rec) {
  std::vector<Verdict> seat = std::move(rec.verdicts), out;
  for (const Requirement& r : rule.requirements) {
    if (r.judges == Judges::Seat) {
      const auto it = std::find_if(seat.begin(), seat.end(), [&](const Verdict& v) { return v.id == r.key; });
      if (it != seat.end()) {
        out.push_back(std::move(*it));
        seat.erase(it);
      }
      continue;
    }
    for (const OccupantInfo& o : rec.scene.occupants) {
      if (!applies(r, rec, o.name)) continue;
      out.push_back(r.judges == Judges::Criterion ? criterion_verdict(r, rec, o.name) : open_verdict(r, o.name));
    }
  }
  for (Verdict& v : seat) out.push_back(std::move(v));
  rec.verdicts = std::move(out);
}

std::vector<std::string> not_applicable(const Regulation& rule, const Recording& rec) {
  // Per occupant, the paragraphs none of whose rows apply, each with why: "25.562(c)(1),
  // 25.562(c)(3) (no upper torso strap)"; occupants with the same list share one entry.
  std::vector<std::pair<std::string, std::string>> lists;  // (occupants, paragraphs)
  for (const OccupantInfo& o : rec.scene.occupants) {
    std::vector<std::pair<std::string, std::string>> off;  // (paragraph, why)
    for (const Requirement& r : rule.requirements) {
      if (r.judges == Judges::Seat || applies(r, rec, o.name)) continue;
      const bool some_row_applies = std::any_of(rule.requirements.begin(), rule.requirements.end(), [&](const Requirement& q) {
        return q.paragraph == r.paragraph && q.judges != Judges::Seat && applies(q, rec, o.name);
      });
      const std::pair<std::string, std::string> entry{r.paragraph, condition_text(r.applies)};
      if (!some_row_applies && std::find(off.begin(), off.end(), entry) == off.end()) off.push_back(entry);
    }
    std::string text;
    for (size_t i = 0; i < off.size(); ++i) {
      const bool last_of_reason = i + 1 == off.size() || off[i + 1].second != off[i].second;
      text += (i ? ", " : "") + off[i].first + (last_of_reason ? " (" + off[i].second + ")" : "");
    }
    if (text.empty()) continue;
    auto same = std::find_if(lists.begin(), lists.end(), [&](const auto& l) { return l.second == text; });
    if (same != lists.end()) same->first += ", " + o.name;
    else lists.emplace_back(o.name, text);
  }
  std::vector<std::string> out;
  for (const auto& [who, what] : lists) out.push_back(who + ": " + what);
  return out;
}

}  // namespace sim
