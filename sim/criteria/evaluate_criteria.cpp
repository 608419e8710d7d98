#include "sim/criteria/evaluate_criteria.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "sim/criteria/dri.h"
#include "sim/criteria/hic.h"
#include "sim/criteria/peak.h"
#include "sim/criteria/severity_index.h"

namespace sim {

namespace {

struct Signal {
  std::vector<double> values;
  std::string channel;  // source channel name(s)
};

class Evaluator {
 public:
  Evaluator(std::span<const double> time, const std::vector<Channel>& channels, const CriteriaMapping& mapping,
            const Regulation& regulation)
      : time_(time), channels_(channels), mapping_(mapping), regulation_(regulation) {}

  std::vector<CriterionResult> run() {
    std::vector<std::string> occupants;
    for (const ChannelRole& r : mapping_.roles)
      if (std::find(occupants.begin(), occupants.end(), r.occupant) == occupants.end()) occupants.push_back(r.occupant);
    for (const std::string& occ : occupants) {
      head(occ);
      chest(occ);
      pelvis(occ);
      seat_pan(occ);
      compression_peak(occ, Body::Lumbar, "lumbar_load", "Lumbar load (peak compression)");
      tension_peak(occ, Body::Lumbar, "lumbar_tension", "Lumbar load (peak tension)");
      compression_peak(occ, Body::FemurLeft, "femur_left", "Left femur axial load (peak compression)");
      compression_peak(occ, Body::FemurRight, "femur_right", "Right femur axial load (peak compression)");
      neck(occ);
      straps(occ);
      lap_belts(occ);
      belt_position(occ, Body::UpperTorsoStrap, "upper_torso_strap_on_shoulder", "Upper torso strap on the shoulder (least margin)");
      belt_position(occ, Body::LapBelt, "lap_belt_on_pelvis", "Lap belt on the pelvis (least margin)");
      seat_legs(occ);
    }
    return std::move(results_);
  }

 private:
  // ----- channel access -------------------------------------------------------------------

  const ChannelRole* role(const std::string& occ, Body body, Kind kind, Axis axis) const {
    for (const ChannelRole& r : mapping_.roles)
      if (r.occupant == occ && r.body == body && r.kind == kind && r.axis == axis) return &r;
    return nullptr;
  }

  std::vector<const ChannelRole*> roles(const std::string& occ, Body body, Kind kind) const {
    std::vector<const ChannelRole*> out;
    for (const ChannelRole& r : mapping_.roles)
      if (r.occupant == occ && r.body == body && r.kind == kind) out.push_back(&r);
    return out;
  }

  double dt() {
    if (!dt_) dt_ = uniform_sample_interval(time_);
    return *dt_;
  }

  // The recorded channel of that name (the last, as recorded), or nullptr.
  const Channel* recorded(const std::string& name) const {
    const Channel* c = nullptr;
    for (const Channel& ch : channels_)
      if (ch.name == name) c = &ch;
    return c;
  }

  // The raw samples of a mapped channel recorded with the time base; empty otherwise (a contact
  // or tension channel that only says when something happened, read as recorded).
  std::vector<double> raw(const ChannelRole& r) const {
    const Channel* c = recorded(r.channel);
    return c && c->values.size() == time_.size() ? c->values : std::vector<double>{};
  }

  // role -> values × sign, filtered at `cfc` (default: the role's class) unless already filtered.
  Signal prepared(const ChannelRole& r, std::optional<Cfc> cfc = std::nullopt) {
    const Channel* c = recorded(r.channel);
    if (!c) throw std::invalid_argument("criteria: mapped channel '" + r.channel + "' is not recorded");
    if (c->values.size() != time_.size())
      throw std::invalid_argument("criteria: channel '" + r.channel + "' has " + std::to_string(c->values.size()) +
                                  " samples, time has " + std::to_string(time_.size()));
    std::vector<double> v(c->values);
    for (double& x : v) x *= r.sign;
    if (!r.filtered) {
      const Cfc used = cfc.value_or(r.cfc.value_or(default_cfc(r.body, r.kind, r.axis)));
      v = cfc_filter(v, dt(), used);
      filter_of_[r.channel] = static_cast<int>(used);
    } else {
      // Already filtered (a test channel recorded at its class) or geometric (never filtered).
      filter_of_[r.channel] = r.cfc ? std::optional<int>(static_cast<int>(*r.cfc)) : std::nullopt;
    }
    return {std::move(v), r.channel};
  }

