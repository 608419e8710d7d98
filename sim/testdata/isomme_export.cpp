#include "sim/testdata/isomme_export.h"

#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/units.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/testdata/isomme_code.h"

namespace sim {

namespace {

// Positions 1 ... 9 in deck order (a code has one digit for it), dummy codes, and the occupant of
// each belt as the run's criteria name it (a belt's channels do not).
IsoMmeCodeContext code_context(const Recording& rec, std::vector<std::string>& notes) {
  IsoMmeCodeContext c;
  for (size_t k = 0; k < rec.scene.occupants.size(); ++k) {
    const OccupantInfo& o = rec.scene.occupants[k];
    if (k >= 9) {
      notes.push_back("occupant '" + o.name + "' is the " + std::to_string(k + 1) +
                      "th; an ISO/TS 13499 position is one digit, so its channels are not exported");
      continue;
    }
    c.positions[o.name] = static_cast<int>(k + 1);
    c.dummies[o.name] = isomme_dummy_code(o.model);
  }
  for (const CriterionResult& r : rec.criteria) {
    if (r.occupant.empty() || r.channel.rfind("belt.", 0) != 0 || !c.positions.count(r.occupant)) continue;
    const std::string belt = r.channel.substr(5, r.channel.find('.', 5) - 5);
    c.belt_occupants.emplace(belt, r.occupant);
  }
  return c;
}

// ISO-MME's spelling and the factor from SI; false for a unit no exported code has.
bool export_unit(const std::string& si, std::string& unit, double& per_si) {
  if (si == "m/s^2") return unit = "g", per_si = 1.0 / kStandardGravity, true;
  if (si == "N") return unit = "N", per_si = 1.0, true;
  if (si == "N*m") return unit = "Nm", per_si = 1.0, true;
  return false;
}

std::string describe(const IsoMmeChannelCode& code, const Channel& ch) {
  return code.location + " " + ch.quantity + " " + std::string(1, static_cast<char>(code.code[14] + ('a' - 'A')));
}

}  // namespace

IsoMmeExport isomme_from_recording(const Recording& rec, const std::string& test_name, const std::string& source) {
  if (rec.time.size() < 2) throw InputError({source}, "", "the run has no channels to export (fewer than two samples)");
  double interval = 0.0;
  try {
    interval = uniform_sample_interval(rec.time);
  } catch (const std::invalid_argument& e) {
    throw InputError({source}, "", std::string("the run's channels are not uniformly sampled, which ISO-MME needs: ") + e.what());
  }
  IsoMmeExport out;
  out.test.name = test_name;
  const IsoMmeCodeContext context = code_context(rec, out.notes);
  std::map<std::string, int> counters;
  for (const Channel& ch : rec.channels) {
    const std::optional<IsoMmeChannelCode> code = isomme_code_for(ch.name, context, counters);
    std::string unit;
    double per_si = 1.0;
    if (!code || !export_unit(ch.unit, unit, per_si)) {
      out.skipped.push_back(ch.name);
      continue;
    }
    IsoMmeChannelOut c{code->code, describe(*code, ch), ch.name, unit, rec.time.front(), interval, ch.values};
    for (double& v : c.values) v *= per_si;
    out.test.channels.push_back(std::move(c));
  }
  out.test.fields = {
      {"Data format edition number", "1.6"},
      {"Laboratory name", "seatsim (simulation, not a laboratory)"},
      {"Laboratory test ref. number", test_name},
      {"Title", rec.scene.title},
      {"Type of the test", "simulation"},
      {"Comments", "Simulated channels, not measured: written by seatsim " + rec.facts.program_version +
                       " from a run of deck " + rec.facts.deck_path + " (SHA-256 " + rec.facts.deck_hash +
                       "), as solved, unfiltered" + (rec.facts.completed() ? "" : "; the run did not complete")},
      {"Number of test objects", "1"},
  };
  return out;
}

}  // namespace sim
