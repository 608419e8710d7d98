#include "report/pdf_writer.h"

#include <cairo-pdf.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include "report/plot_canvas.h"
#include "report/plot_draw.h"

namespace report {
namespace {

constexpr double kTextWidth = kPageWidth - 2.0 * kMarginX;
constexpr double kBodySize = 9.0;
constexpr double kBodyLine = 12.5;
constexpr double kCellSize = 7.8;
constexpr double kCellLine = 10.0;
constexpr double kCellPad = 3.0;
const Rgb kInk{0.12, 0.14, 0.16};
const Rgb kMuted{0.36, 0.39, 0.42};
const Rgb kAccent{0.04, 0.36, 0.68};
const Rgb kPass{0.07, 0.39, 0.16};
const Rgb kFail{0.70, 0.07, 0.06};
const Rgb kFailBg{0.99, 0.91, 0.905};
const Rgb kBand{0.955, 0.965, 0.973};
const Rgb kRule{0.80, 0.84, 0.87};

using Draw = std::function<void(Canvas&)>;

struct Outline {
  std::string title;
  int page = 0;  // 0-based
  double y = 0.0;
};

// Lays blocks out top to bottom and collects, per page, the drawing to do; drawing happens
// once the page count is known (for "Page n of N").
class Layout {
 public:
  explicit Layout(Canvas& measure) : m_(measure) { pages_.emplace_back(); }

  double y() const { return y_; }
  bool page_empty() const { return y_ == kContentTop; }
  double room() const { return kContentBottom - y_; }
  void new_page() {
    pages_.emplace_back();
    y_ = kContentTop;
  }
  void ensure(double h) {
    if (h > room() && !page_empty()) new_page();
  }
  void place(double h, Draw d) {
    pages_.back().push_back(std::move(d));
    y_ += h;
  }
  void skip(double h) { y_ = std::min(kContentBottom, y_ + h); }
  Canvas& measure() { return m_; }
  const std::vector<std::vector<Draw>>& pages() const { return pages_; }
  int page_index() const { return static_cast<int>(pages_.size()) - 1; }
  std::vector<Outline> outline;

 private:
  Canvas& m_;
  std::vector<std::vector<Draw>> pages_;
  double y_ = kContentTop;
};

Rgb style_color(Style s) {
  switch (s) {
    case Style::Pass: return kPass;
    case Style::Fail: return kFail;
    case Style::Note: return kMuted;
    default: return kInk;
  }
}
bool style_bold(Style s) { return s == Style::Pass || s == Style::Fail || s == Style::Strong; }

void lay_title(Layout& L, const Document& doc) {
  const bool neutral = neutral_verdict(doc);
  const Rgb vc = neutral ? kAccent : doc.pass ? kPass : kFail;
  const double badge_w = std::max(90.0, L.measure().text_width(doc.verdict, 15.0, true) + 28.0);
  const auto title = L.measure().wrap(doc.title, kTextWidth - badge_w - 16.0, 17.0, true);
  const auto sub = L.measure().wrap(doc.subtitle, kTextWidth - badge_w - 16.0, 10.5);
  const double h = title.size() * 21.0 + sub.size() * 14.0 + 22.0;
  const double y0 = L.y();
  L.place(h, [=, &doc](Canvas& c) {
    double y = y0 + 16.0;
    c.set_color(kInk);
    for (const std::string& line : title) c.text(kMarginX, y, line, 17.0, Align::Left, true), y += 21.0;
    c.set_color(kMuted);
    for (const std::string& line : sub) c.text(kMarginX, y, line, 10.5), y += 14.0;
    cairo_t* cr = c.cr();
    const double bx = kPageWidth - kMarginX - badge_w, by = y0 + 2.0;
    c.set_color(vc, 0.12);
    cairo_rectangle(cr, bx, by, badge_w, 30.0);
    cairo_fill(cr);
    c.set_color(vc);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, bx, by, badge_w, 30.0);
    cairo_stroke(cr);
    c.text(bx + 0.5 * badge_w, by + 20.5, doc.verdict, 15.0, Align::Center, true);
    c.set_color(kAccent);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, kMarginX, y0 + h - 6.0);
    cairo_line_to(cr, kPageWidth - kMarginX, y0 + h - 6.0);
    cairo_stroke(cr);
  });
}