  // Resultant acceleration of a body: its resultant channel, or the resultant of its filtered components.
  std::optional<Signal> accel_resultant(const std::string& occ, Body body) {
    std::optional<Signal> out;
    if (const ChannelRole* r = role(occ, body, Kind::Acceleration, Axis::Resultant)) {
      out = prepared(*r);
    } else {
      std::vector<double> comp[3];
      std::string names;
      for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        if (const ChannelRole* r = role(occ, body, Kind::Acceleration, a)) {
          comp[static_cast<int>(a)] = prepared(*r).values;
          names += (names.empty() ? "" : ",") + r->channel;
        }
      if (names.empty()) return out;
      out = Signal{resultant(comp[0], comp[1], comp[2]), names};
    }
    for (double& x : out->values) x = std::max(x, 0.0);
    return out;
  }

  // ----- results --------------------------------------------------------------------------

  void add(const std::string& occ, std::string id, std::string label, const WindowResult& w, std::string unit,
           const std::string& channel, bool limited = true) {
    CriterionResult c;
    c.occupant = occ;
    c.id = std::move(id);
    c.label = std::move(label);
    c.value = w.value;
    c.unit = std::move(unit);
    c.channel = channel;
    c.t_start = w.t_start;
    c.t_end = w.t_end;
    const auto filter = filter_of_.find(channel.substr(0, channel.find(',')));
    if (filter != filter_of_.end()) c.cfc = filter->second;
    if (const Requirement* r = limited ? regulation_.find(c.id) : nullptr) {
      c.limit = r->limit;
      c.higher_is_worse = r->higher_is_worse;
      c.regulation = r->citation;
    }
    results_.push_back(std::move(c));
  }

  void head(const std::string& occ) {
    const std::optional<Signal> a = accel_resultant(occ, Body::Head);
    if (!a) return;
    head_hic(occ, *a);
    add(occ, "hic15", "HIC (15 ms window)", hic(time_, a->values, kHic15Window), "1", a->channel);
    add(occ, "hic36", "HIC (36 ms window)", hic(time_, a->values, kHic36Window), "1", a->channel);
    add(occ, "head_si", "Head severity index (Gadd)", {severity_index(time_, a->values), time_.front(), time_.back()},
        "1", a->channel);
    add(occ, "head_peak", "Head resultant acceleration (peak)", peak_max(time_, a->values), "m/s^2", a->channel);
  }

  // HIC with an unlimited window. Under a rule that asks for it (Regulation::hic_over_head_contact),
  // where the head's contacts are mapped and the head touches something, over the interval it
  // touches (first to last sample with a contact force): 14 CFR 25.562(c)(5) asks for HIC "where
  // head contact ... can occur", computed over the contact (AC 25.562-1B). A head that touches
  // nothing, or whose contacts are not mapped: the whole record.
  void head_hic(const std::string& occ, const Signal& a) {
    const std::vector<const ChannelRole*> contacts =
        regulation_.hic_over_head_contact ? roles(occ, Body::Head, Kind::Force) : std::vector<const ChannelRole*>{};
    std::optional<size_t> first, last;
    for (const ChannelRole* r : contacts) {
      const std::vector<double> force = raw(*r);
      for (size_t i = 0; i < force.size(); ++i)
        if (force[i] > 0.0) {
          first = std::min(first.value_or(i), i);
          last = std::max(last.value_or(i), i);
        }
    }
    if (!first) {
      add(occ, "hic", contacts.empty() ? "HIC (unlimited window)" : "HIC (unlimited window; no head contact)",
          hic(time_, a.values, kUnlimitedWindow), "1", a.channel);
      return;
    }
    // The samples on each side bound the contact: it starts and ends between them.
    const size_t i0 = *first > 0 ? *first - 1 : 0, i1 = std::min(*last + 1, time_.size() - 1);
    const std::span<const double> t(time_.data() + i0, i1 - i0 + 1), v(a.values.data() + i0, i1 - i0 + 1);
    char label[96];
    std::snprintf(label, sizeof label, "HIC over the head contact, %.1f to %.1f ms", 1e3 * time_[i0], 1e3 * time_[i1]);
    add(occ, "hic", label, hic(t, v, kUnlimitedWindow), "1", a.channel);
  }

