#include "app/model_summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/core/number_text.h"
#include "sim/solver/run_cost.h"

namespace app {
namespace {

// A value in the deck's default unit of q, e.g. "164.1 lbf" or "9.81 m/s^2".
std::string shown(double si, sim::Quantity q, sim::UnitSystem units, int precision = 4) {
  const sim::QuantityInfo& info = sim::quantity_info(q);
  std::ostringstream s;
  s.precision(precision);
  s << si / sim::default_factor(q, units) << " " << (units == sim::UnitSystem::SI ? info.si_unit : info.english_unit);
  return s.str();
}

// A vector in the deck's default unit of q, e.g. "[1, 0, 0] rad/s".
std::string shown(const Eigen::Vector3d& si, sim::Quantity q, sim::UnitSystem units) {
  const sim::QuantityInfo& info = sim::quantity_info(q);
  std::ostringstream s;
  s.precision(4);
  const double f = sim::default_factor(q, units);
  s << "[" << si.x() / f << ", " << si.y() / f << ", " << si.z() / f << "] "
    << (units == sim::UnitSystem::SI ? info.si_unit : info.english_unit);
  return s.str();
}

// The occupant's initial motion relative to the sled, where the deck gives one.
void summarise_initial_motion(std::ostringstream& out, const sim::OccupantSpec& o, sim::UnitSystem units) {
  if (o.v_SP.norm() > 0.0) out << "    initial velocity " << shown(o.v_SP, sim::Quantity::Velocity, units) << " in S\n";
  if (o.w_SP.norm() > 0.0)
    out << "    initial angular velocity " << shown(o.w_SP, sim::Quantity::AngularVelocity, units) << " in S\n";
  for (const sim::SegmentSpec& s : o.model.segments) {
    const auto it = s.joint ? o.joint_rates.find(s.joint->name) : o.joint_rates.end();
    if (it == o.joint_rates.end()) continue;
    const bool one = s.joint->type == "hinge" || s.joint->type == "arc_beam";
    out << "    initial rate of " << it->first << " "
        << (one ? shown(it->second.x(), sim::Quantity::AngularVelocity, units)
                : shown(it->second, sim::Quantity::AngularVelocity, units) + " in " + s.name + "'s axes")
        << "\n";
  }
}

// Gas bags (general and Wayne State) and discrete springs, one line each.
void summarise_inflatables_and_springs(std::ostream& out, const sim::DeckSpec& d) {
  if (!d.airbags.empty() || !d.wsu_airbags.empty()) out << "airbags: " << d.airbags.size() + d.wsu_airbags.size() << "\n";
  for (const sim::AirbagSpec& a : d.airbags) {
    out << "  " << a.name << " (" << a.shape << ", on " << a.attached_to << ", " << a.bodies.size() << " ellipsoid(s), ";
    if (a.deploy_time) out << "deploys at " << *a.deploy_time << " s";
    else if (a.deploy_acceleration)
      out << "fires at " << sim::number_text(*a.deploy_acceleration / sim::kStandardGravity, 4) << " g + " << a.deploy_delay << " s";
    out << (a.enabled ? "" : ", disabled: left out of the run") << ")\n";
  }
  for (const sim::WsuAirbagSpec& a : d.wsu_airbags)
    out << "  " << a.name << " (Wayne State " << a.variant << " bag, R0 " << shown(a.initial_radius, sim::Quantity::Length, d.units)
        << ", " << a.bodies.size() << " ellipsoid(s))\n";
  if (!d.springs.empty()) out << "springs: " << d.springs.size() << "\n";
  for (const sim::SpringSpec& k : d.springs)
    out << "  " << k.name << " (" << (k.compression ? "compression" : "tension") << ", " << k.ends[0].body << " to "
        << k.ends[1].body << ", " << k.loading.size() << "-point table" << (k.hysteresis_slope > 0.0 ? ", hysteresis" : "")
        << ")\n";
}

void summarise_pulse(std::ostringstream& out, const sim::DeckSpec& d) {
  const sim::PulseSpec& p = d.pulse;
  out << "pulse:\n";
  out << "  attitude      yaw " << p.yaw / sim::kDegree << " deg, pitch " << p.pitch / sim::kDegree << " deg, roll "
      << p.roll / sim::kDegree << " deg\n";
  out << "  initial velocity  " << shown(p.v0_S, sim::Quantity::Velocity, d.units) << "\n";
  out << "  attitude rate     " << shown(p.attitude_rate0, sim::Quantity::AngularVelocity, d.units)
      << " (yaw, pitch, roll rates; everything on the sled turns with it)\n";
  if (p.standard) out << "  standard      " << *p.standard << "\n";
  for (const auto& [axis, table] : p.acceleration) {
    double peak = 0.0, t_peak = 0.0;
    for (size_t i = 0; i < table.size(); ++i)
      if (std::abs(table.y()[i]) > std::abs(peak)) peak = table.y()[i], t_peak = table.x()[i];
    const bool angular = axis == "roll" || axis == "pitch" || axis == "yaw";
    out << "  " << axis << ": " << table.size() << " points over " << table.x_back() - table.x_front() << " s, peak ";
    if (angular) {
      out << peak << " rad/s^2";
    } else {
      out.precision(4);
      out << peak / sim::kStandardGravity << " g at " << t_peak << " s, delta-v "
          << shown(table.integral(table.x_front(), table.x_back()), sim::Quantity::Velocity, d.units);
    }
    out << "\n";
  }
}

}  // namespace

std::string model_summary(const sim::DeckSpec& d) {
  std::ostringstream out;
  out << "deck:    " << d.path.string() << "\n";
  out << "title:   " << d.title << "\n";
  out << "units:   " << sim::unit_system_name(d.units) << " (gravity " << shown(d.gravity, sim::Quantity::Acceleration, d.units)
      << ")\n";
  out << "hash:    " << d.hash << "\n";
  out << "files:   " << d.files.size() << "\n";
  out << "occupants: " << d.occupants.size() << "\n";
  for (const sim::OccupantSpec& o : d.occupants) {
    int ellipsoids = 0, joints = 0;
    bool assumed = o.model.assumed;
    for (const sim::SegmentSpec& s : o.model.segments) {
      ellipsoids += static_cast<int>(s.ellipsoids.size());
      joints += s.joint.has_value();
      assumed |= s.assumed;
    }
    out << "  " << o.name << " (place " << o.place << "): " << o.model.name << ", " << o.model.segments.size()
        << " segments, " << joints << " joints, " << ellipsoids << " ellipsoids, mass "
        << shown(o.model.total_mass(), sim::Quantity::Mass, sim::UnitSystem::SI) << " (weight "
        << shown(o.model.total_mass() * d.gravity, sim::Quantity::Force, d.units) << ")" << (assumed ? ", some data assumed" : "")
        << "\n";
    summarise_initial_motion(out, o, d.units);
  }
  if (d.seat.type == "rigid") {
    out << "seat:    rigid, " << d.seat.places.size() << " place(s)\n";
  } else if (d.seat.type == "fe") {
    out << "seat:    finite elements, " << d.seat.nodes.size() << " nodes, " << d.seat.elements.size() << " elements, "
        << d.seat.sections.size() << " sections, " << d.seat.materials.size() << " materials, " << d.seat.supports.size()
        << " supports, " << d.seat.absorbers.size() << " absorbers (" << d.seat.coupling << ")\n";
  } else {
    out << "seat:    none\n";
  }
  out << "surfaces: " << d.surfaces.size() << "\n";
  for (const sim::SurfaceSpec& s : d.surfaces)
    out << "  " << s.name << " (" << s.kind << ", " << (s.mesh.empty() ? "rectangle" : "mesh " + s.mesh.filename().string())
        << ", on " << s.attached_to << ")\n";
  out << "contacts: " << d.contacts.size() << "\n";
  for (const sim::ContactSpec& c : d.contacts)
    out << "  " << c.name << ": " << c.bodies.size() << " ellipsoid(s), " << c.law.type << " law"
        << (c.friction ? ", friction" : "") << (c.predict_impact ? ", impact prediction" : "") << "\n";
  out << "belts: " << d.belts.size() << "\n";
  for (const sim::BeltSpec& b : d.belts)
    out << "  " << b.name << " (" << b.type << ") on " << b.occupant << ", " << b.anchors.size() << " anchors, slack "
        << shown(b.slack, sim::Quantity::Length, d.units) << (b.retractor ? ", retractor" : "") << "\n";
  summarise_inflatables_and_springs(out, d);
  summarise_pulse(out, d);
  out << "solver:  " << d.solver.integrator << ", t_end " << d.solver.t_end << " s, dt " << d.solver.dt << " s\n";
  const long prints = std::lround(std::floor(d.solver.t_end / d.output.print_interval + 1e-9)) + 1;
  out << "output:  " << prints << " snapshots every " << d.output.print_interval << " s, channels every "
      << d.output.channel_interval << " s, views:";
  for (const sim::ViewSpec& v : d.output.views) out << " " << v.name;
  out << "\ncriteria: " << d.regulation;
  if (!d.requirements.empty()) out << " and " << d.requirements.size() << " requirement(s) of the deck";
  out << "\n";
  if (!d.test_data.empty()) out << "test data: " << d.test_data.size() << " file(s)\n";
  return out.str();
}

std::string run_cost_summary(const sim::DeckSpec& deck, const sim::solver::Model& model) {
  const sim::solver::RunCost c = sim::solver::estimate_run_cost(model);
  auto mb = [](double bytes) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << bytes / 1e6 << " MB";
    return s.str();
  };
  std::ostringstream s;
  s << "cost: " << (c.steps_lower_bound ? "at least " : "") << std::llround(c.steps) << " steps; " << c.channels
    << " channels of " << c.samples << " samples (about " << mb(c.channel_bytes) << "); " << c.snapshots << " snapshots";
  if (deck.output.frames) s << ", " << c.frames << " frames (about " << mb(c.frame_bytes) << ")";
  s << "\n";
  return s.str();
}

}  // namespace app
