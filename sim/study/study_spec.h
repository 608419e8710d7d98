#pragma once
// A design study as plain data (docs/studies.md): a base deck, the factors varied (deck key paths
// given to `seatsim run --set`), the design that places the points, and the responses read from
// each point's ordinary outputs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sim::study {

struct Distribution {
  enum class Kind { Normal, Uniform } kind = Kind::Normal;
  double a = 0.0, b = 0.0;  // normal: mean, sd; uniform: lo, hi
};

struct Factor {
  std::string name;                 // the column name (the key path unless named)
  std::string key;                  // the deck key path, as `--set` takes it
  std::vector<std::string> levels;  // values as a deck writes them ("80 kg", 2.1e11)
  std::vector<std::string> labels;  // how the tables name each level ("Test 1"); empty: the levels
  std::string unit;                 // of its numbers, for the report's axes; empty: the levels' unit
  std::optional<std::pair<double, double>> range;  // [lo, hi] in the deck's unit for the key
  std::optional<Distribution> distribution;
};

enum class DesignType { FullFactorial, OneAtATime, LatinHypercube, CentralComposite, MonteCarlo, CertificationMatrix };

// certification_matrix: the deck values of the floor warp, one `--set` path for all three states.
struct FloorWarp {
  std::string key;                // e.g. seat.supports.0 (a whole support written as a mapping)
  std::string level, left, right; // the values for no warp (Test 1), and the warp of either side
};

struct Design {
  DesignType type = DesignType::FullFactorial;
  long points = 0;    // latin_hypercube, monte_carlo
  unsigned long seed = 1;
  // certification_matrix: the rule's tests as factors the loader puts first (test, floor_warp,
  // yaw: sim/study/certification_matrix.h), and the deck keys they set.
  std::string rule;
  std::string test_key = "pulse.standard.name";
  std::string yaw_key = "pulse.standard.yaw_right";
  FloorWarp floor_warp;
  size_t rule_factors = 0;  // how many of StudySpec::factors the rule made
};

struct Response {
  std::string name;
  enum class Source { Channel, Criterion, Verdict, Summary } source = Source::Summary;
  std::string what;             // channel name, criterion or verdict id, or a JSON pointer into summary.json
  std::string measure = "max";  // channel: max, min, peak (largest magnitude, signed), final
  std::string field = "value";  // criterion, verdict: a key of its entry in summary.json (value, margin, pass)
  std::string occupant;         // criterion: whose (empty: the first that has it)
  std::string unit;             // for the report's axes; empty: the channel's or summary entry's
};

struct StudySpec {
  std::filesystem::path file;  // the study file
  std::string title;
  std::filesystem::path base;  // the deck, resolved against the study file's folder
  std::vector<Factor> factors;
  Design design;
  std::vector<Response> responses;
};

}  // namespace sim::study
