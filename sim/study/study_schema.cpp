// The seatsim study file (docs/studies.md). Every key is listed here; docs/study.schema.json and
// docs/study-keys.md are generated from this file.
#include "sim/study/study_schema.h"

#include "sim/deck/schema_builder.h"

namespace sim::study {
namespace {

using namespace deck::schema_builder;
using deck::Kind;
using deck::Schema;

const Schema& normal_schema() {
  static const Schema s{"normal", "A normal distribution (Monte-Carlo scatter), in the deck's unit for the key.",
      {number("mean", "Mean.").req(), number("sd", "Standard deviation.").req().gt0()}};
  return s;
}

const Schema& uniform_schema() {
  static const Schema s{"uniform", "A uniform distribution on [lo, hi] (Monte-Carlo scatter), in the deck's unit for the key.",
      {number("lo", "Lower end.").req(), number("hi", "Upper end (above lo).").req()}};
  return s;
}

const Schema& factor_schema() {
  static const Schema s{"factor", "A deck value varied by the study. Give exactly one of levels, range, normal, uniform, "
      "as the design needs (docs/studies.md).",
      {str("key", "Deck key path, as `seatsim run --set` takes it (occupants.0.position.pelvis, seat.materials.1.E).").req(),
       str("name", "Column name in study.csv and study.json (default: the key path).").ident(),
       str("unit", "The unit of the factor's numbers, for the study report's axes (default: the unit the levels "
           "are written with)."),
       list_of("levels", Kind::String, Q::Dimensionless, "full_factorial, one_at_a_time: the values, each written as "
               "the deck would write it (a number in the deck's unit, or a string with a unit)."),
       list_of("range", Kind::Number, Q::Dimensionless, "latin_hypercube, central_composite: [lo, hi], plain numbers in "
               "the deck's unit for the key."),
       map("normal", normal_schema(), "monte_carlo: a normal scatter."),
       map("uniform", uniform_schema(), "monte_carlo: a uniform scatter.")}};
  return s;
}

const Schema& floor_warp_schema() {
  static const Schema s{"floor_warp", "certification_matrix: the floor deformation of 25.562(b)(3), as one deck key "
      "and its value for each state (a whole mapping may be given, as `--set` takes it).",
      {str("key", "Deck key path set by the warp (seat.supports.0: a support's fixity and prescribed motion).").req(),
       str("level", "The value for no deformation (Test 1).").req(),
       str("left", "The value with the left side's rail deformed (Test 2).").req(),
       str("right", "The value with the right side's rail deformed (Test 2).").req()}};
  return s;
}

const Schema& design_schema() {
  static const Schema s{"design", "Where the points go.",
      {enm("type", {"full_factorial", "one_at_a_time", "latin_hypercube", "central_composite", "monte_carlo",
                   "certification_matrix"},
           "full_factorial: every combination of levels; one_at_a_time: the base deck, then each factor's levels with "
           "the others as the deck has them; latin_hypercube: `points` points, one in each of `points` equal strata "
           "of every range; central_composite: face-centred, 2^k corners, 2k axial points and the centre of the "
           "ranges; monte_carlo: `points` draws from the distributions; certification_matrix: every test `rule` "
           "requires (25.562: Test 1, and Test 2 with the floor warped left or right and the seat yawed left or "
           "right) crossed with every combination of the factors' levels.").req(),
       integer("points", "latin_hypercube, monte_carlo: the number of points.").range(1, 100000),
       integer("seed", "latin_hypercube, monte_carlo: the random seed (std::mt19937_64); the same seed gives the "
               "same points on every platform.").def("1").range(0, 9.0e15),
       str("rule", "certification_matrix: the rule whose tests are run (25.562)."),
       str("test_key", "certification_matrix: the deck key naming the pulse standard (far25.562-test1 or -test2).")
           .def("pulse.standard.name"),
       str("yaw_key", "certification_matrix: the deck key of Test 2's yaw side (false: left, true: right).")
           .def("pulse.standard.yaw_right"),
       map("floor_warp", floor_warp_schema(), "certification_matrix: the floor deformation of each side.")}};
  return s;
}

const Schema& response_schema() {
  static const Schema s{"response", "A number read from each point's outputs. Give one of channel, criterion, "
      "verdict, summary.",
      {str("name", "Column name in study.csv and study.json.").req().ident(),
       str("channel", "A recorded channel (channels/*.csv column name without the unit), reduced by `measure`."),
       enm("measure", {"max", "min", "peak", "final"}, "channel: max, min, peak (the value of largest magnitude, "
           "with its sign) or final (the last sample).").def("max"),
       str("criterion", "A criterion id of summary.json occupants[].criteria (e.g. lumbar_load)."),
       str("occupant", "criterion: the occupant's name (default: the first that has the criterion)."),
       str("verdict", "A requirement id of summary.json verdicts."),
       str("field", "criterion, verdict: the key read from its summary.json entry (value, margin, limit, pass).").def("value"),
       str("summary", "A JSON pointer into summary.json (/occupants/0/mass_kg, /run/steps)."),
       str("unit", "The response's unit, for the study report's axes (default: the channel's or the summary "
           "entry's SI unit).")}};
  return s;
}

}  // namespace

const Schema& study_schema() {
  static const Schema s{"study", "A seatsim design study: a base deck, factors, a design and responses.",
      {str("title", "What the study is for."),
       str("base", "The deck every point starts from, relative to the study file.").req(),
       list("factors", factor_schema(), "The deck values varied.").req(),
       map("design", design_schema(), "Where the points go.").req(),
       list("responses", response_schema(), "What is read from each point.").req()}};
  return s;
}

}  // namespace sim::study
