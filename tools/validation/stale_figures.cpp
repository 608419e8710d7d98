#include "tools/validation/stale_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace validation {

namespace {

using Segment = FigureText::Segment;
constexpr std::string_view kMinus = "\u2212";

std::string_view without_trailing_blanks(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    lines.push_back(without_trailing_blanks(text.substr(start, end - start)));
    start = end + 1;
  }
  return lines;
}

// The generated text's segments, line by line (literal text split at its newlines).
std::vector<std::vector<Segment>> segment_lines(const FigureText& generated) {
  std::vector<std::vector<Segment>> lines(1);
  for (const Segment& s : generated.segments()) {
    if (s.kind != Segment::Kind::Literal) {
      lines.back().push_back(s);
      continue;
    }
    for (size_t start = 0;;) {
      const size_t end = s.text.find('\n', start);
      const std::string piece = s.text.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (!piece.empty()) lines.back().push_back({Segment::Kind::Literal, piece, 0.0, 0, {}});
      if (end == std::string::npos) break;
      lines.emplace_back();
      start = end + 1;
    }
  }
  if (lines.back().empty()) lines.pop_back();  // the text's final newline
  for (std::vector<Segment>& line : lines)
    if (!line.empty() && line.back().kind == Segment::Kind::Literal) {
      line.back().text = std::string(without_trailing_blanks(line.back().text));
      if (line.back().text.empty()) line.pop_back();
    }
  return lines;
}

bool digit(std::string_view s, size_t i) { return i < s.size() && s[i] >= '0' && s[i] <= '9'; }

// The number printed at s[at...]: digits with comma thousands groups (one to three leading
// digits, then groups of exactly three) and decimals, after U+2212 when negative and "+" when
// printed signed.
struct Printed {
  size_t end = 0;
  double value = 0.0;
  int decimals = 0;
};
std::optional<Printed> number_at(std::string_view s, size_t at) {
  const bool minus = s.substr(at, kMinus.size()) == kMinus, plus = !minus && at < s.size() && s[at] == '+';
  size_t j = minus ? at + kMinus.size() : plus ? at + 1 : at;
  if (!digit(s, j)) return std::nullopt;
  std::string plain;
  const size_t lead = j;
  while (digit(s, j)) plain += s[j++];
  if (j - lead <= 3)
    while (j < s.size() && s[j] == ',' && digit(s, j + 1) && digit(s, j + 2) && digit(s, j + 3) && !digit(s, j + 4)) {
      plain.append(s.substr(j + 1, 3));
      j += 4;
    }
  Printed p;
  if (j < s.size() && s[j] == '.' && digit(s, j + 1)) {
    plain += s[j++];
    while (digit(s, j)) {
      plain += s[j++];
      ++p.decimals;
    }
  }
  p.end = j;
  p.value = (minus ? -1.0 : 1.0) * std::stod(plain);
  return p;
}

std::string tolerance_text(const Tolerance& t) {
  if (t.relative == 0.0 && t.absolute == 0.0) return "the same value asked";
  char b[80];
  if (t.relative > 0.0 && t.absolute > 0.0)
    std::snprintf(b, sizeof b, "within %g %% or %g asked", 100.0 * t.relative, t.absolute);
  else if (t.relative > 0.0)
    std::snprintf(b, sizeof b, "within %g %% asked", 100.0 * t.relative);
  else
    std::snprintf(b, sizeof b, "within %g asked", t.absolute);
  return b;
}

// What is stale in one committed line against its generated segments; "" when it is current.
std::string stale_in(std::string_view committed, const std::vector<Segment>& generated) {
  std::string why;
  size_t at = 0;
  for (const Segment& g : generated) {
    if (g.kind == Segment::Kind::Literal) {
      if (committed.substr(at, g.text.size()) != g.text) return "the text differs from column " + std::to_string(at + 1);
      at += g.text.size();
      continue;
    }
    const std::optional<Printed> c = number_at(committed, at);
    if (!c) return "no number at column " + std::to_string(at + 1) + " where the generator prints " + g.text;
    const std::string printed(committed.substr(at, c->end - at));
    at = c->end;
    std::string stale;
    if (c->decimals != g.decimals) {
      stale = printed + " has " + std::to_string(c->decimals) + " decimals, the generator prints " + g.text;
    } else {
      const double allowed = std::max(g.tolerance.relative * std::abs(g.value), g.tolerance.absolute) +
                             0.5 * std::pow(10.0, -c->decimals) * (1.0 + 1e-9);
      char now[64];
      std::snprintf(now, sizeof now, "%.6g", g.value);
      if (std::abs(c->value - g.value) > allowed) stale = printed + " against " + now + " now, " + tolerance_text(g.tolerance);
    }
    if (!stale.empty()) why += (why.empty() ? "" : "; ") + stale;
  }
  if (at != committed.size()) return "the committed line goes on past the generated one, from column " + std::to_string(at + 1);
  return why;
}

}  // namespace

std::vector<StaleFigure> stale_figures(std::string_view committed, const FigureText& generated) {
  const std::vector<std::string_view> old_lines = lines_of(committed);
  const std::vector<std::vector<Segment>> new_lines = segment_lines(generated);
  std::vector<StaleFigure> stale;
  for (size_t k = 0; k < std::max(old_lines.size(), new_lines.size()); ++k) {
    StaleFigure s{k + 1, k < old_lines.size() ? std::string(old_lines[k]) : "", "", ""};
    if (k < new_lines.size())
      for (const Segment& g : new_lines[k]) s.generated += g.text;
    if (k >= old_lines.size())
      s.why = "the committed table lacks this line";
    else if (k >= new_lines.size())
      s.why = "the committed table has this line too many";
    else
      s.why = stale_in(old_lines[k], new_lines[k]);
    if (!s.why.empty()) stale.push_back(s);
  }
  return stale;
}

}  // namespace validation
