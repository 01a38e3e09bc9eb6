#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include <libdeflate.h>

// stb in this file only (static functions), its own warnings silenced.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include "common/errors.h"

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {
void put32(uint8_t* p, uint32_t v) {
  p[0] = uint8_t(v >> 24);
  p[1] = uint8_t(v >> 16);
  p[2] = uint8_t(v >> 8);
  p[3] = uint8_t(v);
}

// A PNG chunk's length, type and CRC around `data` (written in place: 8 bytes before, 4 after).
void frame_chunk(uint8_t* chunk, const char* type, size_t length) {
  put32(chunk, uint32_t(length));
  std::memcpy(chunk + 4, type, 4);
  put32(chunk + 8 + length, libdeflate_crc32(0, chunk + 4, length + 4));
}
}  // namespace

void Image::fill(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  const uint8_t c[4] = {r, g, b, a};
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = c[i % channels];
}

// PNG written directly: rows with filter "none" (the fastest to encode here; "sub" and "up" give
// 15-25 % smaller files for 12-20 % more time), one IDAT from libdeflate at level 1, CRCs by
// libdeflate. On a 1280x720 frame of the render benchmark the deflate takes 9.4 ms against zlib's
// 17 ms (bench/render/results.md), the whole write 11.0 ms against 12.5 ms with stb's writer
// around the same stream (its row copies, byte-wise CRC); the files are byte-identical. Buffers
// per thread, reused from frame to frame.
void write_png(const fs::path& file, const Image& image) {
  static const int kColourType[5] = {-1, 0, 4, 2, 6};   // by channels: grey, grey+alpha, RGB, RGBA
  if (image.channels < 1 || image.channels > 4 || image.width < 1 || image.height < 1)
    throw RenderError(file.string() + ": PNG encoding failed (bad image)");
  struct Compressor {
    libdeflate_compressor* c = libdeflate_alloc_compressor(1);
    ~Compressor() { libdeflate_free_compressor(c); }
  };
  thread_local Compressor compressor;
  thread_local std::vector<uint8_t> rows, png;
  if (!compressor.c) throw RenderError(file.string() + ": PNG encoding failed (out of memory)");
  const size_t row = size_t(image.width) * image.channels;
  rows.resize((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[(row + 1) * y] = 0;
    std::memcpy(&rows[(row + 1) * y + 1], &image.pixels[row * y], row);
  }
  const size_t bound = libdeflate_zlib_compress_bound(compressor.c, rows.size());
  png.resize(8 + 25 + 12 + bound + 12);
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::memcpy(png.data(), kSignature, 8);
  uint8_t* ihdr = png.data() + 8;
  put32(ihdr + 8, uint32_t(image.width));
  put32(ihdr + 12, uint32_t(image.height));
  const uint8_t rest[5] = {8, uint8_t(kColourType[image.channels]), 0, 0, 0};   // depth, colour, methods
  std::memcpy(ihdr + 16, rest, 5);
  frame_chunk(ihdr, "IHDR", 13);
  uint8_t* idat = ihdr + 25;
  if (image.time) {   // tEXt: keyword, NUL, text (the frame's time, for `gimbal diff`)
    char text[64];
    const int n = std::snprintf(text, sizeof text, "%s%c%.17g", kPngTimeKey, 0, *image.time);
    png.resize(png.size() + 12 + size_t(n));
    ihdr = png.data() + 8;
    idat = ihdr + 25;
    std::memcpy(idat + 8, text, size_t(n));
    frame_chunk(idat, "tEXt", size_t(n));
    idat += 12 + n;
  }
  const size_t z = libdeflate_zlib_compress(compressor.c, rows.data(), rows.size(), idat + 8, bound);
  if (z == 0) throw RenderError(file.string() + ": PNG encoding failed");
  frame_chunk(idat, "IDAT", z);
  uint8_t* iend = idat + 12 + z;
  frame_chunk(iend, "IEND", 0);
  const size_t size = size_t(iend + 12 - png.data());   // within png: the text chunk was sized in
  // Through a temporary and a rename: a frame on disk is always complete, even when the process
  // is killed or the disk fills while it is written.
  fs::path tmp = file;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw RenderError(file.string() + ": cannot write (" + std::string(std::strerror(errno)) + ")");
  const size_t n = std::fwrite(png.data(), 1, size, f);
  int err = n == size ? 0 : errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;  // always closed, also after a short write
  std::error_code ec;
  if (err == 0) {
    fs::rename(tmp, file, ec);
    if (ec) err = ec.value();
  }
  if (err != 0) {
    fs::remove(tmp, ec);
    throw RenderError(file.string() + ": write failed (" + std::strerror(err) + ")");
  }
}

void check_png_complete(const fs::path& file, uint32_t* w, uint32_t* h) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(file, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& why) {
    throw RenderError(file.string() + ": a broken PNG (" + why + "); render the run again");
  };
  const auto be32 = [&](size_t k) {
    const auto b = [&](size_t i) { return uint32_t(static_cast<unsigned char>(data[k + i])); };
    return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
  };
  if (data.size() < 8 || std::memcmp(data.data(), kSignature, 8) != 0) bad("no PNG signature");
  // Chunks: length, type, data, CRC-32 of type and data. The first is IHDR, the last IEND.
  size_t pos = 8;
  bool iend = false;
  for (int chunk = 0; !iend; ++chunk) {
    if (pos + 12 > data.size()) bad(chunk == 0 ? "no header" : "cut off after " + std::to_string(pos) + " bytes");
    const uint32_t length = be32(pos);
    if (length > data.size() - pos - 12) bad("cut off in a chunk at byte " + std::to_string(pos));
    const std::string type = data.substr(pos + 4, 4);
    const uint32_t crc = uint32_t(libdeflate_crc32(0, data.data() + pos + 4, 4 + size_t(length)));
    if (crc != be32(pos + 8 + length)) bad("the " + type + " chunk at byte " + std::to_string(pos) + " is corrupt (CRC)");
    if (chunk == 0) {
      if (type != "IHDR" || length != 13) bad("no header");
      const uint32_t fw = be32(pos + 8), fh = be32(pos + 12);
      if (*w == 0) {
        *w = fw;
        *h = fh;
      } else if (fw != *w || fh != *h) {
        throw RenderError(file.string() + ": " + std::to_string(fw) + "x" + std::to_string(fh) +
                          " pixels, the first frame has " + std::to_string(*w) + "x" + std::to_string(*h));
      }
    }
    iend = type == "IEND";
    pos += 12 + size_t(length);
  }
  if (pos != data.size()) bad("bytes after its end");
}

