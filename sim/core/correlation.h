#pragma once
// Test data carried into a Recording for overlay and rating: ISO/TS 18571, Sprague–Geers, peaks
// and a corridor, judged against thresholds (docs/test-comparison.md).
#include <optional>
#include <string>
#include <vector>

namespace sim {

// ISO/TS 18571 sub-scores and overall rating, each in [0, 1].
struct CorrelationRating {
  double corridor = 0.0;   // Z
  double phase = 0.0;      // E_P
  double magnitude = 0.0;  // E_M
  double slope = 0.0;      // E_S
  double overall = 0.0;    // R
  std::string grade;       // "excellent" (R > 0.94), "good" (> 0.8), "fair" (> 0.58), "poor"
  // How it was formed (provenance): the interval both curves were resampled over, its step, and
  // the largest time shift the phase search could try (ε_P·N samples).
  double t_start = 0.0;    // s
  double t_end = 0.0;      // s
  double step = 0.0;       // s
  double max_shift = 0.0;  // s
};

// Sprague–Geers magnitude, phase and combined errors (sim/testdata/sprague_geers.h).
struct SpragueGeers {
  double magnitude = 0.0;  // M: 0 for equal size, 0.3 for 1.3 × the test, −1 for zero
  double phase = 0.0;      // P in [0, 1]: 0 in phase, 0.5 for orthogonal curves
  double combined = 0.0;   // C = sqrt(M² + P²)
};

// The largest |value| of the test and of the simulation over the compared times, signed, and when.
struct PeakComparison {
  double test = 0.0, test_time = 0.0;  // SI, s
  double sim = 0.0, sim_time = 0.0;
  double difference() const;                                     // (sim − test) / |test|, 1
  double time_difference() const { return sim_time - test_time; }  // s
};

// What a test channel must meet to be called valid; unset: not judged (docs/test-comparison.md
// gives the defaults and their sources). Fractions are of 1 (0.4 = 40 %).
struct ValidationThresholds {
  std::optional<double> min_rating = 0.8;          // ISO/TS 18571 R > it ("good", ISO/TS 18571 Table 2)
  std::optional<double> max_sg_magnitude = 0.4;    // |M| ≤ it (NCHRP Web-Only Document 179)
  std::optional<double> max_sg_phase = 0.4;        // P ≤ it (the same)
  std::optional<double> max_sg_combined;           // C ≤ it
  std::optional<double> max_peak_difference;       // |peak difference| ≤ it, of the test's peak
  std::optional<double> max_peak_time_difference;  // |time-of-peak difference| ≤ it, s
  std::optional<double> corridor;                  // every sample within ± it × |test peak| of the test
};

// One threshold judged.
struct ValidationCheck {
  std::string metric;           // "R", "SG M", "SG P", "SG C", "peak", "peak time", "corridor"
  std::optional<double> value;  // empty: the metric could not be formed (the reason in TestOverlay)
  double limit = 0.0;
  bool at_least = false;        // the value must exceed the limit (R); otherwise |value| ≤ limit
  std::string unit = "1";       // "1" or "s"
  std::string status;           // "pass", "fail", "not assessed"
};

// One measured channel mapped onto a simulated one.
struct TestOverlay {
  std::string sim_channel;   // Channel::name it is compared with
  std::string test_channel;  // e.g. ISO-MME code "10HEAD0000H3ACRA" or a CSV column
  std::string source;        // file it came from (name without folder)
  std::string unit;          // SI unit of values
  std::vector<double> time;  // s
  std::vector<double> values;
  std::optional<CorrelationRating> rating;
  std::string not_rated;     // why rating is empty when one was tried and cannot be formed (ISO/TS 18571
                             // "not rated" reason)
  std::optional<SpragueGeers> sprague_geers;
  std::string sg_not_rated;  // why sprague_geers is empty
  std::optional<PeakComparison> peak;
  std::optional<double> corridor_deviation;  // max |sim − test| / |test peak|, 1
  ValidationThresholds thresholds;
  std::vector<ValidationCheck> checks;
  std::string verdict;       // "pass", "fail", "incomplete" (a check lacked its metric), "reported" (none)
  std::string source_sha256;  // SHA-256 of the source file's bytes (provenance)
  // The class test and simulation were both filtered at before they were plotted and rated; unset:
  // both unfiltered. cfc_source says who named it: "deck" (the mapping), "test file" (the
  // ISO-MME channel's own class), or "none named".
  std::optional<int> cfc;
  std::string cfc_source = "none named";
  std::vector<double> sim_values;  // the simulated channel as compared (at cfc), on the run's time base; filled when rated
  bool cross_plot = false;         // the mapping asked for a cross plot (simulation against test) in the report
};

// The verdict of a run's test comparison: "fail" when a channel failed, else "incomplete" when
// one was incomplete, else "pass" when one passed, else "reported" (nothing judged or no test).
std::string validation_verdict(const std::vector<TestOverlay>& overlays);

}  // namespace sim