  void chest(const std::string& occ) {
    const std::optional<Signal> a = accel_resultant(occ, Body::Chest);
    if (!a) return;
    const bool cumulative = regulation_.chest_clip == ClipDefinition::Cumulative;
    add(occ, "chest_a3ms",
        std::string("Chest resultant acceleration, 3 ms clip (") + (cumulative ? "cumulative" : "continuous") + ")",
        acceleration_clip(time_, a->values, kChestClipDuration, regulation_.chest_clip), "m/s^2", a->channel);
    add(occ, "chest_si", "Chest severity index (Gadd)", {severity_index(time_, a->values), time_.front(), time_.back()},
        "1", a->channel);
  }

  // The largest positive value (0 if none): the peak upward acceleration along z (the
  // "deceleration" of a body moving down into its seat), or the peak tension of a load cell.
  static WindowResult positive_peak(std::span<const double> time, const std::vector<double>& values) {
    WindowResult w = peak_max(time, values);
    w.value = std::max(0.0, w.value);
    return w;
  }

  // MIL-S-85510's 14.5 G is a seat load factor, not a pelvis injury tolerance: read at the
  // seat-pan class (CFC 60), not the pelvis's injury class (1000).
  void pelvis(const std::string& occ) {
    const ChannelRole* r = role(occ, Body::Pelvis, Kind::Acceleration, Axis::Z);
    if (!r) return;
    const Signal s = prepared(*r, Cfc::k60);
    add(occ, "pelvis_accel_z", "Pelvis acceleration along z, CFC 60 (peak upward)", positive_peak(time_, s.values),
        "m/s^2", s.channel);
  }

  void seat_pan(const std::string& occ) {
    const ChannelRole* r = role(occ, Body::SeatPan, Kind::Acceleration, Axis::Z);
    if (!r) return;
    const Signal s = prepared(*r);
    add(occ, "dri", "Dynamic response index (spinal compression)", dri(time_, s.values).compression, "1", s.channel);
    add(occ, "seat_pan_accel_z", "Seat-pan acceleration along z (peak upward)", positive_peak(time_, s.values), "m/s^2",
        s.channel);
  }

  void compression_peak(const std::string& occ, Body body, const char* id, const char* label) {
    const ChannelRole* r = role(occ, body, Kind::Force, Axis::Z);
    if (!r) return;
    const Signal s = prepared(*r);
    WindowResult w = peak_min(time_, s.values);  // J211: compression negative
    w.value = std::max(0.0, -w.value);
    add(occ, id, label, w, "N", s.channel);
  }

  void tension_peak(const std::string& occ, Body body, const char* id, const char* label) {
    const ChannelRole* r = role(occ, body, Kind::Force, Axis::Z);
    if (!r) return;
    const Signal s = prepared(*r);
    add(occ, id, label, positive_peak(time_, s.values), "N", s.channel);
  }

