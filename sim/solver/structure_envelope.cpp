#include "sim/solver/structure_envelope.h"

#include <algorithm>
#include <cmath>

#include "sim/criteria/structure_verdicts.h"
#include "sim/core/error.h"
#include "sim/fe/queries.h"
#include "sim/solver/springback.h"
#include "sim/solver/state.h"

namespace sim::solver {
namespace {

void fold(SectionPeak& peak, double value, double t, int end, const fe::SectionPoint& point) {
  if (std::abs(value) <= std::abs(peak.value)) return;
  peak = {value, t, end, point.y, point.z};
}

// Stresses and strains of every section point of the committed seat state. The strain of a
// point is σ/E + εp: the trilinear law's σ = E·(ε − εp) (sim/fe/material.h) solved for ε.
void fold_beams(const Model& m, const State& s, double t, StructureEnvelope& env) {
  const fe::SeatModel& fe = m.seat->fe;
  for (int e = 0; e < fe.nbeam; ++e) {
    const fe::BeamTrial& trial = s.seat->ws.beam_trial[e];
    const fe::BeamHistory& history = s.seat->beam_history[e];
    const fe::Section& section = fe.section[fe.beam_section[e]];
    const double E = fe.material[fe.beam_material[e]].E;
    for (int end = 0; end < 2; ++end)
      for (size_t k = 0; k < trial.stress[end].size() && k < section.points.size(); ++k) {
        const double plastic = history.fibre[end][k].plastic_strain;
        fold(env.stress[e], trial.stress[end][k], t, end, section.points[k]);
        fold(env.strain[e], trial.stress[end][k] / E + plastic, t, end, section.points[k]);
        env.plastic_strain[e] = std::max(env.plastic_strain[e], std::abs(plastic));
      }
  }
}

void fold_load(AttachmentLoad& a, const Eigen::Vector3d& f_S, double t) {
  if (f_S.norm() <= a.peak) return;
  a.peak = f_S.norm();
  a.force_S = f_S;
  a.time = t;
}

// The pull of the webbing on an anchor, in W.
Eigen::Vector3d anchor_force_W(const State& s, const AnchorLoadPoint& a) {
  if (a.belt >= 0) {
    const restraint::SomtaRestraintOutput& out = s.belt_result[a.belt];
    const Eigen::Vector3d f_W[4] = {out.f_A1_W, out.f_A2_W, out.f_A3_left_W, out.f_A3_right_W};
    return f_W[a.slot];
  }
  const restraint::SegmentBelt::Output& out = s.multi_belt_result[a.multi_belt];
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  const size_t i = static_cast<size_t>(a.slot);
  if (i < out.f_p1_W.size()) f_W += out.f_p1_W[i];      // segment i starts here
  if (i >= 1 && i - 1 < out.f_p2_W.size()) f_W += out.f_p2_W[i - 1];  // segment i − 1 ends here
  return f_W;
}

}  // namespace

StructureEnvelope initial_envelope(const Model& m) {
  StructureEnvelope env;
  if (m.seat) {
    const int nbeam = m.seat->fe.nbeam;
    env.stress.assign(nbeam, {});
    env.strain.assign(nbeam, {});
    env.plastic_strain.assign(nbeam, 0.0);
    for (size_t k = 0; k < m.seat->support_id.size(); ++k) {
      AttachmentLoad a;
      a.kind = "support";
      a.name = "node " + std::to_string(m.seat->support_id[k]);
      a.allowable = m.seat->support_allowable[k].load;
      a.fitting_factor = m.seat->support_allowable[k].fitting_factor;
      env.attachments.push_back(a);
    }
    for (const SeatCouplingModel::Fitting& f : m.seat->fittings) {
      AttachmentLoad a;
      a.kind = "fitting";
      a.name = "element " + std::to_string(f.element) + " end " + (f.end == 0 ? "i" : "j");
      a.allowable = f.spec.allowable_load;
      a.fitting_factor = f.spec.fitting_factor;
      env.attachments.push_back(a);
    }
  }
  for (const AnchorLoadPoint& p : m.anchors) {
    AttachmentLoad a;
    a.kind = "anchor";
    a.name = p.name;
    a.allowable = p.allowable.load;
    a.fitting_factor = p.allowable.fitting_factor;
    env.attachments.push_back(a);
  }
  return env;
}

void update_envelope(const Model& m, const State& s, double t, StructureEnvelope& env) {
  env.until = t;
  size_t next = 0;
  if (m.seat) {
    if (env.node_u_start.empty()) env.node_u_start = s.seat->node_u_W;
    fold_beams(m, s, t, env);
    for (size_t k = 0; k < m.seat->support_node.size(); ++k, ++next)  // the load on the fitting: −reaction
      fold_load(env.attachments[next], -fe::support_reaction(m.seat->fe, *s.seat, m.seat->support_node[k]).head<3>(), t);
    // The element's pull on its node (FE W is S); a broken beam's trial keeps the load it broke at.
    for (const SeatCouplingModel::Fitting& f : m.seat->fittings)
      fold_load(env.attachments[next++], -s.seat->ws.beam_trial[f.beam].end_force_W.segment<3>(6 * f.end), t);
  }
  if (!s.belts_active) return;  // not fitted yet (seating)
  const Eigen::Matrix3d R_SW = s.sled.R_WS.transpose();
  for (const AnchorLoadPoint& p : m.anchors) fold_load(env.attachments[next++], R_SW * anchor_force_W(s, p), t);
}

StructureResult structure_result(const Model& m, const StructureEnvelope& env) {
  StructureResult r;
  r.attachments = env.attachments;
  r.assessed_until = env.until;
  r.seat = m.seat ? SeatStructure::FiniteElement : m.rigid_seat ? SeatStructure::Rigid : SeatStructure::None;
  if (!m.seat) return r;
  const fe::SeatModel& fe = m.seat->fe;
  for (int e = 0; e < fe.nbeam; ++e) {
    ElementMargin em;
    const SeatCouplingModel::BeamDesign& d = m.seat->beam_design[e];  // built in fe beam order
    em.element = d.element;
    em.material = d.material;
    em.section = d.section;
    em.declared_elastic = d.declared_elastic;
    em.yield = d.allowables.yield;
    em.ultimate = d.allowables.ultimate;
    em.elongation = d.allowables.elongation;
    em.yield_for_warning = d.allowables.yield ? d.allowables.yield : d.curve_yield;
    em.stress = env.stress[e];
    em.strain = env.strain[e];
    em.plastic_strain = env.plastic_strain[e];
    r.elements.push_back(em);
  }
  return r;
}

namespace {

// The seat's ruptures, with deck ids and units.
std::vector<RuptureEvent> rupture_events(const fe::SeatModel& fe, const fe::SeatState& s) {
  std::vector<RuptureEvent> events;
  for (const fe::Rupture& r : s.ruptures) {
    RuptureEvent ev;
    ev.element = fe.beam_id[r.beam];
    ev.end = r.end == 0 ? "i" : "j";
    ev.cause = fe::to_string(r.cause);
    ev.value = r.value;
    ev.limit = r.limit;
    ev.unit = r.cause == fe::RuptureCause::Strain ? "1" : r.cause == fe::RuptureCause::Stress ? "Pa" : "N";
    ev.time = r.time;
    ev.force_S = r.force_W;  // the FE frame W is the seat's S
    ev.where = r.cause == fe::RuptureCause::Fitting
                   ? "fitting at element " + std::to_string(ev.element) + " end " + ev.end
                   : section_point_text(ev.element, SectionPeak{0.0, r.time, r.end, r.y, r.z});
    events.push_back(ev);
  }
  return events;
}

// Each absorber's stroke at the end (a crushed absorber keeps its stroke, so this is its largest),
// the first channel sample that reached it, and what the model gives it.
std::vector<AbsorberStroke> absorber_strokes(const Model& m, const State& s, const Recording& rec) {
  std::vector<AbsorberStroke> out;
  if (!m.seat) return out;
  const fe::SeatModel& fe = m.seat->fe;
  for (int a = 0; a < fe.nabsorber; ++a) {
    AbsorberStroke x;
    x.element = fe.absorber_id[a];
    x.peak = fe::absorber_stroke(*s.seat, a);
    x.bottomed = fe::absorber_bottomed(fe, *s.seat, a);
    if (std::isfinite(fe.absorber_law[a].max_stroke)) x.available = fe.absorber_law[a].max_stroke;
    x.time = s.mb.t;
    if (const Channel* c = rec.find("seat.absorber.e" + std::to_string(x.element) + ".stroke"))
      for (size_t i = 0; i < c->values.size() && i < rec.time.size(); ++i)
        if (c->values[i] >= x.peak) {
          x.time = rec.time[i];
          break;
        }
    out.push_back(x);
  }
  return out;
}

}  // namespace

void record_structure(const Model& m, const State& s, Recording& rec) {
  rec.structure = structure_result(m, s.structure);
  rec.structure.absorbers = absorber_strokes(m, s, rec);
  if (m.seat) {
    rec.structure.ruptures = rupture_events(m.seat->fe, *s.seat);
    const std::vector<fe::RuptureLaw>& laws = m.seat->fe.beam_rupture;
    rec.structure.breakable_elements =
        static_cast<int>(std::count_if(laws.begin(), laws.end(), [](const fe::RuptureLaw& l) { return l.any(); }));
  }
  if (m.seat && !m.seat->permanent_set.empty()) {
    rec.structure.springback_requested = true;
    if (!rec.facts.completed()) {
      rec.structure.springback_failure = "the run did not reach t_end";
    } else {
      try {
        rec.structure.permanent_set = springback(m, s, s.structure);
      } catch (const DivergenceError& e) {
        rec.structure.springback_failure = std::string("the unloading did not converge: ") + e.what();
      }
    }
  }
  judge_structure(rec.structure, m.rule, rec.verdicts, rec.warnings);
}

}  // namespace sim::solver