void lay_heading(Layout& L, const std::string& text) {
  L.ensure(26.0 + 90.0);  // keep the heading with the start of what follows
  const double y0 = L.y();
  L.outline.push_back({text, L.page_index(), y0});
  L.place(28.0, [=](Canvas& c) {
    c.set_color(kAccent);
    c.text(kMarginX, y0 + 15.0, text, 13.0, Align::Left, true);
    cairo_set_line_width(c.cr(), 0.7);
    c.set_color(kRule);
    cairo_move_to(c.cr(), kMarginX, y0 + 20.0);
    cairo_line_to(c.cr(), kPageWidth - kMarginX, y0 + 20.0);
    cairo_stroke(c.cr());
  });
}

void lay_paragraph(Layout& L, const Paragraph& p) {
  const bool boxed = p.style == Style::Pass || p.style == Style::Fail;
  const double inset = boxed ? 10.0 : 0.0;
  const double size = p.style == Style::Note ? 8.0 : kBodySize;
  const auto lines = L.measure().wrap(p.text, kTextWidth - 2.0 * inset, size, style_bold(p.style));
  for (size_t i = 0; i < lines.size(); ++i) {
    const bool first = i == 0, last = i + 1 == lines.size();
    const double h = kBodyLine + (boxed && first ? 4.0 : 0.0) + (boxed && last ? 4.0 : 0.0);
    L.ensure(h);
    const double y0 = L.y();
    const std::string line = lines[i];
    L.place(h, [=](Canvas& c) {
      const double top = boxed && first ? 4.0 : 0.0;
      if (boxed) {
        c.set_color(p.style == Style::Fail ? kFailBg : Rgb{0.90, 0.957, 0.918});
        cairo_rectangle(c.cr(), kMarginX, y0, kTextWidth, h);
        cairo_fill(c.cr());
        c.set_color(style_color(p.style));
        cairo_rectangle(c.cr(), kMarginX, y0, 3.0, h);
        cairo_fill(c.cr());
      }
      c.set_color(style_color(p.style));
      c.text(kMarginX + inset, y0 + top + 9.0, line, size, Align::Left, style_bold(p.style));
    });
  }
  L.skip(5.0);
}

std::vector<double> column_widths(const Table& t) {
  std::vector<double> w = t.widths;
  w.resize(t.header.size(), 1.0);
  double sum = 0.0;
  for (double v : w) sum += v;
  for (double& v : w) v = v / sum * kTextWidth;
  return w;
}

struct LaidRow {
  std::vector<std::vector<std::string>> lines;  // per cell
  double height = 0.0;
};

LaidRow lay_row(Canvas& m, const std::vector<std::string>& texts, const std::vector<Style>& styles, const std::vector<double>& w,
                bool header) {
  LaidRow r;
  size_t most = 1;
  for (size_t c = 0; c < w.size(); ++c) {
    const std::string text = c < texts.size() ? texts[c] : "";
    const bool bold = header || (c < styles.size() && style_bold(styles[c]));
    r.lines.push_back(m.wrap(text, w[c] - 2.0 * kCellPad, kCellSize, bold));
    most = std::max(most, r.lines.back().size());
  }
  r.height = static_cast<double>(most) * kCellLine + 2.0 * kCellPad;
  return r;
}

void draw_row(Canvas& c, const LaidRow& r, const std::vector<Style>& styles, const Table& t, const std::vector<double>& w,
              double y0, bool header, bool fail) {
  cairo_t* cr = c.cr();
  if (header || fail) {
    c.set_color(header ? kBand : kFailBg);
    cairo_rectangle(cr, kMarginX, y0, kTextWidth, r.height);
    cairo_fill(cr);
  }
  double x = kMarginX;
  for (size_t col = 0; col < w.size(); ++col) {
    const Style st = header ? Style::Strong : col < styles.size() ? styles[col] : Style::Normal;
    const bool numeric = col < t.numeric.size() && t.numeric[col];
    c.set_color(header ? kInk : style_color(st));
    double y = y0 + kCellPad + 7.6;
    for (const std::string& line : r.lines[col]) {
      if (numeric) c.text(x + w[col] - kCellPad, y, line, kCellSize, Align::Right, header || style_bold(st));
      else c.text(x + kCellPad, y, line, kCellSize, Align::Left, header || style_bold(st));
      y += kCellLine;
    }
    x += w[col];
  }
  c.set_color(header ? kInk : kRule);
  cairo_set_line_width(cr, header ? 0.9 : 0.5);
  cairo_move_to(cr, kMarginX, y0 + r.height);
  cairo_line_to(cr, kMarginX + kTextWidth, y0 + r.height);
  cairo_stroke(cr);
}

