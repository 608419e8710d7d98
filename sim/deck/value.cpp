#include "sim/deck/value.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/core/file_name.h"
#include "sim/core/input_file.h"
#include "sim/core/utf8.h"
#include "sim/deck/yaml_structure.h"

namespace sim::deck {
namespace {

SourceLocation location_of(const YAML::Node& node, const std::filesystem::path& file) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return {file.string(), 0, 0};
  return {file.string(), m.line + 1, m.column + 1};
}

// "a list", "a mapping", "'abc'", "nothing": what the deck wrote, for messages.
std::string found(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "'" + node.Scalar() + "'";
}

std::string with_article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

// The name of a dimension if a deck quantity has it ("force"), else its symbols.
std::string describe_dimension(const Dimension& d) {
  for (int q = 0; q <= static_cast<int>(sim::kLastQuantity); ++q) {
    const QuantityInfo& info = quantity_info(static_cast<sim::Quantity>(q));
    if (info.dim == d) return info.name;
  }
  return "dimension " + d.str();
}

// Whole-string number parse; false when the text is not exactly one number.
bool parse_number(const std::string& text, double* out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (*end == ' ') ++end;
  if (end == begin || *end != '\0' || errno == ERANGE) return false;
  *out = v;
  return true;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string format_bound(double si_value, const Field& f, UnitSystem units) {
  std::ostringstream s;
  if (f.kind == Kind::Quantity || f.element == Kind::Quantity) {
    const QuantityInfo& info = quantity_info(f.quantity);
    s << si_value / default_factor(f.quantity, units) << " "
      << (units == UnitSystem::SI ? info.si_unit : info.english_unit);
  } else {
    s << si_value;
  }
  return s.str();
}

// NUL bytes and invalid UTF-8 are refused at their byte offset: a deck is UTF-8 text, and such
// bytes would travel on into names, file names and JSON.
void check_text_encoding(std::string_view text, const std::filesystem::path& file) {
  const std::optional<size_t> bad = first_invalid_utf8(text);
  if (!bad) return;
  const size_t line_start = text.rfind('\n', *bad == 0 ? 0 : *bad - 1);
  const int column = static_cast<int>(*bad - (line_start == std::string_view::npos || *bad == 0 ? 0 : line_start + 1)) + 1;
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*bad]));
  throw InputError({file.string(), line_at_offset(text, *bad), column}, "",
                   "byte offset " + std::to_string(*bad) + ": " +
                       (text[*bad] == '\0' ? std::string("a NUL byte") : "invalid UTF-8 (byte " + std::string(byte) + ")") +
                       "; a deck file must be UTF-8 text");
}

}  // namespace

// ---------------------------------------------------------------------------------------------

