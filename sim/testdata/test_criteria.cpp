#include "sim/testdata/test_criteria.h"

#include <stdexcept>

#include "sim/core/dotted_name.h"
#include "sim/core/recording.h"
#include "sim/criteria/evaluate_criteria.h"
#include "sim/testdata/overlay.h"

namespace sim {

namespace {

std::optional<Axis> axis_from(const std::string& s) {
  if (s == "x" || s == "X") return Axis::X;
  if (s == "y" || s == "Y") return Axis::Y;
  if (s == "z" || s == "Z") return Axis::Z;
  if (s == "r" || s == "R" || s == "resultant") return Axis::Resultant;
  return std::nullopt;
}

std::optional<ChannelRole> role_from_isomme_code(const std::string& code) {
  if (code.size() != 16) return std::nullopt;
  const std::string main = code.substr(2, 4), fine = code.substr(6, 4), dim = code.substr(12, 2);
  const std::optional<Axis> axis = axis_from(code.substr(14, 1));
  if (!axis) return std::nullopt;
  ChannelRole r;
  r.channel = code;
  r.occupant = code.substr(0, 2);
  r.axis = *axis;
  r.kind = dim == "AC" ? Kind::Acceleration : dim == "FO" ? Kind::Force : dim == "MO" ? Kind::Moment : Kind::Force;
  if (dim != "AC" && dim != "FO" && dim != "MO") return std::nullopt;
  if (main == "HEAD" && fine == "0000" && dim == "AC") r.body = Body::Head;
  else if (main == "CHST" && fine == "0000" && dim == "AC") r.body = Body::Chest;
  else if (main == "PELV" && fine == "0000" && dim == "AC") r.body = Body::Pelvis;
  else if (main == "NECK" && fine == "UP00" && dim != "AC") r.body = Body::UpperNeck;
  else if (main == "LUSP" && dim != "AC") r.body = Body::Lumbar;
  else if (main == "FEMR" && fine == "LE00" && dim == "FO") r.body = Body::FemurLeft;
  else if (main == "FEMR" && fine == "RI00" && dim == "FO") r.body = Body::FemurRight;
  else if (main == "SEBE" && fine.rfind("B3", 0) == 0 && dim == "FO") r.body = Body::UpperTorsoStrap, r.instance = fine;
  else if (main == "SEBE" && fine.rfind("B6", 0) == 0 && dim == "FO") r.body = Body::LapBelt, r.instance = fine;
  else if (main == "SEAT" && dim == "AC") r.body = Body::SeatPan;
  else return std::nullopt;
  return r;
}

std::optional<ChannelRole> role_from_dotted(const std::string& name) {
  const std::vector<std::string> p = split_dots(name);
  if (p.size() < 3 || p.size() > 4) return std::nullopt;
  ChannelRole r;
  r.channel = name;
  r.occupant = p[0];
  bool found = false;
  for (Body b : {Body::Head, Body::Chest, Body::Pelvis, Body::SeatPan, Body::UpperNeck, Body::Lumbar, Body::FemurLeft,
                 Body::FemurRight, Body::UpperTorsoStrap, Body::LapBelt, Body::SeatLeg}) {
    const std::string bn = body_name(b);
    if (p[1] == bn) {
      r.body = b;
      found = true;
    } else if ((b == Body::UpperTorsoStrap || b == Body::LapBelt || b == Body::SeatLeg) &&
               p[1].rfind(bn + "_", 0) == 0) {
      r.body = b;
      r.instance = p[1].substr(bn.size() + 1);
      found = true;
    }
    if (found) break;
  }
  if (!found) return std::nullopt;
  if (p[2] == "accel" || p[2] == "acceleration") r.kind = Kind::Acceleration;
  else if (p[2] == "force") r.kind = Kind::Force;
  else if (p[2] == "moment") r.kind = Kind::Moment;
  else return std::nullopt;
  r.axis = Axis::Resultant;
  if (p.size() == 4) {
    const std::optional<Axis> a = axis_from(p[3]);
    if (!a) return std::nullopt;
    r.axis = *a;
  }
  return r;
}

}  // namespace

std::optional<ChannelRole> role_from_name(const std::string& name) {
  if (std::optional<ChannelRole> r = role_from_isomme_code(name)) return r;
  return role_from_dotted(name);
}

CriteriaMapping infer_mapping(const TestData& data) {
  CriteriaMapping m;
  for (const TestSignal& s : data.signals) {
    std::optional<ChannelRole> r = role_from_name(s.name);
    if (!r) continue;
    const int wanted = static_cast<int>(default_cfc(r->body, r->kind, r->axis));
    r->filtered = s.recorded_cfc && *s.recorded_cfc <= wanted;
    if (r->filtered) r->cfc = standard_cfc(*s.recorded_cfc);  // reported as the class it was recorded at
    if (s.name.size() == 16) {
      const std::string dummy = s.name.substr(10, 2);
      if (dummy == "H3") m.dummies[r->occupant] = DummySize::Hybrid3Male50;
      if (dummy == "HF") m.dummies[r->occupant] = DummySize::Hybrid3Female5;
    }
    m.roles.push_back(std::move(*r));
  }
  return m;
}

std::vector<CriterionResult> criteria_from_test_data(const TestData& data, const Regulation& regulation) {
  const CriteriaMapping mapping = infer_mapping(data);
  if (mapping.roles.empty())
    throw std::invalid_argument(data.source + ": no channel is recognised as a criteria input (ISO-MME codes such as "
                                "11HEAD0000H3ACXA or names such as center.head.accel.x)");
  const TestSignal* base = data.find(mapping.roles.front().channel);
  std::vector<Channel> channels;
  for (const ChannelRole& r : mapping.roles) {
    const TestSignal* s = data.find(r.channel);
    channels.push_back({s->name, s->unit, "test", "", resample_linear(s->time, s->values, base->time)});
  }
  return evaluate_criteria(base->time, channels, mapping, regulation);
}

}  // namespace sim