void lay_table(Layout& L, const Table& t) {
  const std::vector<double> w = column_widths(t);
  const std::vector<Style> header_styles(t.header.size(), Style::Strong);
  const LaidRow head = lay_row(L.measure(), t.header, header_styles, w, true);
  std::vector<LaidRow> rows;
  std::vector<std::vector<Style>> styles;
  for (const auto& row : t.rows) {
    std::vector<std::string> texts;
    std::vector<Style> st;
    for (const Cell& cell : row) texts.push_back(cell.text), st.push_back(cell.style);
    rows.push_back(lay_row(L.measure(), texts, st, w, false));
    styles.push_back(st);
  }
  bool first_part = true;
  size_t i = 0;
  do {
    // A caption wider than the text column wraps instead of running off the page.
    const std::vector<std::string> caption = L.measure().wrap(t.caption + (first_part ? "" : " (continued)"), kTextWidth, 8.6, true);
    const double caption_h = 4.0 + 11.0 * static_cast<double>(caption.size());
    const double first_row = i < rows.size() ? rows[i].height : 0.0;
    L.ensure(caption_h + head.height + first_row);
    const double y0 = L.y();
    L.place(caption_h, [=](Canvas& c) {
      c.set_color(kInk);
      for (size_t k = 0; k < caption.size(); ++k)
        c.text(kMarginX, y0 + 10.0 + 11.0 * static_cast<double>(k), caption[k], 8.6, Align::Left, true);
    });
    const double yh = L.y();
    L.place(head.height, [=, &t](Canvas& c) { draw_row(c, head, header_styles, t, w, yh, true, false); });
    // Rows until the page is full; a row is never split (one taller than a page goes alone).
    size_t placed = 0;
    while (i < rows.size() && (rows[i].height <= L.room() || placed == 0)) {
      ++placed;
      const double yr = L.y();
      const bool fail = i < t.row_fail.size() && t.row_fail[i];
      const LaidRow row = rows[i];
      const std::vector<Style> st = styles[i];
      L.place(row.height, [=, &t](Canvas& c) { draw_row(c, row, st, t, w, yr, false, fail); });
      ++i;
    }
    first_part = false;
    if (i < rows.size()) L.new_page();
  } while (i < rows.size());
  L.skip(10.0);
}

void lay_figure(Layout& L, const Figure& f) {
  const auto caption = L.measure().wrap(f.caption, kTextWidth, 7.8);
  const double h = f.height + caption.size() * 10.0 + 12.0;
  L.ensure(h);
  const double y0 = L.y();
  L.place(h, [=, &f](Canvas& c) {
    draw_figure(c, kMarginX, y0, f);
    c.set_color(kMuted);
    double y = y0 + f.height + 9.0;
    for (const std::string& line : caption) c.text(kMarginX, y, line, 7.8), y += 10.0;
  });
}

using SurfacePtr = std::shared_ptr<cairo_surface_t>;

SurfacePtr load_png(const std::filesystem::path& p) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return nullptr;
  }
  return SurfacePtr(s, cairo_surface_destroy);
}

// Frames are embedded at no more than kImagePixelsPerPoint (2.5 px/pt = 180 dpi, sharp in print)
// of their width on the page: a 800-px frame on a 160-pt contact-sheet cell is halved, which
// quarters the pixels Cairo deflates into the PDF (most of the report's time; docs/performance.md).
constexpr double kImagePixelsPerPoint = 2.5;

