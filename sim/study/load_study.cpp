#include "sim/study/load_study.h"

#include "sim/core/error.h"
#include "sim/deck/value.h"
#include "sim/study/certification_matrix.h"
#include "sim/study/study_schema.h"

namespace sim::study {
namespace {

using deck::Value;

DesignType design_type(const std::string& name) {
  if (name == "one_at_a_time") return DesignType::OneAtATime;
  if (name == "latin_hypercube") return DesignType::LatinHypercube;
  if (name == "central_composite") return DesignType::CentralComposite;
  if (name == "monte_carlo") return DesignType::MonteCarlo;
  if (name == "certification_matrix") return DesignType::CertificationMatrix;
  return DesignType::FullFactorial;
}

// What a factor must give for the design: levels, a range or a distribution, and nothing else.
const char* needed_by(DesignType type) {
  switch (type) {
    case DesignType::FullFactorial:
    case DesignType::OneAtATime:
    case DesignType::CertificationMatrix: return "levels";
    case DesignType::LatinHypercube:
    case DesignType::CentralComposite: return "range";
    case DesignType::MonteCarlo: return "normal or uniform";
  }
  return "";
}

Factor read_factor(const Value& v, DesignType type, const std::string& design_name) {
  Factor f;
  f.key = v["key"].text();
  f.name = v["name"].present() ? v["name"].text() : f.key;
  f.unit = v["unit"].present() ? v["unit"].text() : "";
  int given = 0;
  for (const char* k : {"levels", "range", "normal", "uniform"}) given += v[k].present();
  const std::string needs = needed_by(type);
  const bool fits = given == 1 && (needs == "levels"  ? v["levels"].present()
                                   : needs == "range" ? v["range"].present()
                                                      : v["normal"].present() || v["uniform"].present());
  if (!fits) v.fail("a factor of a " + design_name + " design needs " + needs + " (and only that)");
  for (const Value& level : v["levels"].items()) f.levels.push_back(level.text());
  if (v["levels"].present() && f.levels.empty()) v["levels"].fail("expected at least one level, found none");
  if (const Value r = v["range"]; r.present()) {
    const std::vector<Value> ends = r.items();
    if (ends.size() != 2) r.fail("expected [lo, hi], found " + std::to_string(ends.size()) + " number(s)");
    if (!(ends[0].number() < ends[1].number()))
      r.fail("expected [lo, hi] with lo < hi, found [" + ends[0].text() + ", " + ends[1].text() + "]");
    f.range = {ends[0].number(), ends[1].number()};
  }
  if (const Value n = v["normal"]; n.present()) f.distribution = {Distribution::Kind::Normal, n["mean"].number(), n["sd"].number()};
  if (const Value u = v["uniform"]; u.present()) {
    if (!(u["lo"].number() < u["hi"].number())) u["hi"].fail("expected hi above lo");
    f.distribution = {Distribution::Kind::Uniform, u["lo"].number(), u["hi"].number()};
  }
  return f;
}

Response read_response(const Value& v) {
  Response r;
  r.name = v["name"].text();
  int given = 0;
  for (const auto& [key, source] : {std::pair{"channel", Response::Source::Channel}, {"criterion", Response::Source::Criterion},
                                    {"verdict", Response::Source::Verdict}, {"summary", Response::Source::Summary}})
    if (v[key].present()) ++given, r.source = source, r.what = v[key].text();
  if (given != 1) v.fail("a response needs exactly one of channel, criterion, verdict, summary");
  if (r.source == Response::Source::Summary && !r.what.starts_with("/"))
    v["summary"].fail("expected a JSON pointer (starting with '/'), found '" + r.what + "'");
  r.measure = v["measure"].choice();
  r.field = v["field"].text();
  r.occupant = v["occupant"].present() ? v["occupant"].text() : "";
  r.unit = v["unit"].present() ? v["unit"].text() : "";
  return r;
}

// certification_matrix: the rule, the keys its tests set, and the rule's factors put first.
void read_matrix(const Value& design, StudySpec* spec) {
  Design& d = spec->design;
  if (!design["rule"].present()) design.fail("a certification_matrix design needs rule");
  d.rule = design["rule"].text();
  if (!known_rule(d.rule)) design["rule"].fail("expected a rule the certification matrix knows (25.562), found '" + d.rule + "'");
  if (!design["floor_warp"].present()) design.fail("a certification_matrix design needs floor_warp");
  const Value w = design["floor_warp"];
  d.floor_warp = {w["key"].text(), w["level"].text(), w["left"].text(), w["right"].text()};
  if (design["test_key"].present()) d.test_key = design["test_key"].text();
  if (design["yaw_key"].present()) d.yaw_key = design["yaw_key"].text();
  std::vector<Factor> rule = rule_factors(d);
  d.rule_factors = rule.size();
  spec->factors.insert(spec->factors.begin(), rule.begin(), rule.end());
}

}  // namespace

StudySpec load_study(const std::filesystem::path& path) {
  deck::LoadContext context;
  std::filesystem::path resolved;
  const YAML::Node root = context.load(path, {}, {path.string(), 0, 0}, "", &resolved);
  if (!root.IsMap())
    throw InputError({resolved.string(), 1, 1}, "", "expected a study (a mapping with base, factors, design, responses)");
  const Value study = Value::root(root, resolved, study_schema(), UnitSystem::SI, &context);
  deck::validate(study);

  StudySpec spec;
  spec.file = resolved;
  spec.title = study["title"].present() ? study["title"].text() : "";
  spec.base = (resolved.parent_path() / study["base"].text()).lexically_normal();
  const Value design = study["design"];
  spec.design.type = design_type(design["type"].choice());
  const bool sampled = spec.design.type == DesignType::LatinHypercube || spec.design.type == DesignType::MonteCarlo;
  if (sampled && !design["points"].present()) design.fail("a " + design["type"].choice() + " design needs points");
  if (design["points"].present()) spec.design.points = design["points"].integer();
  spec.design.seed = static_cast<unsigned long>(design["seed"].integer());
  for (const Value& f : study["factors"].items()) spec.factors.push_back(read_factor(f, spec.design.type, design["type"].choice()));
  if (spec.design.type == DesignType::CertificationMatrix) read_matrix(design, &spec);
  if (spec.factors.empty()) study["factors"].fail("expected at least one factor, found none");
  for (const Value& r : study["responses"].items()) spec.responses.push_back(read_response(r));
  return spec;
}

}  // namespace sim::study