  void neck(const std::string& occ) {
    const ChannelRole* fz = role(occ, Body::UpperNeck, Kind::Force, Axis::Z);
    const ChannelRole* my = role(occ, Body::UpperNeck, Kind::Moment, Axis::Y);
    const ChannelRole* fx = role(occ, Body::UpperNeck, Kind::Force, Axis::X);
    if (fz) {
      const Signal s = prepared(*fz);
      WindowResult t = peak_max(time_, s.values), c = peak_min(time_, s.values);
      t.value = std::max(0.0, t.value);
      c.value = std::max(0.0, -c.value);
      add(occ, "neck_tension", "Upper neck tension (peak)", t, "N", s.channel);
      add(occ, "neck_compression", "Upper neck compression (peak)", c, "N", s.channel);
    }
    if (my) {
      const Signal s = prepared(*my);
      WindowResult f = peak_max(time_, s.values), e = peak_min(time_, s.values);
      f.value = std::max(0.0, f.value);
      e.value = std::max(0.0, -e.value);
      add(occ, "neck_flexion", "Upper neck flexion moment (peak)", f, "N*m", s.channel);
      add(occ, "neck_extension", "Upper neck extension moment (peak)", e, "N*m", s.channel);
    }
    if (!fz || !my) return;
    // FMVSS 208 S6.6(a): Nij from Fx, Fz, My filtered at CFC 600.
    const Signal sz = prepared(*fz, Cfc::k600), sm = prepared(*my, Cfc::k600);
    const std::vector<double> sx = fx ? prepared(*fx, Cfc::k600).values : std::vector<double>{};
    const auto d = mapping_.dummies.find(occ);
    const DummySize size = d != mapping_.dummies.end() ? d->second : regulation_.dummy;
    const NijResult n = nij(time_, sx, sz.values, sm.values, nij_intercepts(size));
    const std::string ch = sz.channel + "," + sm.channel + (fx ? "," + fx->channel : "");
    const std::string dummy = std::string(" (") + dummy_size_name(size) + ")";
    add(occ, "nij_nte", "Nij tension-extension" + dummy, n.tension_extension, "1", ch);
    add(occ, "nij_ntf", "Nij tension-flexion" + dummy, n.tension_flexion, "1", ch);
    add(occ, "nij_nce", "Nij compression-extension" + dummy, n.compression_extension, "1", ch);
    add(occ, "nij_ncf", "Nij compression-flexion" + dummy, n.compression_flexion, "1", ch);
    add(occ, "nij", "Nij (max, " + n.max_quadrant + ")" + dummy, n.max, "1", ch);
  }

  static std::string suffix(const ChannelRole& r, size_t index) {
    return "_" + (r.instance.empty() ? std::to_string(index + 1) : r.instance);
  }

  void straps(const std::string& occ) {
    const std::vector<const ChannelRole*> rs = roles(occ, Body::UpperTorsoStrap, Kind::Force);
    if (rs.empty()) return;
    if (rs.size() == 1) {
      const Signal s = prepared(*rs[0]);
      add(occ, "upper_torso_strap", "Upper torso strap tension (single strap)", peak_max(time_, s.values), "N",
          s.channel);
      return;
    }
    std::vector<double> total(time_.size(), 0.0);
    std::string names;
    for (size_t k = 0; k < rs.size(); ++k) {
      const Signal s = prepared(*rs[k]);
      for (size_t i = 0; i < total.size(); ++i) total[i] += s.values[i];
      names += (names.empty() ? "" : ",") + s.channel;
      // With dual straps the regulation limits the total, not each strap.
      add(occ, "upper_torso_strap" + suffix(*rs[k], k), "Upper torso strap tension", peak_max(time_, s.values), "N",
          s.channel, false);
    }
    add(occ, "upper_torso_strap_total", "Upper torso straps, total tension", peak_max(time_, total), "N", names);
  }

  // Each lap belt once, named when there are several. A lap part that never carries load beside
  // one that does (a three-point belt's unused lap stub next to the deck's lap belt) is left out:
  // its 0 kN would read as a second lap belt.
  void lap_belts(const std::string& occ) {
    const std::vector<const ChannelRole*> rs = loaded_parts(roles(occ, Body::LapBelt, Kind::Force));
    for (size_t k = 0; k < rs.size(); ++k) {
      const Signal s = prepared(*rs[k]);
      const std::string which = rs[k]->instance.empty() ? std::to_string(k + 1) : rs[k]->instance;
      add(occ, rs.size() == 1 ? "lap_belt" : "lap_belt" + suffix(*rs[k], k),
          rs.size() == 1 ? "Lap belt tension (peak)" : "Lap belt tension (peak), belt " + which,
          peak_max(time_, s.values), "N", s.channel);
    }
  }

  // The belt parts whose recorded tension is ever above 0; all of them when none is.
  std::vector<const ChannelRole*> loaded_parts(const std::vector<const ChannelRole*>& parts) const {
    std::vector<const ChannelRole*> loaded;
    for (const ChannelRole* r : parts) {
      const std::vector<double> tension = raw(*r);
      if (std::any_of(tension.begin(), tension.end(), [](double f) { return f > 0.0; })) loaded.push_back(r);
    }
    return loaded.empty() ? parts : loaded;
  }

