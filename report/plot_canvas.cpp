#include "report/plot_canvas.h"

#include <string>

namespace report {

Rgb palette(int index) {
  static const Rgb colors[] = {
      {0.000, 0.447, 0.698},  // blue
      {0.835, 0.369, 0.000},  // vermillion
      {0.000, 0.620, 0.451},  // bluish green
      {0.800, 0.475, 0.655},  // reddish purple
      {0.902, 0.624, 0.000},  // orange
      {0.337, 0.706, 0.914},  // sky blue
      {0.250, 0.250, 0.250},  // dark grey
      {0.600, 0.500, 0.100},  // olive
      {0.450, 0.200, 0.550},  // purple
      {0.550, 0.150, 0.150},  // brick
  };
  const int n = static_cast<int>(sizeof colors / sizeof colors[0]);
  return colors[((index % n) + n) % n];
}

Canvas::Canvas(cairo_t* cr, std::vector<DrawnText>* record) : cr_(cr), record_(record) {
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr_, fo);
  cairo_font_options_destroy(fo);
}

void Canvas::select_font(double size, bool bold) const {
  cairo_select_font_face(cr_, kFontFamily, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
}

double Canvas::text_width(std::string_view text, double size, bool bold) const {
  select_font(size, bold);
  const std::string s(text);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  return e.x_advance;
}

double Canvas::text(double x, double y, std::string_view text, double size, Align align, bool bold, bool vertical) {
  if (text.empty()) return 0.0;
  const double w = text_width(text, size, bold);
  const double shift = align == Align::Left ? 0.0 : align == Align::Center ? -0.5 * w : -w;
  const std::string s(text);
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  if (vertical) cairo_rotate(cr_, -1.5707963267948966);
  cairo_move_to(cr_, shift, 0.0);
  cairo_show_text(cr_, s.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
  if (record_) record_->push_back({x, y, size, align, bold, vertical, s});
  return w;
}

Canvas::Advances& Canvas::advances_for(double size, bool bold) const {
  select_font(size, bold);
  return advances_[{size, bold}];
}

double Canvas::advance(Advances& table, std::string_view ch) const {
  const auto lead = static_cast<unsigned char>(ch[0]);
  if (ch.size() == 1 && lead < 128 && table.ascii[lead] >= 0.0) return table.ascii[lead];
  if (lead >= 128)
    if (const auto it = table.other.find(std::string(ch)); it != table.other.end()) return it->second;
  const std::string s(ch);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  if (ch.size() == 1 && lead < 128) table.ascii[lead] = e.x_advance;
  else table.other.emplace(s, e.x_advance);
  return e.x_advance;
}

namespace {

// Bytes of the character that starts at text[i]: its lead byte and the continuation bytes after
// it (at most 4 in all), so a cut never splits a UTF-8 sequence.
size_t character_length(std::string_view text, size_t i) {
  size_t n = 1;
  while (n < 4 && i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) ++n;
  return n;
}

// A sum of advances is compared with the width less this much (pt): the sum and Cairo's own
// accumulation of the same advances may differ in the last bits.
constexpr double kRoundOff = 1e-9;

}  // namespace

// Greedy, as the line-by-line measuring it replaces: a word joins the line when the line with it
// fits; otherwise the line is done, and a word wider than `width` on its own is cut into pieces
// that each take as many characters as fit (at least one).
std::vector<std::string> Canvas::wrap(std::string_view text, double width, double size, bool bold) const {
  Advances& table = advances_for(size, bold);
  const double space = advance(table, " ");
  const double room = width - kRoundOff;
  std::vector<std::string> lines;
  std::string line;
  double line_w = 0.0;
  size_t i = 0;
  while (i <= text.size()) {
    size_t j = text.find(' ', i);
    if (j == std::string_view::npos) j = text.size();
    const std::string_view word = text.substr(i, j - i);
    double word_w = 0.0;
    for (size_t k = 0; k < word.size(); k += character_length(word, k))
      word_w += advance(table, word.substr(k, character_length(word, k)));
    const double candidate_w = line.empty() ? word_w : line_w + space + word_w;
    if (candidate_w <= room) {
      if (!line.empty()) line += ' ';
      line += word;
      line_w = candidate_w;
    } else {
      if (!line.empty()) lines.push_back(std::move(line));
      line.clear();
      // A word wider than the column: pieces of as many whole characters as fit.
      size_t start = 0;
      while (word_w > room && start < word.size()) {
        size_t end = start;
        double piece_w = 0.0;
        while (end < word.size()) {
          const size_t n = character_length(word, end);
          const double w = advance(table, word.substr(end, n));
          if (end > start && piece_w + w > room) break;
          piece_w += w;
          end += n;
        }
        if (end >= word.size()) break;  // the rest fits: it starts the next line
        lines.emplace_back(word.substr(start, end - start));
        word_w -= piece_w;
        start = end;
      }
      line.assign(word.substr(start));
      line_w = word_w;
    }
    i = j + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(std::move(line));
  return lines;
}

std::string Canvas::fit(std::string_view text, double width, double size, bool bold) const {
  Advances& table = advances_for(size, bold);
  const double room = width - kRoundOff;
  double total = 0.0;
  for (size_t k = 0; k < text.size(); k += character_length(text, k))
    total += advance(table, text.substr(k, character_length(text, k)));
  if (total <= room) return std::string(text);
  const std::string ellipsis = "\u2026";
  double used = advance(table, ellipsis);
  size_t end = 0;
  while (end < text.size()) {
    const size_t n = character_length(text, end);
    const double w = advance(table, text.substr(end, n));
    if (used + w > room) break;
    used += w;
    end += n;
  }
  return std::string(text.substr(0, end)) + ellipsis;
}

void Canvas::set_color(const Rgb& c, double alpha) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }

void Canvas::set_dash(Dash dash, double width) const {
  cairo_set_line_width(cr_, width);
  if (dash == Dash::Solid) {
    cairo_set_dash(cr_, nullptr, 0, 0.0);
  } else if (dash == Dash::Dashed) {
    const double d[] = {5.0 * width, 3.0 * width};
    cairo_set_dash(cr_, d, 2, 0.0);
  } else {
    const double d[] = {1.0 * width, 2.0 * width};
    cairo_set_dash(cr_, d, 2, 0.0);
  }
}

}  // namespace report