YAML::Node LoadContext::load(const std::filesystem::path& path, const std::filesystem::path& from,
                             const SourceLocation& where, const std::string& key_path,
                             std::filesystem::path* resolved, const std::vector<std::filesystem::path>& chain) {
  std::filesystem::path full = path.is_absolute() || from.empty() ? path : from.parent_path() / path;
  full = full.lexically_normal();
  for (const std::filesystem::path& f : chain)
    if (f == full) throw InputError(where, key_path, "include cycle: '" + full.string() + "' includes itself");
  // Files named from inside a deck are confined; the deck itself and seatsim's own data are not.
  const bool named_by_deck = !from.empty();
  std::string content =
      read_input_file({path, full, kMaxDeckFileBytes, named_by_deck ? confinement : nullptr, where, key_path});
  check_text_encoding(content, full);
  files.push_back({full, std::move(content)});
  if (resolved) *resolved = full;
  YAML::Node node;
  try {
    check_yaml_structure(files.back().content, full, key_path);
    node = YAML::Load(files.back().content);
  } catch (const YAML::ParserException& e) {
    throw InputError({full.string(), e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
  }
  if (!key_path.empty() && node.IsNull())
    throw InputError(where, key_path, "'" + full.string() + "' is empty (expected the value this key includes)");
  return node;
}

// ---------------------------------------------------------------------------------------------

Value Value::root(YAML::Node node, std::filesystem::path file, const Schema& schema, UnitSystem units,
                  LoadContext* context, Overrides* overrides) {
  Value v;
  v.node_ = std::move(node);
  v.kind_ = Kind::Map;
  v.include_chain_ = std::make_shared<const std::vector<std::filesystem::path>>(1, file);
  v.file_ = std::make_shared<const std::filesystem::path>(std::move(file));
  v.units_ = units;
  v.schema_ = &schema;
  v.context_ = context;
  v.overrides_ = overrides;
  v.parent_where_ = {v.file_->string(), 1, 1};
  return v;
}

SourceLocation Value::where() const {
  if (overridden_) return {"--set", 0, 0};
  if (node_.IsDefined() && node_.Mark().line >= 0) return location_of(node_, *file_);
  return parent_where_;
}

std::filesystem::path Value::named_file(std::uintmax_t max_bytes) const {
  const std::string written = text();
  const std::filesystem::path full = (file_->parent_path() / written).lexically_normal();
  check_input_file({written, full, max_bytes, confinement(), where(), path_});
  return full;
}

bool Value::is_string() const {
  double ignored;
  return present() && node_.IsScalar() && !parse_number(node_.Scalar(), &ignored);
}

Value Value::child(YAML::Node node, std::string path, const Field* field, Kind kind, const Schema* schema) const {
  Value c;
  c.file_ = file_;
  c.include_chain_ = include_chain_;
  c.path_ = std::move(path);
  c.units_ = units_;
  c.field_ = field;
  c.kind_ = kind;
  c.schema_ = schema;
  c.context_ = context_;
  c.overrides_ = overrides_;
  c.overridden_ = overridden_;
  c.parent_where_ = where();
  // Before following an `!include`: an overridden value's file is not read.
  if (const Override* o = overrides_ ? overrides_->take(c.path_) : nullptr) {
    node = o->node;
    c.overridden_ = true;
  }
  if (node.IsDefined() && node.Tag() == "!include") {
    if (!node.IsScalar()) c.fail("!include needs a file name, found " + found(node));
    if (!context_) c.fail("!include is not allowed here");
    std::filesystem::path resolved;
    node = context_->load(node.Scalar(), *file_, location_of(node, *file_), c.path_, &resolved, *include_chain_);
    auto chain = std::make_shared<std::vector<std::filesystem::path>>(*include_chain_);
    chain->push_back(resolved);
    c.include_chain_ = chain;
    c.file_ = std::make_shared<const std::filesystem::path>(resolved);
    c.parent_where_ = {resolved.string(), 1, 1};
  }
  c.node_ = node;
  // A mapping whose schema has its own `units` (an occupant file) switches the unit system.
  if (schema && node.IsMap() && schema->find("units")) {
    const YAML::Node u = static_cast<const YAML::Node&>(node)["units"];
    if (u.IsDefined() && u.IsScalar()) {
      if (u.Scalar() == "SI") c.units_ = UnitSystem::SI;
      if (u.Scalar() == "english") c.units_ = UnitSystem::English;
    }
  }
  return c;
}

Value Value::operator[](std::string_view key) const {
  const Field* f = schema_ ? schema_->find(key) : nullptr;
  if (!f)
    throw std::logic_error("deck::Value: '" + std::string(key) + "' is not a key of " +
                           (schema_ ? schema_->name : std::string("a non-mapping")));
  const YAML::Node& self = node_;
  // yaml-cpp returns an invalid "zombie" node for a missing key: most of its accessors (and
  // assignment to it) throw, so a missing key becomes a fresh undefined node instead.
  const bool has = self.IsDefined() && self.IsMap() && self[std::string(key)].IsDefined();
  YAML::Node n = has ? self[std::string(key)] : YAML::Node(YAML::NodeType::Undefined);
  return child(n, path_.empty() ? std::string(key) : path_ + "." + std::string(key), f, f->kind, f->schema);
}

std::vector<Value> Value::items() const {
  std::vector<Value> out;
  if (!present()) return out;
  if (!node_.IsSequence()) fail("expected a list, found " + found(node_));
  const Kind element = field_ ? field_->element : Kind::Map;
  for (size_t i = 0; i < node_.size(); ++i)
    out.push_back(child(node_[i], path_ + "[" + std::to_string(i) + "]", field_, element,
                        element == Kind::Map ? schema_ : nullptr));
  return out;
}

std::vector<std::pair<std::string, Value>> Value::entries() const {
  std::vector<std::pair<std::string, Value>> out;
  if (!present()) return out;
  if (!node_.IsMap()) fail("expected a mapping of names, found " + found(node_));
  const Kind element = field_ ? field_->element : Kind::Map;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    out.emplace_back(key, child(it->second, path_ + "." + key, field_, element,
                                element == Kind::Map ? schema_ : nullptr));
  }
  return out;
}

YAML::Node Value::resolved_node() const {
  if (present()) return node_;
  if (field_ && !field_->default_text.empty() && kind_ == field_->kind) return YAML::Load(field_->default_text);
  fail("missing value");
}

void Value::fail(const std::string& message) const { throw InputError(where(), path_, message); }

std::string Value::text() const {
  const YAML::Node n = resolved_node();
  if (!n.IsScalar()) fail("expected a string, found " + found(n));
  // A block scalar (`>` or `|`) ends in a newline, never meaningful in a deck (it would show as a
  // missing glyph in frame titles and the PDF).
  std::string s = n.Scalar();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

bool Value::flag() const {
  const YAML::Node n = resolved_node();
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail("expected true or false, found " + found(n));
  return b;
}

long Value::integer() const {
  const YAML::Node n = resolved_node();
  double v = 0.0;
  if (!n.IsScalar() || !parse_number(n.Scalar(), &v) || v != std::floor(v) || std::abs(v) > 9.0e15)
    fail("expected an integer, found " + found(n));
  return static_cast<long>(v);
}

double Value::number() const {
  std::optional<Unit> unit;
  const YAML::Node n = unwrap(resolved_node(), &unit, sim::Quantity::Dimensionless);
  double v = 0.0;
  if (!n.IsScalar() || !parse_number(n.Scalar(), &v) || !std::isfinite(v)) fail("expected a number, found " + found(n));
  return v;
}

YAML::Node Value::unwrap(const YAML::Node& n, std::optional<Unit>* unit, sim::Quantity q) const {
  if (!n.IsMap() || !n["value"].IsDefined()) return n;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "value" && k != "unit" && k != "assumed" && k != "note" && k != "source")
      throw InputError(location_of(it->first, *file_), path_ + "." + k,
                       "unknown key '" + k + "' in an annotated value (expected value, unit, assumed, note, source)");
  }
  if (n["unit"].IsDefined()) {
    const YAML::Node u = n["unit"];
    try {
      *unit = parse_unit(u.Scalar(), units_);
    } catch (const std::invalid_argument& e) {
      throw InputError(location_of(u, *file_), path_ + ".unit", e.what());
    }
    if (!((*unit)->dim == quantity_info(q).dim))
      throw InputError(location_of(u, *file_), path_ + ".unit",
                       "expected a unit of " + std::string(quantity_info(q).name) + ", found '" + u.Scalar() +
                           "', which is " + with_article(describe_dimension((*unit)->dim)));
  }
  return n["value"];
}

