// Tests that sim/solver/seat_coupling.cpp passes an absorber's max_stroke to the FE law, for a
// constant and a tabulated absorber, and that the coupled FE seat then bottoms (sim/fe/absorber.h).
#include <cmath>

#include <gtest/gtest.h>

#include "sim/fe/queries.h"
#include "sim/fe/static_solver.h"
#include "sim/solver/seat_coupling.h"

namespace sim::solver {
namespace {

// Element 1 from node 1 (fixed) to node 2 (free along x only) is the absorber; element 2, an
// elastic bar on the same nodes, works in parallel with it.
SeatSpec bar_with_absorber(const AbsorberSpec& absorber) {
  SeatSpec seat;
  seat.type = "fe";
  seat.materials.push_back({"steel", 200e9, 200e9 / 2.6, {}, {}, {}, {}, 7850.0});
  SectionSpec rod;
  rod.name = "rod";
  rod.shape = "round";
  rod.diameter = 0.002;
  seat.sections.push_back(rod);
  seat.nodes = {{1, {0, 0, 0}, 0.0}, {2, {0.4, 0, 0}, 0.0}};
  ElementSpec ea;
  ea.id = 1;
  ea.node_i = 1;
  ea.node_j = 2;
  ea.section = "rod";
  ea.material = "steel";
  ElementSpec bar = ea;
  bar.id = 2;
  seat.elements = {ea, bar};
  SupportSpec fixed;
  fixed.node = 1;
  SupportSpec slider;
  slider.node = 2;
  slider.fixed = "011111";
  seat.supports = {fixed, slider};
  seat.absorbers.push_back(absorber);
  return seat;
}

TEST(SeatCoupling, PassesMaxStrokeToConstantAndTabulatedAbsorbers) {
  AbsorberSpec constant;
  constant.element = 1;
  constant.load = 5000.0;
  constant.stiffness = 5e7;
  constant.max_stroke = 0.002;
  AbsorberSpec tabulated = constant;
  tabulated.type = "tabulated";
  tabulated.load.reset();
  tabulated.curve = Table1D({0.0, 0.01}, {4000.0, 6000.0});
  for (const AbsorberSpec& a : {constant, tabulated}) {
    const SeatCouplingModel m = build_seat_coupling(bar_with_absorber(a), "deck.yaml");
    ASSERT_EQ(m.fe.nabsorber, 1);
    EXPECT_EQ(m.fe.absorber_law[0].max_stroke, 0.002) << a.type;
    // Push node 2 well past bottoming: the stroke stops at max_stroke and the query reports it.
    fe::SeatState s = fe::initial_state(m.fe);
    Eigen::VectorXd load = fe::zero_load(m.fe);
    fe::add_nodal_load(m.fe, load, m.fe.node_index(2), {-2e5, 0, 0});
    fe::solve_equilibrium(m.fe, s, 0.0, load);
    EXPECT_EQ(fe::absorber_stroke(s, 0), 0.002) << a.type;
    EXPECT_TRUE(fe::absorber_bottomed(m.fe, s, 0)) << a.type;
  }
  AbsorberSpec unlimited = constant;
  unlimited.max_stroke.reset();
  const SeatCouplingModel m = build_seat_coupling(bar_with_absorber(unlimited), "deck.yaml");
  EXPECT_TRUE(std::isinf(m.fe.absorber_law[0].max_stroke));
}

}  // namespace
}  // namespace sim::solver
