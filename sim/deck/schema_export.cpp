#include "sim/deck/schema_export.h"

#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

#include "sim/deck/schema.h"

namespace sim::deck {
namespace {

using json = nlohmann::json;

const char* kQuantityPattern = "^\\s*[-+]?[0-9.]+([eE][-+]?[0-9]+)?\\s*[^\\s].*$";

std::string ref_name(const Schema& s) { return s.name; }

json quantity_json(sim::Quantity q) {
  const QuantityInfo& info = quantity_info(q);
  return {{"description", std::string(info.name) + ": a number in " + info.si_unit + " (SI decks) or " + info.english_unit +
                              " (english decks), or a string with a unit such as \"12 " + info.english_unit + "\""},
          {"oneOf", json::array({{{"type", "number"}}, {{"type", "string"}, {"pattern", kQuantityPattern}}})}};
}

json scalar_json(Kind kind, const Field& f) {
  switch (kind) {
    case Kind::String: return {{"type", "string"}};
    case Kind::Bool: return {{"type", "boolean"}};
    case Kind::Integer: return {{"type", "integer"}};
    case Kind::Number: return {{"type", "number"}};
    case Kind::Quantity: return quantity_json(f.quantity);
    case Kind::Enum: return {{"type", "string"}, {"enum", f.choices}};
    case Kind::Vec3: return {{"type", "array"}, {"minItems", 3}, {"maxItems", 3}, {"items", quantity_json(f.quantity)}};
    case Kind::Rotation:
      return {{"type", "object"},
              {"properties", {{"rotations", {{"type", "array"}}}, {"matrix", {{"type", "array"}}},
                              {"euler_zyx", {{"type", "array"}}}, {"note", {{"type", "string"}}},
                              {"source", {{"type", "string"}}}, {"assumed", {{"type", "boolean"}}}}},
              {"additionalProperties", false}};
    case Kind::Table: {
      json point = {{"type", "array"}, {"minItems", 2}, {"maxItems", 2}};
      json columns = {{"type", "object"},
                      {"properties",
                       {{"x", {{"type", "array"}}}, {"y", {{"type", "array"}}}, {"x_unit", {{"type", "string"}}},
                        {"y_unit", {{"type", "string"}}}}},
                      {"required", {"x", "y"}},
                      {"additionalProperties", false}};
      return {{"oneOf", json::array({{{"type", "array"}, {"minItems", 2}, {"items", point}}, columns})}};
    }
    default: return json::object();
  }
}

json field_json(const Field& f, std::set<std::string>& needed, std::vector<const Schema*>& order);

json element_json(const Field& f, std::set<std::string>& needed, std::vector<const Schema*>& order) {
  if (f.element == Kind::Map) {
    if (needed.insert(ref_name(*f.schema)).second) order.push_back(f.schema);
    return {{"$ref", "#/$defs/" + ref_name(*f.schema)}};
  }
  return scalar_json(f.element, f);
}

json field_json(const Field& f, std::set<std::string>& needed, std::vector<const Schema*>& order) {
  json j;
  switch (f.kind) {
    case Kind::Map:
      if (needed.insert(ref_name(*f.schema)).second) order.push_back(f.schema);
      j = {{"$ref", "#/$defs/" + ref_name(*f.schema)}};
      break;
    case Kind::StringOrMap:
      if (needed.insert(ref_name(*f.schema)).second) order.push_back(f.schema);
      j = {{"oneOf", json::array({{{"type", "string"}}, {{"$ref", "#/$defs/" + ref_name(*f.schema)}}})}};
      break;
    case Kind::List: j = {{"type", "array"}, {"items", element_json(f, needed, order)}}; break;
    case Kind::Dictionary: j = {{"type", "object"}, {"additionalProperties", element_json(f, needed, order)}}; break;
    default: j = scalar_json(f.kind, f); break;
  }
  std::string doc = f.doc;
  if (!f.default_text.empty()) doc += " Default: " + f.default_text + ".";
  if (j.contains("description")) doc += " (" + j["description"].get<std::string>() + ")";
  j["description"] = doc;
  return j;
}

json schema_json(const Schema& s, std::set<std::string>& needed, std::vector<const Schema*>& order) {
  json props = json::object();
  json required = json::array();
  for (const Field& f : s.fields) {
    props[f.key] = field_json(f, needed, order);
    if (f.required) required.push_back(f.key);
  }
  json j = {{"type", "object"}, {"description", s.doc}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) j["required"] = required;
  return j;
}

std::string kind_text(const Field& f) {
  switch (f.kind) {
    case Kind::String: return "string";
    case Kind::Bool: return "bool";
    case Kind::Integer: return "integer";
    case Kind::Number: return "number";
    case Kind::Quantity: return quantity_info(f.quantity).name;
    case Kind::Enum: {
      std::string out;
      for (const std::string& c : f.choices) out += (out.empty() ? "" : " \\| ") + ("`" + c + "`");
      return out;
    }
    case Kind::Vec3: return std::string("[3] ") + quantity_info(f.quantity).name;
    case Kind::Table: return std::string("table ") + quantity_info(f.quantity).name + " vs " + quantity_info(f.x_quantity).name;
    case Kind::List: return f.element == Kind::Map ? "list of [" + f.schema->name + "](#" + f.schema->name + ")" : "list";
    case Kind::Map: return "[" + f.schema->name + "](#" + f.schema->name + ")";
    case Kind::Dictionary: return f.element == Kind::Map ? "map of name → [" + f.schema->name + "](#" + f.schema->name + ")" : "map of name → value";
    case Kind::StringOrMap: return "name, file or [" + f.schema->name + "](#" + f.schema->name + ")";
    case Kind::Rotation: return "rotation (`rotations`, `matrix` or `euler_zyx`)";
    case Kind::Any: return "free-form (documentation, not read)";
  }
  return "";
}

std::string unit_text(const Field& f) {
  const bool has_unit = f.kind == Kind::Quantity || f.kind == Kind::Vec3 || f.kind == Kind::Table ||
                        ((f.kind == Kind::List || f.kind == Kind::Dictionary) && f.element != Kind::Map &&
                         f.quantity != sim::Quantity::Dimensionless);
  if (!has_unit) return "";
  const QuantityInfo& info = quantity_info(f.quantity);
  std::string out = std::string(info.si_unit) + " / " + info.english_unit;
  if (f.kind == Kind::Table) {
    const QuantityInfo& x = quantity_info(f.x_quantity);
    out = std::string("x: ") + x.si_unit + " / " + x.english_unit + "; y: " + out;
  }
  return out;
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string json_schema_text() { return json_schema_text(deck_schema(), "seatsim deck", "deck.schema.json"); }

std::string json_schema_text(const Schema& top, const std::string& title, const std::string& file_name) {
  std::set<std::string> needed{top.name};
  std::vector<const Schema*> order;
  json root = schema_json(top, needed, order);
  json defs = json::object();
  for (size_t i = 0; i < order.size(); ++i) defs[ref_name(*order[i])] = schema_json(*order[i], needed, order);
  root["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  root["$id"] = "https://seatsim.invalid/" + file_name;
  root["title"] = title;
  root["$defs"] = defs;
  // The occupant data files have their own root.
  return root.dump(2) + "\n";
}

std::string markdown_reference() { return markdown_reference(deck_schema()); }

std::string markdown_reference(const Schema& top) {
  std::ostringstream out;
  std::vector<const Schema*> order{&top};
  std::set<std::string> seen{top.name};
  for (size_t i = 0; i < order.size(); ++i) {
    const Schema& s = *order[i];
    out << "### " << s.name << "\n\n" << s.doc << "\n\n";
    out << "| key | kind | unit (SI / english) | default | description |\n|---|---|---|---|---|\n";
    for (const Field& f : s.fields) {
      out << "| `" << f.key << "`" << (f.required ? " **required**" : "") << " | " << kind_text(f) << " | "
          << unit_text(f) << " | " << (f.default_text.empty() ? "" : "`" + cell(f.default_text) + "`") << " | "
          << cell(f.doc) << " |\n";
      if (f.schema && seen.insert(f.schema->name).second) order.push_back(f.schema);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace sim::deck
