// airbags: uniform-pressure gas bags (docs/airbag.md). What the schema cannot say is checked here,
// at the key that is wrong: a bag that gets no gas, a vent larger than the bag, a deployment the
// run never reaches.
#include <algorithm>

#include "sim/airbag/bag_geometry.h"
#include "sim/core/number_text.h"
#include "sim/core/units.h"
#include "sim/deck/readers.h"

namespace sim::deck {
namespace {

void read_deploy(const Value& d, double t_end, AirbagSpec& a) {
  a.deploy_time = d["time"].optional_quantity();
  a.deploy_acceleration = d["acceleration"].optional_quantity();
  if (a.deploy_time.has_value() == a.deploy_acceleration.has_value())
    d.fail(a.deploy_time ? "give time or acceleration, not both" : "a bag needs a deployment: give time or acceleration");
  if (a.deploy_time && *a.deploy_time >= t_end)
    d["time"].fail("deploys at " + number_text(*a.deploy_time) + " s, not before the run ends (solver.t_end = " +
                   number_text(t_end) + " s)");
  a.deploy_delay = d["delay"].quantity();
}

void read_inflator(const Value& f, AirbagSpec& a) {
  a.mass_flow = f["mass_flow"].table(Table1D::Outside::Zero);
  const std::vector<double>& m = a.mass_flow.y();
  if (std::any_of(m.begin(), m.end(), [](double v) { return v < 0.0; })) f["mass_flow"].fail("a mass flow must not be negative");
  if (std::none_of(m.begin(), m.end(), [](double v) { return v > 0.0; }))
    f["mass_flow"].fail("the mass flow is zero throughout: the bag would get no gas");
  if (!f["temperature"].present()) return;
  a.temperature = f["temperature"].table(Table1D::Outside::Hold);
  const std::vector<double>& T = a.temperature.y();
  if (std::any_of(T.begin(), T.end(), [](double v) { return !(v > 0.0); })) f["temperature"].fail("a temperature must be > 0 K");
}

// The unfolded bag's size: what gives it its volume.
void read_shape(const Value& v, AirbagSpec& a) {
  const bool sphere = a.shape == "sphere";
  const char* key = sphere ? "radius" : "semi_axes";
  if (!v[key].present()) v.fail(std::string("a bag needs a volume: a ") + a.shape + " bag needs '" + key + "'");
  if (v[sphere ? "semi_axes" : "radius"].present())
    v[sphere ? "semi_axes" : "radius"].fail(std::string("a ") + a.shape + " bag takes '" + key + "', not this key");
  a.semi_axes = sphere ? Eigen::Vector3d::Constant(v["radius"].quantity()) : v["semi_axes"].vec3();
  if (!(a.semi_axes.minCoeff() > 0.0)) v["semi_axes"].fail("every semi-axis must be > 0");
}

void read_vents(const Value& list, AirbagSpec& a) {
  const double surface = airbag::BagShape{a.semi_axes}.surface_area();
  double total = 0.0;
  for (const Value& v : list.items()) {
    AirbagSpec::Vent vent{v["name"].text(), v["area"].quantity(), v["discharge"].number(), v["open_pressure"].quantity()};
    if (!(vent.discharge > 0.0)) v["discharge"].fail("a discharge coefficient must be > 0");
    if (vent.area >= surface)
      v["area"].fail("the vent (" + number_text(vent.area) + " m^2) is larger than the bag's surface (" + number_text(surface) +
                     " m^2)");
    total += vent.area;
    a.vents.push_back(std::move(vent));
  }
  if (total >= surface)
    list.fail("the vents (" + number_text(total) + " m^2 together) are larger than the bag's surface (" + number_text(surface) +
              " m^2)");
}

}  // namespace

AirbagSpec read_airbag(const Value& v, const std::vector<OccupantSpec>& occupants, double t_end) {
  AirbagSpec a;
  a.name = v["name"].text();
  a.shape = v["shape"].choice();
  read_shape(v, a);
  a.p_FO = v["center"].vec3();
  a.attached_to = v["attached_to"].text();
  if (a.attached_to != "sled" && a.attached_to != "ground" && a.attached_to.rfind("belt:", 0) != 0)
    v["attached_to"].fail("expected sled, ground or belt:<belt name>, found '" + a.attached_to + "'");
  a.enabled = v["enabled"].flag();
  a.bodies = expand_bodies(v["bodies"], occupants);
  read_deploy(v["deploy"], t_end, a);
  read_inflator(v["inflator"], a);
  const Value gas = v["gas"];
  a.k = gas["k"].number();
  if (!(a.k > 1.0)) gas["k"].fail("the ratio of specific heats must be > 1");
  a.gas_constant = gas["gas_constant"].quantity();
  a.ambient_pressure = gas["ambient_pressure"].quantity();
  a.ambient_temperature = gas["ambient_temperature"].quantity();
  read_vents(v["vents"], a);
  a.permeability = v["permeability"].quantity();
  a.heat_transfer = v["heat_transfer"].quantity();
  return a;
}

}  // namespace sim::deck
