#pragma once
// Grey images of rendered report pages (pdftoppm -gray writes PGM) and of browser screenshots
// (PNG, decoded here with zlib, which the sample tests link through the solver), for the checks
// "nothing is drawn outside the text block" and "the page is not blank".
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace report_samples {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, 0 black .. 255 white; empty when the file could not be read
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// A binary PGM ("P5", maxval 255), as pdftoppm -gray writes.
inline GrayImage read_pgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  in >> magic >> w >> h >> maxval;
  in.get();  // the single whitespace before the raster
  GrayImage img;
  if (magic != "P5" || maxval != 255 || w <= 0 || h <= 0) return img;
  img.pixels.resize(static_cast<size_t>(w) * h);
  if (!in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(img.pixels.size()))) {
    img.pixels.clear();
    return img;
  }
  img.width = w, img.height = h;
  return img;
}

// An 8-bit, non-interlaced PNG (grey, grey+alpha, RGB or RGBA, as browsers write screenshots),
// as grey (mean of R, G, B; alpha ignored). PNG spec §9 (filters) and §11.2.2 (IHDR).
inline GrayImage read_png_gray(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  GrayImage img;
  if (file.size() < 8 || file.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return img;
  const auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(file[at])) << 24) | (uint32_t(uint8_t(file[at + 1])) << 16) |
           (uint32_t(uint8_t(file[at + 2])) << 8) | uint32_t(uint8_t(file[at + 3]));
  };
  int w = 0, h = 0, channels = 0;
  std::string idat;
  for (size_t at = 8; at + 12 <= file.size();) {
    const uint32_t len = be32(at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + len > file.size()) return img;
    if (type == "IHDR") {
      w = static_cast<int>(be32(at + 8)), h = static_cast<int>(be32(at + 12));
      const int depth = uint8_t(file[at + 16]), color = uint8_t(file[at + 17]), interlace = uint8_t(file[at + 20]);
      channels = color == 0 ? 1 : color == 4 ? 2 : color == 2 ? 3 : color == 6 ? 4 : 0;
      if (depth != 8 || interlace != 0 || channels == 0) return img;
    } else if (type == "IDAT") {
      idat.append(file, at + 8, len);
    }
    at += 12 + len;
  }
  if (w <= 0 || h <= 0) return img;
  const size_t stride = static_cast<size_t>(w) * channels;
  std::vector<uint8_t> raw(static_cast<size_t>(h) * (stride + 1));
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      raw_size != raw.size())
    return img;
  std::vector<uint8_t> prev(stride, 0), row(stride);
  img.pixels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const uint8_t filter = raw[y * (stride + 1)];
    const uint8_t* src = &raw[y * (stride + 1) + 1];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= size_t(channels) ? row[i - channels] : 0, b = prev[i], c = i >= size_t(channels) ? prev[i - channels] : 0;
      int predictor = 0;
      if (filter == 1) predictor = a;
      else if (filter == 2) predictor = b;
      else if (filter == 3) predictor = (a + b) / 2;
      else if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[i] = static_cast<uint8_t>(src[i] + predictor);
    }
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &row[static_cast<size_t>(x) * channels];
      img.pixels[static_cast<size_t>(y) * w + x] = channels < 3 ? p[0] : static_cast<uint8_t>((p[0] + p[1] + p[2]) / 3);
    }
    prev.swap(row);
  }
  img.width = w, img.height = h;
  return img;
}

}  // namespace report_samples
