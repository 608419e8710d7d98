#pragma once
// A small builder so that each field of a schema table (sim/deck/deck_schema.cpp, the study file's
// sim/study/study_schema.cpp) reads as one line: `qty("t_end", Q::Time, "End time.").req()`.
#include <string>
#include <vector>

#include "sim/deck/schema.h"

namespace sim::deck::schema_builder {

using Q = sim::Quantity;

struct F {
  Field f;
  F& req() { f.required = true; return *this; }
  F& def(std::string text) { f.default_text = std::move(text); return *this; }
  F& gt0() { f.min = 0.0; f.min_exclusive = true; return *this; }
  F& ge0() { f.min = 0.0; return *this; }
  F& range(double lo, double hi) { f.min = lo; f.max = hi; return *this; }
  F& ident() { f.identifier = true; return *this; }
  operator Field() const { return f; }
};

inline F make(std::string key, Kind kind, std::string doc) {
  F out;
  out.f.key = std::move(key);
  out.f.kind = kind;
  out.f.doc = std::move(doc);
  return out;
}
inline F with_quantity(F f, Q q) {
  f.f.quantity = q;
  return f;
}
inline F with_schema(F f, const Schema& s, Kind element = Kind::Map) {
  f.f.schema = &s;
  f.f.element = element;
  return f;
}

inline F str(std::string key, std::string doc) { return make(key, Kind::String, doc); }
inline F boolean(std::string key, std::string doc) { return make(key, Kind::Bool, doc); }
inline F integer(std::string key, std::string doc) { return make(key, Kind::Integer, doc); }
inline F number(std::string key, std::string doc) { return make(key, Kind::Number, doc); }
inline F qty(std::string key, Q q, std::string doc) { return with_quantity(make(key, Kind::Quantity, doc), q); }
inline F enm(std::string key, std::vector<std::string> choices, std::string doc) {
  F f = make(key, Kind::Enum, doc);
  f.f.choices = std::move(choices);
  return f;
}
inline F vec3(std::string key, Q q, std::string doc) { return with_quantity(make(key, Kind::Vec3, doc), q); }
inline F table(std::string key, Q x, Q y, std::string doc) {
  F f = with_quantity(make(key, Kind::Table, doc), y);
  f.f.x_quantity = x;
  return f;
}
inline F map(std::string key, const Schema& s, std::string doc) { return with_schema(make(key, Kind::Map, doc), s); }
inline F list(std::string key, const Schema& s, std::string doc) { return with_schema(make(key, Kind::List, doc), s); }
inline F list_of(std::string key, Kind element, Q q, std::string doc) {
  F f = with_quantity(make(key, Kind::List, doc), q);
  f.f.element = element;
  return f;
}
inline F dict(std::string key, const Schema& s, std::string doc) { return with_schema(make(key, Kind::Dictionary, doc), s); }
inline F dict_of(std::string key, Kind element, Q q, std::string doc) {
  F f = with_quantity(make(key, Kind::Dictionary, doc), q);
  f.f.element = element;
  return f;
}
inline F name_or_map(std::string key, const Schema& s, std::string doc) {
  return with_schema(make(key, Kind::StringOrMap, doc), s);
}

}  // namespace sim::deck::schema_builder
