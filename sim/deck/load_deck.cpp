#include "sim/deck/load_deck.h"

#include <algorithm>
#include <cstdio>

#include "sim/core/sha256.h"
#include "sim/deck/readers.h"
#include "sim/deck/schema.h"
#include "sim/deck/value.h"
#include "sim/spec/run_limits.h"

#ifndef SEATSIM_DATA_DIR
#define SEATSIM_DATA_DIR "data"
#endif

namespace sim {
namespace {

// SHA-256 over every file read, in reading order, each prefixed by its size so that moving text
// between files changes the hash.
// The overrides follow, each as "--set <size>:path=value", so that a deck without any keeps the
// hash of its files alone.
std::string hash_input(const std::vector<deck::LoadContext::File>& files, const deck::Overrides& overrides) {
  Sha256 hash;
  for (const auto& f : files) {
    hash.update(std::to_string(f.content.size()) + ":");
    hash.update(f.content);
  }
  for (const deck::Override& o : overrides.items()) {
    const std::string assignment = o.path + "=" + o.written;
    hash.update("--set " + std::to_string(assignment.size()) + ":" + assignment);
  }
  return hash.hex();
}

// A top-level key read before validation: its override if any, else what the deck wrote.
YAML::Node top_level(const YAML::Node& root, const deck::Overrides& overrides, const std::string& key) {
  if (const deck::Override* o = overrides.peek(key)) return o->node;
  return root[key];
}

// The deck's own unit system, needed before validation (which converts with it); an unknown
// name is left to validation to report, with its location.
UnitSystem read_units(const YAML::Node& root, const deck::Overrides& overrides) {
  const YAML::Node u = top_level(root, overrides, "units");
  return u.IsDefined() && u.IsScalar() && u.Scalar() == "english" ? UnitSystem::English : UnitSystem::SI;
}

// A free text of at most `limit` characters (a title is laid out on every page and frame).
std::string text_within(const deck::Value& v, size_t limit) {
  std::string text = v.text();
  if (text.size() > limit)
    v.fail("expected at most " + std::to_string(limit) + " characters, found " + std::to_string(text.size()));
  return text;
}

// The deck's own `confine: true`, read before validation (a malformed value is reported by it).
bool confines_itself(const YAML::Node& root, const deck::Overrides& overrides) {
  const YAML::Node c = top_level(root, overrides, "confine");
  bool b = false;
  return c.IsDefined() && c.IsScalar() && YAML::convert<bool>::decode(c, b) && b;
}

}  // namespace

std::filesystem::path default_data_dir() { return SEATSIM_DATA_DIR; }

std::vector<std::string> standard_occupants(const std::filesystem::path& data_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir / "occupants", ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

DeckSpec load_deck(const std::filesystem::path& path, const LoadOptions& given) {
  LoadOptions options = given;
  if (options.data_dir.empty()) options.data_dir = default_data_dir();
  deck::LoadContext context;
  std::filesystem::path resolved;
  const YAML::Node root = context.load(path, {}, {path.string(), 0, 0}, "", &resolved);
  if (!root.IsMap())
    throw InputError({resolved.string(), 1, 1}, "", "expected a deck (a mapping with title, pulse, solver...), found " +
                                                        std::string(root.IsNull() ? "an empty file" : "something else"));
  deck::Overrides overrides(options.overrides);
  // Set before validation, which follows the includes. An override can confine a deck, never
  // release one that confines itself.
  Confinement confinement;
  if (options.confine || confines_itself(root, overrides) || confines_itself(root, deck::Overrides({}))) {
    std::vector<std::filesystem::path> folders = options.allowed;
    folders.push_back(resolved.has_parent_path() ? resolved.parent_path() : std::filesystem::path("."));
    confinement = Confinement::to(folders);
    context.confinement = &confinement;
  }
  const deck::Value deck = deck::Value::root(root, resolved, deck::deck_schema(), read_units(root, overrides),
                                             &context, &overrides);
  deck::validate(deck);

  DeckSpec spec;
  spec.path = resolved;
  spec.title = text_within(deck["title"], kMaxTitleLength);
  spec.description = deck["description"].available() ? text_within(deck["description"], kMaxDescriptionLength) : "";
  spec.units = deck["units"].choice() == "english" ? UnitSystem::English : UnitSystem::SI;
  spec.gravity = deck["environment"]["gravity"].quantity();
  spec.pulse = deck::read_pulse(deck["pulse"]);
  spec.solver = deck::read_solver(deck["solver"]);
  spec.output = deck::read_output(deck["output"], spec.solver.t_end);
  for (const deck::Value& v : deck["occupants"].items()) spec.occupants.push_back(deck::read_occupant(v, options, context));
  if (deck["seat"].present()) spec.seat = deck::read_seat(deck["seat"]);
  for (const deck::Value& v : deck["surfaces"].items()) spec.surfaces.push_back(deck::read_surface(v));
  for (const deck::Value& v : deck["contacts"].items()) spec.contacts.push_back(deck::read_contact(v, spec.occupants));
  if (deck["environment"]["seat_in_front"].present()) {
    spec.seat_in_front = deck::read_seat_in_front(deck["environment"]["seat_in_front"], spec.occupants);
    spec.places["environment.seat_in_front"] = deck["environment"]["seat_in_front"].where();
  }
  for (const deck::Value& v : deck["belts"].items()) spec.belts.push_back(deck::read_belt(v));
  for (const deck::Value& v : deck["airbags"].items())
    spec.airbags.push_back(deck::read_airbag(v, spec.occupants, spec.solver.t_end));
  for (const deck::Value& v : deck["springs"].items()) spec.springs.push_back(deck::read_spring(v, spec.occupants));
  for (const deck::Value& v : deck["wsu_airbags"].items())
    spec.wsu_airbags.push_back(deck::read_wsu_airbag(v, spec.occupants, spec.solver.t_end));
  for (const char* key : {"pulse", "seat", "occupants", "surfaces", "contacts", "belts", "airbags", "springs", "wsu_airbags"}) {
    const deck::Value section = deck[key];
    if (!section.present()) continue;
    spec.places[key] = section.where();
    if (section.node().IsSequence())
      for (const deck::Value& item : section.items()) spec.places[item.path()] = item.where();
  }
  spec.regulation = deck["criteria"]["regulation"].choice();
  spec.dual_upper_torso_straps = deck["criteria"]["dual_upper_torso_straps"].flag();
  spec.requirements = deck::read_requirements(deck["criteria"]);
  for (const deck::Value& v : deck["test_data"].items()) spec.test_data.push_back(deck::read_test_data(v));
  deck::check_references(deck, spec);
  deck::check_overrides_read(deck, overrides);

  for (const auto& f : context.files) spec.files.push_back(f.path);
  spec.hash = hash_input(context.files, overrides);
  return spec;
}

}  // namespace sim