Image read_png(const fs::path& file) {
  int w = 0, h = 0, c = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &c, 0);
  if (!data) throw RenderError(file.string() + ": cannot read PNG (" + std::string(stbi_failure_reason()) + ")");
  Image img;
  img.width = w;
  img.height = h;
  if (c == 1 || c == 2) {  // grey: expand to RGB(A)
    img.channels = c == 1 ? 3 : 4;
    img.pixels.resize(size_t(w) * h * img.channels);
    for (size_t i = 0; i < size_t(w) * h; ++i) {
      for (int k = 0; k < 3; ++k) img.pixels[i * img.channels + k] = data[i * c];
      if (c == 2) img.pixels[i * 4 + 3] = data[i * 2 + 1];
    }
  } else {
    img.channels = c;
    img.pixels.assign(data, data + size_t(w) * h * c);
  }
  stbi_image_free(data);
  return img;
}

Image to_rgb(const Image& image) {
  if (image.channels == 3) return image;
  Image out(image.width, image.height, 3);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
    const uint8_t* s = &image.pixels[i * 4];
    const int a = s[3];
    for (int k = 0; k < 3; ++k) out.pixels[i * 3 + k] = uint8_t((s[k] * a + 255 * (255 - a) + 127) / 255);
  }
  return out;
}

int text_width(const std::string& text, int scale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}
int text_height(int scale) { return 12 * scale; }

void draw_text(Image& image, int x0, int y0, const std::string& text, int scale, const uint8_t rgb[3]) {
  // stb_easy_font emits quads (4 vertices of 16 bytes: x, y, z floats and a colour).
  thread_local std::vector<char> buffer(1 << 16);
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer.data(),
                                        int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v0 = reinterpret_cast<const float*>(&buffer[q * 64]);
    const float* v2 = reinterpret_cast<const float*>(&buffer[q * 64 + 32]);
    const int xa = x0 + int(v0[0]) * scale, ya = y0 + int(v0[1]) * scale;
    const int xb = x0 + int(v2[0]) * scale, yb = y0 + int(v2[1]) * scale;
    for (int y = std::max(ya, 0); y < std::min(yb, image.height); ++y)
      for (int x = std::max(xa, 0); x < std::min(xb, image.width); ++x) {
        uint8_t* p = image.at(x, y);
        p[0] = rgb[0];
        p[1] = rgb[1];
        p[2] = rgb[2];
        if (image.channels == 4) p[3] = 255;
      }
  }
}