double Value::scalar_quantity(const YAML::Node& given, sim::Quantity q, const std::string& what,
                              const std::optional<Unit>& outer_unit) const {
  const QuantityInfo& info = quantity_info(q);
  std::optional<Unit> own_unit = outer_unit;
  const YAML::Node n = unwrap(given, &own_unit, q);
  if (!n.IsScalar()) fail("expected " + what + ", found " + found(n));
  const std::string& s = n.Scalar();
  double v = 0.0;
  if (parse_number(s, &v)) {
    if (!std::isfinite(v)) fail("expected " + what + ", found " + found(n));
    return within_magnitude(v * (own_unit ? own_unit->factor : default_factor(q, units_)), q, what, n);
  }
  const char* begin = s.c_str();
  char* end = nullptr;
  v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v)) fail("expected " + what + ", found " + found(n));
  std::string unit_text(end);
  unit_text.erase(0, unit_text.find_first_not_of(' '));
  Unit unit;
  try {
    unit = parse_unit(unit_text, units_);
  } catch (const std::invalid_argument& e) {
    fail(std::string(e.what()) + " (expected " + what + ")");
  }
  if (!(unit.dim == info.dim))
    fail("expected " + what + ", found '" + s + "', which is " + with_article(describe_dimension(unit.dim)));
  return within_magnitude(v * unit.factor, q, what, n);
}

