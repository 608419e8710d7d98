#pragma once
// What the seat structure went through, against what it may carry: for every beam element its
// worst stress and strain over the run (time, end and section point) beside its material's
// allowables, and for every attachment (a seat support on the floor track, a belt anchor) its peak
// load vector beside its allowable load and fitting factor. Filled by the solver from every
// accepted step (not only the sampled ones); judged by sim/criteria/structure_verdicts.h.
//
// Margin of safety MS = allowable / actual − 1 (MS ≥ 0 holds); for an attachment the actual load
// is multiplied by the fitting factor first (14 CFR 25.625).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sim {

// The worst of one quantity at one section point.
struct SectionPeak {
  double value = 0.0;  // signed, at the peak of |value|: stress Pa (tension positive), strain 1
  double time = 0.0;   // s
  int end = 0;         // 0: end section at node i, 1: at node j
  double y = 0.0, z = 0.0;  // section point in element axes, m
};

struct ElementMargin {
  int element = 0;       // element id as numbered in the deck
  std::string material;  // material name
  std::string section;   // section name
  bool declared_elastic = false;  // the element (or its material) has no yield in the model
  SectionPeak stress;             // worst |σ|
  SectionPeak strain;             // worst |ε| (total axial fibre strain σ/E + εp)
  double plastic_strain = 0.0;    // largest |εp| reached, 1
  // Allowables of the material (empty: not given in the deck).
  std::optional<double> yield;       // Pa
  std::optional<double> ultimate;    // Pa
  std::optional<double> elongation;  // strain at break, 1
  // The yield that decides whether an elastic element is past yield: the allowable, else the
  // material curve's first yield (empty: neither given).
  std::optional<double> yield_for_warning;

  std::optional<double> margin_yield() const;       // yield / |σ| − 1
  std::optional<double> margin_ultimate() const;    // ultimate / |σ| − 1
  std::optional<double> margin_elongation() const;  // elongation / |ε| − 1
  // The smallest of margin_ultimate and margin_elongation: what says whether the member breaks.
  std::optional<double> margin_failure() const;
  // Declared elastic and past its yield_for_warning: the elastic model no longer describes the
  // member, so its stress and strain cannot decide whether it breaks.
  bool elastic_past_yield() const;
};

struct AttachmentLoad {
  std::string kind;   // "support", "fitting" or "anchor"
  std::string name;   // "node 3", "element 12 end j", "lap.lap_left"
  Eigen::Vector3d force_S = Eigen::Vector3d::Zero();  // N, the load on the attachment at the peak, seat axes S
  double peak = 0.0;  // N, |force_S| at its largest over the run
  double time = 0.0;  // s
  std::optional<double> allowable;  // N (empty: not given)
  double fitting_factor = 1.0;      // 14 CFR 25.625 (1.15), 25.785(f)(3) seat attachments (1.33)

  std::optional<double> margin() const;  // allowable / (fitting_factor · peak) − 1
};

// A node's permanent displacement after the springback (the seat unloaded to rest).
struct PermanentSet {
  std::string name;       // "seat-pan reference point"
  int node = 0;           // node id
  std::string direction;  // x | y | z | magnitude
  Eigen::Vector3d displacement_S = Eigen::Vector3d::Zero();  // m, from its place at t = 0, seat axes
  double value = 0.0;     // m, the judged size: |component| or magnitude
  std::optional<double> limit;  // m
};

// An element that broke (its rupture law, sim/fe/rupture.h): from `time` on it carries nothing.
struct RuptureEvent {
  int element = 0;       // element id as numbered in the deck
  std::string end;       // "i" or "j"
  std::string cause;     // "strain", "stress" or "fitting"
  double value = 0.0;    // what reached the limit: strain 1, stress Pa, factored fitting load N
  double limit = 0.0;    // the same unit
  std::string unit;      // "1", "Pa" or "N"
  double time = 0.0;     // s
  Eigen::Vector3d force_S = Eigen::Vector3d::Zero();  // the end's force when it broke, seat axes, N
  std::string where;     // "element 12, end j, fibre (y, z) = (...) mm"
};

// What an energy absorber stroked against what it has (helicopter-seat digest §5 item 5).
struct AbsorberStroke {
  int element = 0;                  // element id as numbered in the deck
  double peak = 0.0;                // m, the largest stroke of the run (a crushed absorber keeps it)
  double time = 0.0;                // s, when it was first reached
  std::optional<double> available;  // m, the stroke it has (max_stroke); empty: not given
  bool bottomed = false;            // it reached `available` and stroked no further
};

enum class SeatStructure { None, Rigid, FiniteElement };

struct StructureResult {
  SeatStructure seat = SeatStructure::None;  // what the deck's seat is
  std::vector<ElementMargin> elements;       // in element order
  std::vector<AttachmentLoad> attachments;   // supports, then element-end fittings, then anchors
  std::vector<AbsorberStroke> absorbers;     // in absorber order
  std::vector<RuptureEvent> ruptures;        // in the order the elements broke
  int breakable_elements = 0;                // beams with a rupture law (material or fitting)
  double assessed_until = 0.0;               // s, the last accepted time the envelope saw
  // Springback: whether it was run (a seat.permanent_set was given), its result, and why not
  // when it could not be formed (a run that diverged, an unloading that did not converge).
  bool springback_requested = false;
  std::vector<PermanentSet> permanent_set;
  std::string springback_failure;
};

// The elements sorted by margin_failure, then margin_yield, worst first; elements without an
// allowable last (in element order).
std::vector<const ElementMargin*> by_margin(const StructureResult& result);

}  // namespace sim
