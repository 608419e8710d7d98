#include "sim/testdata/validation_checks.h"

#include <cmath>

namespace sim {
namespace {

void add_check(TestOverlay& o, const char* metric, const std::optional<double>& limit, std::optional<double> value,
               bool at_least = false, const char* unit = "1") {
  if (!limit) return;
  ValidationCheck c;
  c.metric = metric;
  c.value = value;
  c.limit = *limit;
  c.at_least = at_least;
  c.unit = unit;
  // R must exceed its limit (ISO's grade boundaries are strict); the errors must not exceed theirs.
  const bool pass = value && (at_least ? *value > *limit : std::abs(*value) <= *limit);
  c.status = !value ? "not assessed" : pass ? "pass" : "fail";
  o.checks.push_back(c);
}

template <class T, class F>
std::optional<double> of(const std::optional<T>& metrics, F get) {
  return metrics ? std::optional<double>(get(*metrics)) : std::nullopt;
}

}  // namespace

void judge_overlay(TestOverlay& o) {
  const ValidationThresholds& t = o.thresholds;
  o.checks.clear();
  add_check(o, "R", t.min_rating, of(o.rating, [](const CorrelationRating& r) { return r.overall; }), true);
  add_check(o, "SG M", t.max_sg_magnitude, of(o.sprague_geers, [](const SpragueGeers& s) { return s.magnitude; }));
  add_check(o, "SG P", t.max_sg_phase, of(o.sprague_geers, [](const SpragueGeers& s) { return s.phase; }));
  add_check(o, "SG C", t.max_sg_combined, of(o.sprague_geers, [](const SpragueGeers& s) { return s.combined; }));
  add_check(o, "peak", t.max_peak_difference, of(o.peak, [](const PeakComparison& p) { return p.difference(); }));
  add_check(o, "peak time", t.max_peak_time_difference,
            of(o.peak, [](const PeakComparison& p) { return p.time_difference(); }), false, "s");
  add_check(o, "corridor", t.corridor, o.corridor_deviation);
  bool any_fail = false, any_missing = false;
  for (const ValidationCheck& c : o.checks) {
    any_fail = any_fail || c.status == "fail";
    any_missing = any_missing || c.status == "not assessed";
  }
  o.verdict = o.checks.empty() ? "reported" : any_fail ? "fail" : any_missing ? "incomplete" : "pass";
}

}  // namespace sim