// A value in SI no larger than any seat or crash can hold: lengths within kMaxLength (a cabin is
// metres; the frames, the glTF export and the contact search work in single or double precision
// over the scene), anything else within kMaxMagnitude (steel's modulus is 2e11 Pa).
double Value::within_magnitude(double si, sim::Quantity q, const std::string& what, const YAML::Node& n) const {
  constexpr double kMaxLength = 1e4, kMaxMagnitude = 1e20;
  const bool length = quantity_info(q).dim == quantity_info(sim::Quantity::Length).dim;
  const double bound = length ? kMaxLength : kMaxMagnitude;
  if (std::isfinite(si) && std::abs(si) <= bound) return si;
  std::ostringstream b;
  b << bound << " " << quantity_info(q).si_unit;
  fail("expected " + what + " of magnitude at most " + b.str() + ", found " + found(n));
}

double Value::child_quantity(const YAML::Node& n, sim::Quantity q) const {
  return scalar_quantity(n, q, with_article(quantity_info(q).name));
}

double Value::quantity() const {
  const sim::Quantity q = field_ ? field_->quantity : sim::Quantity::Dimensionless;
  return scalar_quantity(resolved_node(), q, with_article(quantity_info(q).name));
}

std::optional<double> Value::optional_quantity() const {
  if (!available()) return std::nullopt;
  return quantity();
}

Eigen::Vector3d Value::vec3() const {
  const sim::Quantity q = field_ ? field_->quantity : sim::Quantity::Dimensionless;
  std::optional<Unit> unit;
  const YAML::Node n = unwrap(resolved_node(), &unit, q);
  const std::string what = "a list of 3 " + std::string(quantity_info(q).name) + " values";
  if (!n.IsSequence() || n.size() != 3) fail("expected " + what + ", found " + found(n));
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[i] = scalar_quantity(n[i], q, what, unit);
  return out;
}

