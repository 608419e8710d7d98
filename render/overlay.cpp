#include "render/overlay.h"

#include <cairo.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <stdexcept>

#include "render/palette.h"

namespace render {

namespace {

void set_colour(cairo_t* cr, Rgba c) { cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0); }

void set_font(cairo_t* cr, double size_px, bool bold, bool monospace) {
  cairo_select_font_face(cr, monospace ? "DejaVu Sans Mono" : "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

void draw_text(cairo_t* cr, const TextItem& t) {
  set_font(cr, t.size_px, t.bold, t.monospace);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, t.text.c_str(), &ext);
  double x = t.x;
  if (t.align == Align::Center) x -= 0.5 * ext.x_advance;
  if (t.align == Align::Right) x -= ext.x_advance;
  // A white halo keeps labels legible where they cross the grid or a translucent surface: the
  // glyphs shown in white at 8 offsets (cached glyph masks; stroking the outlines is 5x slower).
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  const double h = std::max(1.0, 0.09 * t.size_px);
  for (int k = 0; k < 8; ++k) {
    static constexpr double dx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    cairo_move_to(cr, x + h * dx[k], t.y + h * dy[k]);
    cairo_show_text(cr, t.text.c_str());
  }
  cairo_move_to(cr, x, t.y);
  set_colour(cr, t.colour);
  cairo_show_text(cr, t.text.c_str());
}

void draw_polyline(cairo_t* cr, const Polyline2D& l) {
  if (l.points.size() < 2) return;
  cairo_move_to(cr, l.points[0].x(), l.points[0].y());
  for (size_t i = 1; i < l.points.size(); ++i) cairo_line_to(cr, l.points[i].x(), l.points[i].y());
  set_colour(cr, l.colour);
  cairo_set_line_width(cr, l.width_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

std::string format_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", v);
  return buf;
}

void draw_bar(cairo_t* cr, const ColourBar& b) {
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) {
    set_colour(cr, colour_map((i + 0.5) / kSteps));
    cairo_rectangle(cr, b.x + b.width * i / kSteps, b.y, b.width / kSteps + 0.5, b.height);
    cairo_fill(cr);
  }
  set_colour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, b.x, b.y, b.width, b.height);
  cairo_stroke(cr);
  draw_text(cr, {b.title, b.x + b.width, b.y - 0.4 * b.size_px, b.size_px, true, true, Align::Right, kInk});
  const double label_y = b.y + b.height + 1.1 * b.size_px;
  const double small = 0.9 * b.size_px;
  draw_text(cr, {"0", b.x, label_y, small, false, true, Align::Left, kInk});
  if (b.width >= 100)  // room for a middle label between the two ends
    draw_text(cr, {format_value(0.5 * b.max_value), b.x + 0.5 * b.width, label_y, small, false, true, Align::Center, kInk});
  draw_text(cr, {format_value(b.max_value), b.x + b.width, label_y, small, false, true, Align::Right, kInk});
}

void draw_scale(cairo_t* cr, const ScaleBar& s) {
  set_colour(cr, kInk);
  cairo_set_line_width(cr, 2.0);
  cairo_move_to(cr, s.x, s.y - 5);
  cairo_line_to(cr, s.x, s.y);
  cairo_line_to(cr, s.x + s.length_px, s.y);
  cairo_line_to(cr, s.x + s.length_px, s.y - 5);
  cairo_stroke(cr);
  draw_text(cr, {s.label, s.x + s.length_px + 6, s.y, s.size_px, true, true, Align::Left, kInk});
}

// Cairo's ARGB32 is a native-endian word 0xAARRGGBB a pixel; the frame is R, G, B, A bytes and
// opaque (premultiplying changes nothing). On a little-endian machine the word is B, G, R, A in
// memory, so both conversions exchange bytes 0 and 2 of each 32-bit word, which the compiler
// vectorises (the per-byte form was 0.7 ms of an 800 x 600 frame).
void exchange_red_blue(const uint8_t* from, uint8_t* to, int n) {
  for (int i = 0; i < n; ++i) {
    uint32_t w;
    std::memcpy(&w, from + 4 * i, 4);
    w = 0xff000000u | (w & 0x0000ff00u) | ((w & 0xffu) << 16) | ((w >> 16) & 0xffu);
    std::memcpy(to + 4 * i, &w, 4);
  }
}

// The same on n pixels in place (a loop of its own: with `from` and `to` the same pointer the
// compiler's overlap check would send exchange_red_blue to its scalar loop).
void exchange_red_blue_in_place(uint8_t* p, int n) {
  for (int i = 0; i < n; ++i) {
    uint32_t w;
    std::memcpy(&w, p + 4 * i, 4);
    w = 0xff000000u | (w & 0x0000ff00u) | ((w & 0xffu) << 16) | ((w >> 16) & 0xffu);
    std::memcpy(p + 4 * i, &w, 4);
  }
}

// n frame pixels -> Cairo words.
void to_cairo(const uint8_t* rgba, uint8_t* cairo, int n) {
  if constexpr (std::endian::native == std::endian::little) return exchange_red_blue(rgba, cairo, n);
  for (int i = 0; i < n; ++i) {
    const uint8_t* s = rgba + 4 * i;
    const uint32_t v = (0xffu << 24) | (uint32_t(s[0]) << 16) | (uint32_t(s[1]) << 8) | uint32_t(s[2]);
    std::memcpy(cairo + 4 * i, &v, 4);
  }
}

// n Cairo words -> frame pixels, alpha 255.
void from_cairo(const uint8_t* cairo, uint8_t* rgba, int n) {
  if constexpr (std::endian::native == std::endian::little) return exchange_red_blue(cairo, rgba, n);
  for (int i = 0; i < n; ++i) {
    uint32_t v;
    std::memcpy(&v, cairo + 4 * i, 4);
    uint8_t* d = rgba + 4 * i;
    d[0] = (v >> 16) & 0xff, d[1] = (v >> 8) & 0xff, d[2] = v & 0xff, d[3] = 255;
  }
}

}  // namespace