  // 25.562(c)(3), (c)(4): the worst moment of the worst belt over the event, while the belt is taut.
  // A slack belt's path is not where the webbing lies (the model draws it taut over the body), so
  // its samples judge nothing; a belt never loaded is judged where it was worn at the start. The
  // margins are geometric (restraint/belt_zone.h), read as they are.
  void belt_position(const std::string& occ, Body body, const char* id, const char* label) {
    std::optional<WindowResult> worst;
    std::string channel;
    const std::vector<const ChannelRole*> loaded = loaded_parts(roles(occ, body, Kind::Force));
    for (const ChannelRole* r : roles(occ, body, Kind::Position)) {
      // A part never loaded beside a loaded one is not the belt that holds the occupant.
      if (!loaded.empty() &&
          std::none_of(loaded.begin(), loaded.end(), [&](const ChannelRole* f) { return f->instance == r->instance; }))
        continue;
      const Signal s = prepared(*r);
      const std::vector<double> tension = unfiltered_tension(occ, body, r->instance);
      const double t0 = time_.empty() ? 0.0 : time_.front();
      WindowResult w{s.values.empty() ? 0.0 : s.values.front(), t0, t0};
      bool loaded = false;
      for (size_t i = 0; i < s.values.size(); ++i) {
        if (!tension.empty() && !(tension[i] > 0.0)) continue;
        if (!loaded || s.values[i] < w.value) w = {s.values[i], time_[i], time_[i]};
        loaded = true;
      }
      if (!worst || w.value < worst->value) worst = w, channel = s.channel;
    }
    // No limit here: the requirement judges it (judge_requirements.h: a slide past the zone's edge in
    // the frictionless belt model does not show that the real belt left it).
    if (worst) add(occ, id, label, *worst, "m", channel, false);
  }

  // The tension of the belt part `instance` as recorded (a slack belt reads exactly 0); empty when
  // no force channel is mapped for it.
  std::vector<double> unfiltered_tension(const std::string& occ, Body body, const std::string& instance) {
    for (const ChannelRole* r : roles(occ, body, Kind::Force))
      if (r->instance == instance) return raw(*r);
    return {};
  }

  void seat_legs(const std::string& occ) {
    std::vector<std::string> instances;
    for (const ChannelRole* r : roles(occ, Body::SeatLeg, Kind::Force))
      if (std::find(instances.begin(), instances.end(), r->instance) == instances.end())
        instances.push_back(r->instance);
    for (const std::string& inst : instances) {
      std::vector<double> comp[3];
      std::string names;
      std::optional<Signal> whole;
      for (const ChannelRole* r : roles(occ, Body::SeatLeg, Kind::Force)) {
        if (r->instance != inst) continue;
        if (r->axis == Axis::Resultant) {
          whole = prepared(*r);
        } else {
          comp[static_cast<int>(r->axis)] = prepared(*r).values;
          names += (names.empty() ? "" : ",") + r->channel;
        }
      }
      const Signal s = whole ? *whole : Signal{resultant(comp[0], comp[1], comp[2]), names};
      add(occ, inst.empty() ? "seat_leg" : "seat_leg_" + inst, "Seat leg reaction" + (inst.empty() ? "" : " " + inst) +
          " (peak resultant)", peak_abs(time_, s.values), "N", s.channel);
    }
  }

  std::span<const double> time_;
  const std::vector<Channel>& channels_;
  // The class each channel was last prepared at (unset: as recorded, unfiltered), for the criterion
  // formed from it.
  std::map<std::string, std::optional<int>> filter_of_;
  const CriteriaMapping& mapping_;
  const Regulation& regulation_;
  std::optional<double> dt_;
  std::vector<CriterionResult> results_;
};

}  // namespace

std::vector<CriterionResult> evaluate_criteria(std::span<const double> time, const std::vector<Channel>& channels,
                                               const CriteriaMapping& mapping, const Regulation& regulation) {
  return Evaluator(time, channels, mapping, regulation).run();
}

void evaluate_criteria(Recording& recording, const CriteriaMapping& mapping, const Regulation& regulation) {
  recording.criteria = evaluate_criteria(recording.time, recording.channels, mapping, regulation);
}

}  // namespace sim