Eigen::Matrix3d Value::rotation() const {
  const YAML::Node n = resolved_node();
  const char* expected = "expected a rotation ({rotations: [[axis, angle], ...]}, {matrix: [[...], [...], [...]]} "
                         "or {euler_zyx: [yaw, pitch, roll]})";
  if (!n.IsMap()) fail(std::string(expected) + ", found " + found(n));
  int forms = 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const std::string angle = "an angle";
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    const YAML::Node v = it->second;
    const Value at = child(v, path_ + "." + k, field_, Kind::Rotation, nullptr);
    if (k == "note" || k == "source" || k == "assumed") continue;
    ++forms;
    if (k == "rotations") {
      if (!v.IsSequence()) at.fail("expected a list of [axis, angle], found " + found(v));
      for (size_t i = 0; i < v.size(); ++i) {
        const Value item = child(v[i], at.path() + "[" + std::to_string(i) + "]", field_, Kind::Rotation, nullptr);
        if (!v[i].IsSequence() || v[i].size() != 2 || !v[i][0].IsScalar())
          item.fail("expected [axis, angle] with axis x, y or z, found " + found(v[i]));
        const std::string axis = v[i][0].Scalar();
        if (axis != "x" && axis != "y" && axis != "z") item.fail("expected axis x, y or z, found '" + axis + "'");
        const double a = item.scalar_quantity(v[i][1], sim::Quantity::Angle, angle);
        const Eigen::Vector3d e = axis == "x" ? Eigen::Vector3d::UnitX() : axis == "y" ? Eigen::Vector3d::UnitY()
                                                                                      : Eigen::Vector3d::UnitZ();
        R = R * Eigen::AngleAxisd(a, e).toRotationMatrix();  // intrinsic: about the rotated axis
      }
    } else if (k == "matrix") {
      if (!v.IsSequence() || v.size() != 3) at.fail("expected 3 rows of 3 numbers, found " + found(v));
      for (int r = 0; r < 3; ++r) {
        if (!v[r].IsSequence() || v[r].size() != 3) at.fail("expected 3 rows of 3 numbers");
        for (int c = 0; c < 3; ++c) {
          double x = 0;
          if (!v[r][c].IsScalar() || !parse_number(v[r][c].Scalar(), &x)) at.fail("expected 3 rows of 3 numbers");
          R(r, c) = x;
        }
      }
      // Printed cosine matrices carry 4 decimals: orthonormal to 1e-3, then re-orthonormalised.
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 || R.determinant() < 0)
        at.fail("the matrix is not a rotation (orthonormal, determinant +1) to 1e-3");
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
      R = svd.matrixU() * svd.matrixV().transpose();
    } else if (k == "euler_zyx") {
      if (!v.IsSequence() || v.size() != 3) at.fail("expected [yaw, pitch, roll], found " + found(v));
      const double yaw = at.scalar_quantity(v[0], sim::Quantity::Angle, angle);
      const double pitch = at.scalar_quantity(v[1], sim::Quantity::Angle, angle);
      const double roll = at.scalar_quantity(v[2], sim::Quantity::Angle, angle);
      R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
    } else {
      at.fail("unknown key '" + k + "' in a rotation (expected rotations, matrix or euler_zyx)");
    }
  }
  if (forms != 1) fail(std::string(expected) + ": give exactly one form");
  return R;
}

std::string Value::choice() const {
  const std::string s = text();
  const std::vector<std::string>& choices = field_->choices;
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string message = "expected one of " + join(choices) + "; found '" + s + "'";
  if (const std::optional<std::string> near = closest_name(s, choices)) message += "; did you mean '" + *near + "'?";
  fail(message);
}

Table1D Value::table(Table1D::Outside outside) const {
  return table_as(field_->x_quantity, field_->quantity, outside);
}

