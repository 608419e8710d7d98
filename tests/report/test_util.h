#pragma once
// Small helpers for the report tests: temporary folders, files, external tools (test_files.h),
// tiny PNGs.
#include <cairo.h>

#include <filesystem>
#include <string>

#include "test_files.h"

namespace report_test {

// A small frame picture (what render/ would write), with its index drawn on it.
inline void write_frame_png(const std::filesystem::path& path, int index, int width = 320, int height = 240) {
  std::filesystem::create_directories(path.parent_path());
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 0.93, 0.95, 0.97);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.2, 0.3, 0.6);
  cairo_rectangle(cr, 40 + 3 * index, 120, 60, 80);
  cairo_fill(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 18);
  cairo_move_to(cr, 10, 30);
  cairo_show_text(cr, ("frame " + std::to_string(index)).c_str());
  cairo_destroy(cr);
  cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
}

}  // namespace report_test
