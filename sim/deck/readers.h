#pragma once
// Section readers used by load_deck(): each turns one validated part of the deck into its Spec.
// They assume validate() has passed, so kinds and ranges are already right; they check what the
// schema cannot (cross references, mass-or-weight, counts) and throw InputError at the value.
#include "sim/spec/deck_spec.h"
#include "sim/deck/load_deck.h"
#include "sim/deck/value.h"

namespace sim::deck {

OccupantSpec read_occupant(const Value& v, const LoadOptions& options, LoadContext& context);
OccupantModelSpec read_occupant_model(const Value& definition, double gravity);
SeatSpec read_seat(const Value& v);
// allowable_load and fitting_factor of a support or an anchor.
LoadAllowableSpec read_load_allowable(const Value& v);
SurfaceSpec read_surface(const Value& v);
ContactSpec read_contact(const Value& v, const std::vector<OccupantSpec>& occupants);
BeltSpec read_belt(const Value& v);
// An airbags[i] item; t_end: the run's end, which a fixed deployment must precede.
AirbagSpec read_airbag(const Value& v, const std::vector<OccupantSpec>& occupants, double t_end);
// A springs[i] item, its ends checked against the occupants' segments.
SpringSpec read_spring(const Value& v, const std::vector<OccupantSpec>& occupants);
// A wsu_airbags[i] item; t_end: the run's end, which the inflation must start before.
WsuAirbagSpec read_wsu_airbag(const Value& v, const std::vector<OccupantSpec>& occupants, double t_end);
// "center.*" -> every ellipsoid of occupant center; "center.head" -> itself, once checked.
std::vector<std::string> expand_bodies(const Value& list, const std::vector<OccupantSpec>& occupants);
LawSpec read_law(const Value& v);
// environment.seat_in_front; `bodies` expanded, defaulting to every ellipsoid of every occupant.
SeatInFrontSpec read_seat_in_front(const Value& v, const std::vector<OccupantSpec>& occupants);
PulseSpec read_pulse(const Value& v);
SolverSpec read_solver(const Value& v);
OutputSpec read_output(const Value& v, double t_end);
ViewSpec read_view(const Value& v);
TestDataSpec read_test_data(const Value& v);
// The `channels` of a test_data entry or a test mapping file, each with the entry's `validation`.
std::vector<TestChannelMap> read_test_channels(const Value& v);
// criteria.requirements, each checked against the rule it names (regulation.h).
std::vector<RequirementSpec> read_requirements(const Value& criteria);

// Checks done once every section is read: names unique and references found.
void check_references(const Value& deck, const DeckSpec& spec);
// Every --set was read by validation; else an InputError at "--set" saying why its key path
// names nothing of this deck (unknown key, no such element, a section the deck does not write).
void check_overrides_read(const Value& deck, const Overrides& overrides);

}  // namespace sim::deck