Table1D Value::table_as(sim::Quantity qx, sim::Quantity qy, Table1D::Outside outside) const {
  const YAML::Node n = resolved_node();
  const std::string what_x = with_article(quantity_info(qx).name), what_y = with_article(quantity_info(qy).name);
  std::vector<double> x, y;
  std::vector<SourceLocation> where_x;
  if (n.IsSequence()) {
    // [[x, y], [x, y], ...]
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node p = n[i];
      if (!p.IsSequence() || p.size() != 2)
        child(p, path_ + "[" + std::to_string(i) + "]", field_, Kind::Table, nullptr)
            .fail("expected a point [x, y], found " + found(p));
      const Value point = child(p, path_ + "[" + std::to_string(i) + "]", field_, Kind::Table, nullptr);
      x.push_back(point.scalar_quantity(p[0], qx, what_x));
      y.push_back(point.scalar_quantity(p[1], qy, what_y));
      where_x.push_back(location_of(p, *file_));
    }
  } else if (n.IsMap()) {
    // {x: [...], y: [...], x_unit: ms, y_unit: g}
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != "x" && k != "y" && k != "x_unit" && k != "y_unit" && k != "outside" && k != "source" &&
          k != "assumed" && k != "note")
        child(it->first, path_ + "." + k, field_, Kind::Table, nullptr)
            .fail("unknown key '" + k + "' in a table (expected x, y, x_unit, y_unit, outside)");
    }
    if (n["outside"].IsDefined()) {
      const std::string o = n["outside"].Scalar();
      if (o == "hold") outside = Table1D::Outside::Hold;
      else if (o == "linear") outside = Table1D::Outside::Linear;
      else if (o == "zero") outside = Table1D::Outside::Zero;
      else child(n["outside"], path_ + ".outside", field_, Kind::Table, nullptr)
               .fail("expected one of hold, linear, zero; found '" + o + "'");
    }
    const YAML::Node xs = n["x"], ys = n["y"];
    if (!xs.IsDefined() || !ys.IsDefined()) fail("a table needs both x and y lists");
    if (!xs.IsSequence() || !ys.IsSequence()) fail("table x and y must be lists");
    if (xs.size() != ys.size())
      fail("table has " + std::to_string(xs.size()) + " x values but " + std::to_string(ys.size()) + " y values");
    auto unit_of = [&](const char* key, sim::Quantity q) -> std::optional<Unit> {
      const YAML::Node u = n[key];
      if (!u.IsDefined()) return std::nullopt;
      const Value uv = child(u, path_ + "." + key, field_, Kind::String, nullptr);
      Unit parsed;
      try {
        parsed = parse_unit(uv.text(), units_);
      } catch (const std::invalid_argument& e) {
        uv.fail(e.what());
      }
      if (!(parsed.dim == quantity_info(q).dim))
        uv.fail("expected a unit of " + std::string(quantity_info(q).name) + ", found '" + uv.text() + "', which is " +
                with_article(describe_dimension(parsed.dim)));
      return parsed;
    };
    const std::optional<Unit> ux = unit_of("x_unit", qx), uy = unit_of("y_unit", qy);
    for (size_t i = 0; i < xs.size(); ++i) {
      const Value px = child(xs[i], path_ + ".x[" + std::to_string(i) + "]", field_, Kind::Table, nullptr);
      const Value py = child(ys[i], path_ + ".y[" + std::to_string(i) + "]", field_, Kind::Table, nullptr);
      x.push_back(ux ? px.number() * ux->factor : px.scalar_quantity(xs[i], qx, what_x));
      y.push_back(uy ? py.number() * uy->factor : py.scalar_quantity(ys[i], qy, what_y));
      where_x.push_back(location_of(xs[i], *file_));
    }
  } else {
    fail("expected a table ([[x, y], ...] or {x: [...], y: [...]}), found " + found(n));
  }
  if (x.size() < 2) fail("a table needs at least 2 points, found " + std::to_string(x.size()));
  for (size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw InputError(where_x[i], path_,
                       "table x values must increase: point " + std::to_string(i) + " does not come after point " +
                           std::to_string(i - 1));
  return Table1D(std::move(x), std::move(y), outside);
}

// ---------------------------------------------------------------------------------------------

std::string describe_expected(const Field& f, UnitSystem units) {
  switch (f.kind) {
    case Kind::Quantity: {
      const QuantityInfo& info = quantity_info(f.quantity);
      return with_article(info.name) + " (" + (units == UnitSystem::SI ? info.si_unit : info.english_unit) +
             " by default, or a string with a unit)";
    }
    case Kind::Enum: return "one of " + join(f.choices);
    case Kind::Map: return "a mapping (" + f.schema->name + ")";
    case Kind::List: return "a list";
    default: return "a value";
  }
}

