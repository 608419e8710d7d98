#pragma once
// The deck reference, generated from deck_schema.cpp: docs/deck.schema.json (JSON Schema 2020-12,
// for editors) and the key tables of docs/deck.md. `seatsim schema` writes both; a test checks
// that the committed files are up to date.
#include <string>

#include "sim/deck/schema.h"

namespace sim::deck {

std::string json_schema_text();
std::string markdown_reference();

// The same for another file format described by a schema (the study file, sim/study/).
std::string json_schema_text(const Schema& root, const std::string& title, const std::string& file_name);
std::string markdown_reference(const Schema& root);

}  // namespace sim::deck
