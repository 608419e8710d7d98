#include "render/image.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/core/atomic_file.h"

namespace render {

Image::Image(int w, int h, Rgba fill) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("Image: width and height must be positive");
  for (size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba c) {
  uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

void blit(const Image& src, Image& dst, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int yd = y0 + y;
    if (yd < 0 || yd >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int xd = x0 + x;
      if (xd >= 0 && xd < dst.width) dst.set(xd, yd, src.at(x, y));
    }
  }
}

Image downscale_half(const Image& src) {
  Image out(std::max(1, src.width / 2), std::max(1, src.height / 2));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const Rgba c = src.at(std::min(2 * x + dx, src.width - 1), std::min(2 * y + dy, src.height - 1));
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
          sum[3] += c.a;
        }
      }
      // +2 rounds to nearest: integer arithmetic keeps thumbnails bit-identical everywhere.
      out.set(x, y, {static_cast<uint8_t>((sum[0] + 2) / 4), static_cast<uint8_t>((sum[1] + 2) / 4),
                     static_cast<uint8_t>((sum[2] + 2) / 4), static_cast<uint8_t>((sum[3] + 2) / 4)});
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// libpng reports errors by longjmp. The two helpers below hold only trivially destructible
// locals between setjmp and the calls that may jump, so no C++ destructor is skipped.

namespace {

// (rgba rows, file) -> opaque RGB PNG stream; returns false on a libpng error.
bool encode_png(FILE* file, const uint8_t* rgba, int width, int height, int level) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // The SUB filter alone: frames are mostly flat background, which SUB turns into zero runs
  // that zlib level 1 packs well, at a fraction of the cost of the adaptive filter search.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows are RGBA: libpng drops each alpha byte
  for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rgba + static_cast<size_t>(y) * width * 4));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// file -> (width, height, rgba) into caller-owned storage; returns false on a libpng error.
bool decode_png(FILE* file, Image* out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info));
  const int h = static_cast<int>(png_get_image_height(png, info));
  *out = Image(w, h);
  for (int y = 0; y < h; ++y) png_read_row(png, &out->rgba[static_cast<size_t>(y) * w * 4], nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const Image& image, const std::filesystem::path& path, int compression_level) {
  if (compression_level < 0 || compression_level > 9)
    throw std::invalid_argument("write_png: compression_level must be 0..9, got " + std::to_string(compression_level));
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = sim::temporary_path_for(path);
  FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw std::runtime_error("cannot write " + tmp.string());
  const bool ok = encode_png(file, image.rgba.data(), image.width, image.height, compression_level);
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("PNG encoding failed: " + path.string());
  }
  sim::commit_file(tmp, path);
}

Image read_png(const std::filesystem::path& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error("cannot read " + path.string());
  Image image;
  const bool ok = decode_png(file, &image);
  std::fclose(file);
  if (!ok) throw std::runtime_error("not a readable PNG: " + path.string());
  return image;
}

}  // namespace render
