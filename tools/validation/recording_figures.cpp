#include "tools/validation/recording_figures.h"

#include <cmath>
#include <stdexcept>

namespace validation {

const sim::Channel& channel(const sim::Recording& recording, std::string_view name) {
  if (const sim::Channel* c = recording.find(name)) return *c;
  throw std::runtime_error("the run " + recording.facts.deck_path + " has no channel " + std::string(name));
}

Peak peak(const sim::Recording& recording, std::string_view name) {
  const sim::Channel& c = channel(recording, name);
  Peak p;
  for (size_t k = 0; k < c.values.size(); ++k)
    if (std::abs(c.values[k]) > std::abs(p.value)) p = {c.values[k], recording.time[k], k};
  return p;
}

std::optional<Peak> minimum(const sim::Recording& recording, std::string_view name) {
  const sim::Channel& c = channel(recording, name);
  std::optional<Peak> p;
  for (size_t k = 0; k < c.values.size(); ++k)
    if (!std::isnan(c.values[k]) && (!p || c.values[k] < p->value)) p = Peak{c.values[k], recording.time[k], k};
  return p;
}

std::optional<size_t> first_above(const sim::Recording& recording, std::string_view name, double level) {
  const sim::Channel& c = channel(recording, name);
  for (size_t k = 0; k < c.values.size(); ++k)
    if (std::abs(c.values[k]) > level) return k;
  return std::nullopt;
}

double largest_step(const sim::Recording& recording, std::string_view name) {
  const sim::Channel& c = channel(recording, name);
  double largest = 0.0;
  for (size_t k = 1; k < c.values.size(); ++k) largest = std::max(largest, std::abs(c.values[k] - c.values[k - 1]));
  return largest;
}

const sim::CriterionResult& criterion(const sim::Recording& recording, std::string_view occupant, std::string_view id) {
  for (const sim::CriterionResult& c : recording.criteria)
    if (c.occupant == occupant && c.id == id) return c;
  throw std::runtime_error("the run " + recording.facts.deck_path + " has no criterion " + std::string(id) + " of '" +
                           std::string(occupant) + "'");
}

const sim::ElementMargin& element(const sim::Recording& recording, int id) {
  for (const sim::ElementMargin& e : recording.structure.elements)
    if (e.element == id) return e;
  throw std::runtime_error("the run " + recording.facts.deck_path + " has no structure result of element " + std::to_string(id));
}

AbsorberStroke absorber_stroke(const sim::Recording& recording, int element) {
  const std::string name = "seat.absorber.e" + std::to_string(element);
  AbsorberStroke a;
  a.max_stroke = std::abs(peak(recording, name + ".stroke").value);
  if (const std::optional<size_t> k = first_above(recording, name + ".stroke", 1e-5)) {
    a.onset_time = recording.time[*k];
    a.onset_force = std::abs(channel(recording, name + ".force").values[*k]);
  }
  return a;
}

namespace {

const std::string& fact(const sim::Recording& recording, const std::string& name) {
  const auto it = recording.facts.pulse.find(name);
  if (it == recording.facts.pulse.end())
    throw std::runtime_error("the run " + recording.facts.deck_path + " has no run fact '" + name + "'");
  return it->second;
}

}  // namespace

long fact_count(const sim::Recording& recording, const std::string& name) {
  const std::string& text = fact(recording, name);
  const size_t digit = text.find_first_of("0123456789");
  if (digit == std::string::npos) throw std::runtime_error("run fact '" + name + "' holds no number: " + text);
  return std::stol(text.substr(digit));
}

double fact_number(const sim::Recording& recording, const std::string& name) {
  const std::string& text = fact(recording, name);
  size_t used = 0;
  const double v = std::stod(text, &used);
  if (used == 0) throw std::runtime_error("run fact '" + name + "' does not start with a number: " + text);
  return v;
}

}  // namespace validation