void draw_label(Image& image, int x, int y, const std::string& text, int scale) {
  const int pad = 2 * scale;
  const int w = text_width(text, scale) + 2 * pad, h = text_height(scale) - scale + 2 * pad;
  for (int yy = std::max(y, 0); yy < std::min(y + h, image.height); ++yy)
    for (int xx = std::max(x, 0); xx < std::min(x + w, image.width); ++xx) {
      uint8_t* p = image.at(xx, yy);
      for (int k = 0; k < 3; ++k) p[k] = uint8_t((p[k] * 90 + 255 * 166) / 256);
      if (image.channels == 4) p[3] = 255;
    }
  const uint8_t ink[3] = {25, 25, 30};
  draw_text(image, x + pad, y + pad + scale, text, scale, ink);
}

void composite_over(Image& dst, const Image& src, float opacity) {
  const int w = std::min(dst.width, src.width), h = std::min(dst.height, src.height);
  const int o = int(std::lround(std::clamp(opacity, 0.f, 1.f) * 256));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* s = src.at(x, y);
      uint8_t* d = dst.at(x, y);
      const int sa = src.channels == 4 ? (s[3] * o) >> 8 : o;
      for (int k = 0; k < 3; ++k) {
        const int sc = (s[k] * o) >> 8;  // premultiplied colour times opacity
        d[k] = uint8_t(std::min(255, sc + (d[k] * (255 - sa) + 127) / 255));
      }
      if (dst.channels == 4) d[3] = uint8_t(std::min(255, sa + (d[3] * (255 - sa) + 127) / 255));
    }
}

void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int yy = y0 + y;
    if (yy < 0 || yy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int xx = x0 + x;
      if (xx < 0 || xx >= dst.width) continue;
      const uint8_t* s = src.at(x, y);
      uint8_t* d = dst.at(xx, yy);
      for (int k = 0; k < std::min(3, dst.channels); ++k) d[k] = s[k];
      if (dst.channels == 4) d[3] = src.channels == 4 ? s[3] : 255;
    }
  }
}

std::string DiffResult::summary() const {
  if (!same_size) return "sizes differ";
  char buf[160];
  std::snprintf(buf, sizeof buf, "differing %.4f%% (%ld px), rms %.4f, max %d", 100 * fraction, differing, rms, max_abs);
  return buf;
}

DiffResult compare_images(const Image& a, const Image& e, const DiffOptions& opt, Image* diff) {
  DiffResult r;
  if (a.width != e.width || a.height != e.height) {
    r.same_size = false;
    r.pass = false;
    return r;
  }
  const Image A = to_rgb(a), E = to_rgb(e);
  if (diff) *diff = Image(a.width, a.height, 3);
  double sq = 0;
  const size_t n = size_t(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    int m = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(A.pixels[i * 3 + k]) - int(E.pixels[i * 3 + k]));
      m = std::max(m, d);
      sq += double(d) * d;
    }
    r.max_abs = std::max(r.max_abs, m);
    const bool differs = m > opt.pixel_tolerance;
    if (differs) ++r.differing;
    if (diff) {
      uint8_t* p = &diff->pixels[i * 3];
      const int grey = (E.pixels[i * 3] * 77 + E.pixels[i * 3 + 1] * 150 + E.pixels[i * 3 + 2] * 29) >> 8;
      const int faint = 160 + grey * 95 / 255;
      if (differs) {
        p[0] = uint8_t(std::min(255, 150 + m));
        p[1] = p[2] = 0;
      } else {
        p[0] = p[1] = p[2] = uint8_t(faint);
      }
    }
  }
  r.fraction = n ? double(r.differing) / double(n) : 0;
  r.rms = n ? std::sqrt(sq / double(n * 3)) : 0;
  r.pass = r.fraction <= opt.max_fraction && r.rms <= opt.max_rms;
  return r;
}

}  // namespace gimbal::render
