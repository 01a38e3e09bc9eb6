#include "render/png_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <libdeflate.h>

#include "common/errors.h"

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {

uint32_t be32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

std::vector<uint8_t> read_file(const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw RenderError(file.string() + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  std::vector<uint8_t> data;
  uint8_t buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.insert(data.end(), buf, buf + n);
  std::fclose(f);
  return data;
}

struct Chunks {
  uint32_t width = 0, height = 0;
  int depth = 0, colour = -1, interlace = 0;
  std::vector<uint8_t> idat;
  std::optional<double> time;
  bool ok = false;   // signature, IHDR and IEND found, every chunk inside the file
};

Chunks scan(const std::vector<uint8_t>& d, bool keep_idat) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Chunks c;
  if (d.size() < 8 || std::memcmp(d.data(), kSignature, 8) != 0) return c;
  size_t pos = 8;
  bool header = false;
  while (pos + 12 <= d.size()) {
    const uint32_t len = be32(&d[pos]);
    if (len > d.size() - pos - 12) return c;   // a chunk past the end: truncated
    const uint8_t* type = &d[pos + 4];
    const uint8_t* data = &d[pos + 8];
    if (std::memcmp(type, "IHDR", 4) == 0 && len == 13) {
      c.width = be32(data);
      c.height = be32(data + 4);
      c.depth = data[8];
      c.colour = data[9];
      c.interlace = data[12];
      header = true;
    } else if (std::memcmp(type, "tEXt", 4) == 0) {
      const std::string text(reinterpret_cast<const char*>(data), len);
      const size_t nul = text.find('\0');
      if (nul != std::string::npos && text.compare(0, nul, kPngTimeKey) == 0) {
        char* end = nullptr;
        const double t = std::strtod(text.c_str() + nul + 1, &end);
        if (end != text.c_str() + nul + 1) c.time = t;
      }
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      if (keep_idat) c.idat.insert(c.idat.end(), data, data + len);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      c.ok = header;
      return c;
    }
    pos += 12 + len;
  }
  return c;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

bool read_png_fast(const fs::path& file, Image& out) {
  const std::vector<uint8_t> data = read_file(file);
  Chunks c = scan(data, true);
  const int channels = c.colour == 0 ? 1 : c.colour == 2 ? 3 : c.colour == 4 ? 2 : c.colour == 6 ? 4 : 0;
  if (!c.ok || c.depth != 8 || channels == 0 || c.interlace != 0 || c.width == 0 || c.height == 0 ||
      c.width > 65536 || c.height > 65536)
    return false;
  const size_t row = size_t(c.width) * size_t(channels), raw_size = (row + 1) * c.height;
  thread_local std::vector<uint8_t> raw;
  raw.resize(raw_size);
  struct Decompressor {
    libdeflate_decompressor* d = libdeflate_alloc_decompressor();
    ~Decompressor() { libdeflate_free_decompressor(d); }
  };
  thread_local Decompressor dec;
  size_t got = 0;
  if (!dec.d || libdeflate_zlib_decompress(dec.d, c.idat.data(), c.idat.size(), raw.data(), raw_size, &got) !=
                    LIBDEFLATE_SUCCESS || got != raw_size)
    throw RenderError(file.string() + ": cannot read PNG (corrupt image data)");
  Image img(int(c.width), int(c.height), channels);
  const int bpp = channels;
  for (uint32_t y = 0; y < c.height; ++y) {   // undo the row filters (PNG spec, section 9)
    const uint8_t filter = raw[y * (row + 1)];
    const uint8_t* src = &raw[y * (row + 1) + 1];
    uint8_t* dst = &img.pixels[y * row];
    const uint8_t* up = y > 0 ? dst - row : nullptr;
    if (filter > 4) throw RenderError(file.string() + ": cannot read PNG (bad row filter)");
    for (size_t i = 0; i < row; ++i) {
      const int a = i >= size_t(bpp) ? dst[i - bpp] : 0, b = up ? up[i] : 0, cc = up && i >= size_t(bpp) ? up[i - bpp] : 0;
      const int pred = filter == 0 ? 0 : filter == 1 ? a : filter == 2 ? b : filter == 3 ? (a + b) / 2 : paeth(a, b, cc);
      dst[i] = uint8_t(src[i] + pred);
    }
  }
  if (channels < 3) {   // grey (and alpha) to RGB(A), as read_png does
    Image rgb(img.width, img.height, channels == 1 ? 3 : 4);
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
      for (int k = 0; k < 3; ++k) rgb.pixels[i * rgb.channels + k] = img.pixels[i * channels];
      if (channels == 2) rgb.pixels[i * 4 + 3] = img.pixels[i * 2 + 1];
    }
    img = std::move(rgb);
  }
  img.time = c.time;
  out = std::move(img);
  return true;
}

Image read_png_with_time(const fs::path& file) {
  Image img;
  if (read_png_fast(file, img)) return img;
  img = read_png(file);
  img.time = scan(read_file(file), false).time;
  return img;
}

}  // namespace gimbal::render