namespace {

void check_range(const Value& v, double si, const Field& f) {
  const bool below = f.min && (f.min_exclusive ? !(si > *f.min) : !(si >= *f.min));
  const bool above = f.max && !(si <= *f.max);
  if (!below && !above) return;
  // "expected a mass > 0 kg", "expected a length >= 0 in", "expected coefficient >= 0".
  std::string name = f.kind == Kind::Quantity ? with_article(quantity_info(f.quantity).name) : f.key;
  if (f.key == "mass" || f.key == "weight") name = with_article(f.key);
  std::string bound;
  if (below && !f.max) bound = std::string(f.min_exclusive ? "> " : ">= ") + format_bound(*f.min, f, v.units());
  else if (above && !f.min) bound = "<= " + format_bound(*f.max, f, v.units());
  else bound = "in [" + format_bound(*f.min, f, v.units()) + ", " + format_bound(*f.max, f, v.units()) + "]";
  v.fail("expected " + name + " " + bound + ", found " + found(v.node()));
}

void validate_scalar(const Value& v, const Field& f, Kind kind) {
  switch (kind) {
    case Kind::String:
      if (const auto problem = f.identifier ? name_problem(v.text()) : std::nullopt)
        v.fail("expected a name of at most " + std::to_string(kMaxNameLength) + " letters, digits, '_', '-', '+' or '.' "
               "(it becomes part of file and channel names), but " + *problem);
      break;
    case Kind::Bool: (void)v.flag(); break;
    case Kind::Integer: check_range(v, static_cast<double>(v.integer()), f); break;
    case Kind::Number: check_range(v, v.number(), f); break;
    case Kind::Quantity: check_range(v, v.quantity(), f); break;
    case Kind::Enum: (void)v.choice(); break;
    case Kind::Vec3: (void)v.vec3(); break;
    case Kind::Table: (void)v.table(Table1D::Outside::Hold); break;
    case Kind::Rotation: (void)v.rotation(); break;
    default: break;  // Any: documentation, not read
  }
}

void validate_mapping(const Value& v) {
  const YAML::Node& n = v.node();
  const std::string what = v.schema()->name;
  if (!n.IsMap()) v.fail("expected a mapping (" + what + "), found " + found(n));
  std::map<std::string, int> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const YAML::Node key = it->first;
    const SourceLocation at = location_of(key, v.file());
    const std::string k = key.IsScalar() ? key.Scalar() : std::string();
    const std::string key_path = v.path().empty() ? k : v.path() + "." + k;
    if (!key.IsScalar()) throw InputError(at, v.path(), "expected a key name, found " + found(key));
    if (auto [pos, fresh] = seen.emplace(k, at.line); !fresh)
      throw InputError(at, key_path, "duplicate key '" + k + "' (first at line " + std::to_string(pos->second) + ")");
    if (!v.schema()->find(k)) {
      std::string message = "unknown key '" + k + "' in " + what;
      if (auto s = v.schema()->suggest(k)) message += "; did you mean '" + *s + "'?";
      throw InputError(at, key_path, message);
    }
  }
  for (const Field& f : v.schema()->fields) {
    const Value c = v[f.key];
    // A required key must be written; `~` counts as written (a root segment's parent is ~).
    if (f.required && !c.node().IsDefined()) v.fail("missing required key '" + f.key + "' (" + f.doc + ")");
    if (!c.present()) continue;
    validate(c);
  }
}

}  // namespace

void validate(const Value& v) {
  if (!v.present()) return;
  switch (v.kind()) {
    case Kind::Map: validate_mapping(v); break;
    case Kind::StringOrMap:
      if (v.node().IsMap()) validate_mapping(v);
      else (void)v.text();
      break;
    case Kind::List:
      for (const Value& item : v.items()) validate(item);
      break;
    case Kind::Dictionary:
      for (const auto& [name, item] : v.entries()) validate(item);
      break;
    default: validate_scalar(v, *v.field(), v.kind()); break;
  }
}

}  // namespace sim::deck