SurfacePtr fit_resolution(const SurfacePtr& img, double width_pt) {
  const int iw = cairo_image_surface_get_width(img.get()), ih = cairo_image_surface_get_height(img.get());
  const int w = static_cast<int>(std::ceil(width_pt * kImagePixelsPerPoint));
  if (iw <= w) return img;
  const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(ih) * w / iw)));
  cairo_surface_t* out = cairo_image_surface_create(cairo_image_surface_get_format(img.get()), w, h);
  cairo_t* cr = cairo_create(out);
  cairo_scale(cr, static_cast<double>(w) / iw, static_cast<double>(h) / ih);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr);
  cairo_destroy(cr);
  return SurfacePtr(out, cairo_surface_destroy);
}

void draw_image(Canvas& c, const SurfacePtr& img, double x, double y, double w, double h) {
  cairo_t* cr = c.cr();
  const double sx = w / cairo_image_surface_get_width(img.get());
  const double sy = h / cairo_image_surface_get_height(img.get());
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_scale(cr, sx, sy);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
  c.set_color(kRule);
  cairo_set_line_width(cr, 0.5);
  cairo_rectangle(cr, x, y, w, h);
  cairo_stroke(cr);
}

void lay_image(Layout& L, const Image& im) {
  const SurfacePtr img = load_png(im.png);
  if (!img) {
    lay_paragraph(L, {"Image " + im.png.string() + " could not be read.", Style::Note});
    return;
  }
  const double iw = cairo_image_surface_get_width(img.get()), ih = cairo_image_surface_get_height(img.get());
  const double max_h = 0.55 * (kContentBottom - kContentTop);
  const double scale = std::min(kTextWidth / iw, max_h / ih);
  const double w = iw * scale, h = ih * scale;
  L.ensure(h + 24.0);
  const double y0 = L.y();
  const std::string caption = im.caption;
  L.place(h + 24.0, [=](Canvas& c) {
    draw_image(c, img, kMarginX + 0.5 * (kTextWidth - w), y0, w, h);
    c.set_color(kMuted);
    c.text(kMarginX, y0 + h + 12.0, caption, 7.8);
  });
}

void lay_frames(Layout& L, const FrameSheet& sheet) {
  constexpr int kColumns = 3;
  constexpr double kGap = 8.0;
  const double cw = (kTextWidth - (kColumns - 1) * kGap) / kColumns;
  for (size_t i = 0; i < sheet.items.size(); i += kColumns) {
    std::vector<std::pair<SurfacePtr, std::string>> row;
    double row_h = 0.0;
    for (size_t j = i; j < std::min(sheet.items.size(), i + kColumns); ++j) {
      SurfacePtr img = load_png(sheet.items[j].png);
      if (img) img = fit_resolution(img, cw);
      if (img) row_h = std::max(row_h, cw * cairo_image_surface_get_height(img.get()) / cairo_image_surface_get_width(img.get()));
      row.emplace_back(img, sheet.items[j].label);
    }
    if (row_h == 0.0) row_h = cw * 0.75;
    const double h = row_h + 18.0;
    L.ensure(h);
    const double y0 = L.y();
    L.place(h, [=](Canvas& c) {
      for (size_t k = 0; k < row.size(); ++k) {
        const double x = kMarginX + static_cast<double>(k) * (cw + kGap);
        if (row[k].first) {
          const double ih = cw * cairo_image_surface_get_height(row[k].first.get()) / cairo_image_surface_get_width(row[k].first.get());
          draw_image(c, row[k].first, x, y0, cw, ih);
        } else {
          c.set_color(kMuted);
          c.text(x + 0.5 * cw, y0 + 0.5 * row_h, "(frame missing)", 8.0, Align::Center);
        }
        c.set_color(kInk);
        c.text(x + 0.5 * cw, y0 + row_h + 11.0, row[k].second, 8.2, Align::Center, true);
      }
    });
  }
  lay_paragraph(L, {sheet.caption, Style::Note});
}

