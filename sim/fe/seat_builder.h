#pragma once
// Builds a SeatModel from plain structs (SI units, W frame), validating every id and parameter.
// Errors are std::invalid_argument naming the element or node, e.g.
//   "element 12: node 31 does not exist (nodes 1..26)".
#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sim/core/table.h"
#include "sim/fe/seat_model.h"

namespace sim::fe {

struct NodeSpec {
  int id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
};

struct SectionSpec {
  int id = 0;
  std::string name;
  Section section;
};

struct MaterialSpec {
  int id = 0;
  std::string name;
  Material material;
};

struct BeamSpec {
  int id = 0;
  int node_i = 0, node_j = 0;  // node ids
  int section = 0, material = 0;  // ids
  // Element y axis lies in the plane of the element axis and this node (SOM-TA fig. 19). 0: towards
  // reference_direction_W if it is non-zero, else towards W z (W y for an element along W z).
  int reference_node = 0;
  Eigen::Vector3d reference_direction_W = Eigen::Vector3d::Zero();
  EndReleases release_i{}, release_j{};  // (Fx Fy Fz Mx My Mz), true = released
  Eigen::Vector3d offset_i_W = Eigen::Vector3d::Zero();  // node → element end, m (rigid arm, eq. 66)
  Eigen::Vector3d offset_j_W = Eigen::Vector3d::Zero();
  RuptureLaw rupture;  // none by default: the element never breaks (rupture.h)
};

struct AbsorberSpec {
  int id = 0;
  int node_i = 0, node_j = 0;
  AbsorberLaw law;
};

// Six codes (x, y, z, θx, θy, θz in W). A Prescribed DoF follows `prescribed[k]` (m or rad against
// s; a rotation is about the W axis).
struct SupportSpec {
  int node = 0;
  std::array<DofCode, 6> code{};
  std::array<Table1D, 6> prescribed{};
};

struct PointMassSpec {
  int node = 0;
  double mass = 0.0;            // kg
  double rotary_inertia = 0.0;  // kg·m²
};

struct NodalLoadSpec {
  int node = 0;
  int dof = 0;    // 0..5: Fx Fy Fz Mx My Mz in W
  Table1D value;  // N or N·m against s
};

struct SeatSpec {
  std::vector<NodeSpec> nodes;
  std::vector<SectionSpec> sections;
  std::vector<MaterialSpec> materials;
  std::vector<BeamSpec> beams;
  std::vector<AbsorberSpec> absorbers;
  std::vector<SupportSpec> supports;
  std::vector<PointMassSpec> masses;
  std::vector<NodalLoadSpec> loads;
  bool local_buckling = true;
  double buckling_exponent = 0.5;  // K of eq. 77
  bool lump_element_mass = true;   // add ρ·A·l₀/2 of each beam to its nodes
};

// Validates and builds. Rotational DoFs of nodes attached to no beam (only absorbers) carry no
// stiffness and are fixed.
SeatModel build_seat_model(const SeatSpec& spec);

// Floor warping helpers (14 CFR 25.562 test 2: one rail pitched 10°, the other rolled 10°).
// Displacement of floor point p when the floor turns by `angle` (rad) about the axis through
// `pivot` along `axis`.
Eigen::Vector3d floor_warp_displacement(const Eigen::Vector3d& p_W, const Eigen::Vector3d& pivot_W,
                                        const Eigen::Vector3d& axis_W, double angle);
// 0 before t_begin, `value` after t_end, linear between (warping applied before the pulse).
Table1D ramp_table(double value, double t_begin, double t_end);

}  // namespace sim::fe