void draw_overlay(Image& image, const Overlay& overlay) {
  // Convert in (to_cairo), draw, convert back. Where Cairo's rows are the frame's (little-endian,
  // stride 4 x width) Cairo draws on the frame itself, its bytes exchanged in place: no copy.
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, image.width);
  const size_t n = static_cast<size_t>(image.width) * image.height;
  const bool in_place = std::endian::native == std::endian::little && stride == image.width * 4;
  std::vector<unsigned char> copy;
  unsigned char* pixels = image.rgba.data();
  if (in_place) {
    exchange_red_blue_in_place(pixels, static_cast<int>(n));
  } else {
    copy.resize(static_cast<size_t>(stride) * image.height);
    pixels = copy.data();
    for (int y = 0; y < image.height; ++y)
      to_cairo(&image.rgba[static_cast<size_t>(y) * image.width * 4], &copy[static_cast<size_t>(y) * stride], image.width);
  }
  cairo_surface_t* surface = cairo_image_surface_create_for_data(pixels, CAIRO_FORMAT_ARGB32, image.width, image.height, stride);
  cairo_t* cr = cairo_create(surface);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_GRAY);
  for (const auto& l : overlay.lines) draw_polyline(cr, l);
  for (const auto& b : overlay.bars) draw_bar(cr, b);
  if (overlay.scale) draw_scale(cr, *overlay.scale);
  for (const auto& t : overlay.texts) draw_text(cr, t);
  cairo_surface_flush(surface);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (in_place) {
    exchange_red_blue_in_place(pixels, static_cast<int>(n));
  } else {
    for (int y = 0; y < image.height; ++y)
      from_cairo(&copy[static_cast<size_t>(y) * stride], &image.rgba[static_cast<size_t>(y) * image.width * 4], image.width);
  }
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("draw_overlay: cairo: ") + cairo_status_to_string(status));
}

double text_width(const std::string& text, double size_px, bool bold, bool monospace) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  set_font(cr, size_px, bold, monospace);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return ext.x_advance;
}

}  // namespace render