void draw_page_frame(Canvas& c, const Document& doc, const std::string& running_title, int page, int pages) {
  cairo_t* cr = c.cr();
  c.set_color(kMuted);
  c.text(kMarginX, 36.0, running_title, 7.8, Align::Left, true);
  const Rgb vc = neutral_verdict(doc) ? kAccent : doc.pass ? kPass : kFail;
  c.set_color(vc);
  c.text(kPageWidth - kMarginX, 36.0, doc.verdict, 7.8, Align::Right, true);
  c.set_color(kRule);
  cairo_set_line_width(cr, 0.6);
  cairo_move_to(cr, kMarginX, 42.0);
  cairo_line_to(cr, kPageWidth - kMarginX, 42.0);
  cairo_move_to(cr, kMarginX, 805.0);
  cairo_line_to(cr, kPageWidth - kMarginX, 805.0);
  cairo_stroke(cr);
  c.set_color(kMuted);
  std::string left = doc.program;
  if (!doc.deck_hash.empty()) left += " · deck " + doc.deck_hash.substr(0, std::min<size_t>(doc.deck_hash.size(), 31));
  c.text(kMarginX, 817.0, left, 7.2);
  c.text(kPageWidth - kMarginX, 817.0, "Page " + std::to_string(page) + " of " + std::to_string(pages), 7.2, Align::Right);
}

// The whole layout (no drawing yet) with `measure` for text extents.
void lay_out(Layout& L, const Document& doc) {
  lay_title(L, doc);
  int number = 0;
  for (const Section& s : doc.sections) {
    if (s.new_page && !L.page_empty()) L.new_page();
    lay_heading(L, std::to_string(++number) + "  " + s.title);
    for (const Block& b : s.blocks) {
      if (const auto* p = std::get_if<Paragraph>(&b)) lay_paragraph(L, *p);
      else if (const auto* t = std::get_if<Table>(&b)) lay_table(L, *t);
      else if (const auto* f = std::get_if<Figure>(&b)) lay_figure(L, *f);
      else if (const auto* im = std::get_if<Image>(&b)) lay_image(L, *im);
      else if (const auto* fs = std::get_if<FrameSheet>(&b)) lay_frames(L, *fs);
    }
    L.skip(8.0);
  }
}

// A context for measuring text: extents do not depend on the target surface.
struct MeasureContext {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4);
  cairo_t* cr = cairo_create(surface);
  MeasureContext() = default;
  MeasureContext(const MeasureContext&) = delete;
  MeasureContext& operator=(const MeasureContext&) = delete;
  ~MeasureContext() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
};

}  // namespace

int pdf_page_count(const Document& doc) {
  MeasureContext m;
  Canvas measure(m.cr);
  Layout L(measure);
  lay_out(L, doc);
  return static_cast<int>(L.pages().size());
}

void write_pdf(const Document& doc, const std::filesystem::path& path) {
  MeasureContext m;
  Canvas measure(m.cr);
  Layout L(measure);
  lay_out(L, doc);
  // The running head: the title as far as it fits beside the verdict.
  const std::string running_title =
      measure.fit(doc.title, kTextWidth - measure.text_width(doc.verdict, 7.8, true) - 16.0, 7.8, true);

  cairo_surface_t* pdf = cairo_pdf_surface_create(path.c_str(), kPageWidth, kPageHeight);
  // Cairo 1.16 writes /CreationDate (the current time) unless it is set; "" writes none, so the
  // document info holds only /Producer (Cairo's version), /Creator and /Title.
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, doc.title.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, doc.program.c_str());
  cairo_t* cr = cairo_create(pdf);
  Canvas canvas(cr);
  const int pages = static_cast<int>(L.pages().size());
  for (int p = 0; p < pages; ++p) {
    draw_page_frame(canvas, doc, running_title, p + 1, pages);
    for (const Draw& d : L.pages()[p]) {
      cairo_save(cr);
      d(canvas);
      cairo_restore(cr);
    }
    for (const Outline& o : L.outline)
      if (o.page == p) {
        const std::string link = "page=" + std::to_string(p + 1) + " pos=[" + std::to_string(static_cast<int>(kMarginX)) + " " +
                                 std::to_string(static_cast<int>(o.y)) + "]";
        cairo_pdf_surface_add_outline(pdf, CAIRO_PDF_OUTLINE_ROOT, o.title.c_str(), link.c_str(), CAIRO_PDF_OUTLINE_FLAG_OPEN);
      }
    cairo_show_page(cr);
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(pdf);
  const cairo_status_t surface_status = cairo_surface_status(pdf);
  cairo_surface_destroy(pdf);
  if (status != CAIRO_STATUS_SUCCESS || surface_status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             cairo_status_to_string(status != CAIRO_STATUS_SUCCESS ? status : surface_status));
}

}  // namespace report
