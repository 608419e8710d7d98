// wsu_airbags: the Wayne State bags of the HSRI supplement (docs/airbag.md). What the schema cannot
// say is checked here, at the key that is wrong: a bag that gets no gas, an inflation the run never
// reaches, a passenger bag without its length.
#include <algorithm>
#include <cmath>

#include "sim/core/number_text.h"
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

void read_inflation(const Value& v, double t_end, WsuAirbagSpec& a) {
  a.inflation_start = v["inflation_start"].quantity();
  a.inflation_end = v["inflation_end"].quantity();
  a.inflow = v["inflow"].quantity();
  if (a.inflation_start >= t_end)
    v["inflation_start"].fail("inflates at " + number_text(a.inflation_start) + " s, not before the run ends (solver.t_end = " +
                              number_text(t_end) + " s)");
  if (!(a.inflation_end > a.inflation_start))
    v["inflation_end"].fail("inflation must end after it starts (inflation_start = " + number_text(a.inflation_start) + " s)");
  if (!(a.inflow > 0.0)) v["inflow"].fail("the inflow is zero: the bag would get no gas");
}

void read_variant(const Value& v, WsuAirbagSpec& a) {
  a.variant = v["variant"].choice();
  if (a.variant != "passenger") {
    for (const char* key : {"length", "torso_width"})
      if (v[key].present()) v[key].fail("a driver bag is a sphere: this key is the passenger bag's");
    return;
  }
  if (!v["length"].present()) v.fail("a passenger bag needs 'length' (L, the cylinder's length)");
  if (!v["torso_width"].present()) v.fail("a passenger bag needs 'torso_width' (lambda, the torso's width)");
  a.length = v["length"].quantity();
  a.torso_width = v["torso_width"].quantity();
}

}  // namespace

WsuAirbagSpec read_wsu_airbag(const Value& v, const std::vector<OccupantSpec>& occupants, double t_end) {
  WsuAirbagSpec a;
  a.name = v["name"].text();
  read_variant(v, a);
  a.center = v["center"].vec3();
  a.axis = v["axis"].vec3();
  if (!(a.axis.norm() > 0.0)) v["axis"].fail("the axis must not be zero");
  a.axis.normalize();
  a.torso = v["torso"].text();
  a.bodies = expand_bodies(v["bodies"], occupants);
  if (std::find(a.bodies.begin(), a.bodies.end(), a.torso) == a.bodies.end())
    v["torso"].fail("the torso '" + a.torso + "' must be one of bodies");
  a.gas_density = v["gas_density"].quantity();
  a.initial_radius = v["initial_radius"].quantity();
  a.initial_pressure = v["initial_pressure"].quantity();
  a.membrane_thickness = v["membrane_thickness"].quantity();
  a.membrane_modulus = v["membrane_modulus"].quantity();
  a.rebound_modulus = v["rebound_modulus"].quantity();
  a.modulus_switch = v["modulus_switch"].choice();
  read_inflation(v, t_end, a);
  a.k = v["k"].number();
  if (!(a.k > 1.0)) v["k"].fail("the ratio of specific heats must be > 1");
  a.torso_half_depth = v["torso_half_depth"].quantity();
  a.bottomed_stiffness = v["bottomed_stiffness"].quantity();
  a.max_collapse = v["max_collapse"].quantity();
  a.collapse_force = v["collapse_force"].quantity();
  a.force_tolerance = v["force_tolerance"].quantity();
  a.vent_pressure = v["vent_pressure"].quantity();
  a.vent_area = v["vent_area"].quantity();
  if (a.vent_area >= std::acos(-1.0) * a.initial_radius * a.initial_radius)
    v["vent_area"].fail("the vent is not smaller than the bag's cross-section pi R0^2");
  a.discharge = v["discharge"].number();
  a.full_force_deflection = v["full_force_deflection"].quantity();
  a.atmosphere = v["atmosphere"].quantity();
  return a;
}

}  // namespace sim::deck
