#pragma once
// Everything a run leaves behind for criteria, render/ and report/: time histories (Channels),
// scene states (Snapshots), the facts of the run and, once computed, the criteria verdicts.
// render/ and report/ read only this (and the types it includes).
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/correlation.h"
#include "sim/core/criterion.h"
#include "sim/core/snapshot.h"
#include "sim/core/structure_result.h"
#include "sim/core/units.h"
#include "sim/core/verdict.h"
#include "sim/core/view.h"

namespace sim {

// One time history, sampled at Recording::time.
struct Channel {
  std::string name;      // unique, dotted: "center.head.accel.x", "belt.lap_left.force"
  std::string unit;      // SI unit as in units.h: "m/s^2", "N"
  std::string group;     // output file channels/<group>.csv: "center_head", "belts", "seat"
  std::string quantity;  // quantity_info(...).name: "acceleration", "force", ...
  std::vector<double> values;
  int cfc = 0;           // SAE J211 class the values were filtered at (an output point's); 0: as solved
};

// A triangle mesh in its own frame M, shared by every snapshot that places it.
struct SceneMesh {
  std::string name;
  std::string source;                     // file it was loaded from
  std::vector<Eigen::Vector3f> vertices;  // m
  std::vector<Eigen::Vector3i> triangles;
};

struct OccupantInfo {
  std::string name;   // "center"
  std::string model;  // "somta-part572-3d", "hybrid3-50th", "user"
  double mass = 0.0;  // kg
};

// What does not change during the run.
struct SceneInfo {
  std::string title;               // deck title, printed on every frame
  std::string subtitle;            // second line (e.g. the seat)
  std::string seat;                // the seat as the manifest names it: "CAMI ... (fe)", "rigid", "none"
  UnitSystem deck_units = UnitSystem::SI;  // the grid is 1 ft when english, 0.25 m when SI
  std::vector<OccupantInfo> occupants;
  std::vector<SceneMesh> meshes;
  std::vector<ViewSpec> views;
  std::vector<double> strip_times;  // times for the contact sheets, s
  double animation_time_scale = 1.0;  // s of animation.glb per s of crash (output.animation_time_scale)
  double film_interval = 0.0;  // s between Recording::film_snapshots (output.film_interval); 0: none
};

// Facts of the run, for summary.json and the report manifest.
struct RunFacts {
  std::string deck_path;
  std::string deck_hash;          // SHA-256 of the deck and every file it includes
  std::string program_version;
  long steps = 0;                 // accepted integration steps
  long rejected_steps = 0;
  double dt_min = 0.0;            // s
  double dt_max = 0.0;            // s
  double t_end = 0.0;             // s, the time reached
  double wall_time = 0.0;         // s; only in summary.json, never in data files
  double energy_error = 0.0;      // max |balance error| / max energy scale, 1
  long seat_lagged_solves = 0;    // FE seat steps solved under the step's loads, not coupled (solve_seat)
  std::string seat_coupling;      // how an FE seat was coupled, for the manifest; empty without one
  std::string integrator;         // the integrator and its settings, for the manifest
  bool diverged = false;
  std::string divergence_message;
  bool interrupted = false;       // stopped before t_end on request (SIGINT, SIGTERM)
  std::string interruption;       // why and when, e.g. "SIGTERM: stopped on request at t = 0.1 s"
  // The run reached t_end.
  bool completed() const { return !diverged && !interrupted; }
  std::map<std::string, std::string> pulse;  // label -> value text, for the manifest
  std::map<std::string, double> initial_loads;  // e.g. "center.cushion.pelvis_seat_pan_1" -> N at t = 0
  struct Impact {
    std::string contact;  // contact pair name
    double time = 0.0;    // s, first contact
    double speed = 0.0;   // m/s, approach speed at first contact
  };
  std::vector<Impact> impacts;  // impact prediction (SOM-TA seat in front), earliest first
  std::string rule;                         // the rule the run is judged by: "14 CFR 27.562(c)"
  std::vector<std::string> not_applicable;  // requirements that apply to no occupant (judge_requirements.h)
  // A seat-only static analysis to collapse (seat.static_collapse), when the deck ran one.
  struct StaticCollapse {
    std::string control;              // the driven DoF, e.g. "node 12 x"
    double limit_load_factor = 0.0;   // largest load factor λ on the path, 1
    double limit_load = 0.0;          // λ_max times the resultant of the reference forces (N), or of
                                      // its moments when it has no force (N·m)
    double control_at_limit = 0.0;    // m, the driven DoF's displacement at λ_max
    bool limit_passed = false;        // λ fell after its maximum while the node was pushed on
    std::string limit_load_unit = "N";  // "N" or "N*m" (limit_load)
  };
  std::optional<StaticCollapse> static_collapse;
};

struct Recording {
  std::vector<double> time;        // channel sample times, s
  std::vector<Channel> channels;
  std::vector<Snapshot> snapshots;  // one per print interval
  // One per film interval when the deck sets output.film_interval, else empty (the films then
  // use `snapshots`). Taken at channel samples, as `snapshots` are.
  std::vector<Snapshot> film_snapshots;
  SceneInfo scene;
  RunFacts facts;
  std::vector<CriterionResult> criteria;
  StructureResult structure;         // the seat's margins and attachment loads (FE seat only)
  std::vector<Verdict> verdicts;     // requirements judged besides the criteria (verdict.h)
  std::vector<ModelWarning> warnings;  // model assumptions the run violated
  std::vector<TestOverlay> test_data;

  // nullptr when there is no such channel.
  const Channel* find(std::string_view name) const;
  // Adds an empty channel (values reserved for `time`'s capacity) and returns its index.
  size_t add_channel(std::string name, std::string unit, std::string group, std::string quantity);
};

}  // namespace sim
