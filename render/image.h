#pragma once
// 8-bit images (RGB or RGBA, rows top to bottom), PNG files through stb, text drawn with
// stb_easy_font on the CPU, premultiplied "over" compositing, and the image-diff metric shared by
// `gimbal diff` and the golden tests.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gimbal::render {

struct Image {
  int width = 0, height = 0, channels = 3;
  std::vector<uint8_t> pixels;
  std::optional<double> time;     // the frame's simulated time: a PNG text chunk (kPngTimeKey)

  Image() = default;
  Image(int w, int h, int c, uint8_t fill = 0) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, fill) {}
  uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * channels]; }
  const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
  void fill(uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255);
};

// The PNG tEXt keyword under which a frame's time is stored ("%.17g" seconds).
inline constexpr const char* kPngTimeKey = "gimbal:t";

// PNG without per-row filter search (stbi_write_force_png_filter = 0: ~2.4x faster), deflated by
// libdeflate at level 1 (~1.8x faster than zlib's level 1, which was ~1.8x faster than stb's own).
// RenderError naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);
Image read_png(const std::filesystem::path& file);   // RenderError naming the file; keeps 3 or 4 channels
// A PNG checked without decoding it: the signature, every chunk's CRC-32 (a flipped bit), an IHDR
// of *w x *h (set from this file when *w is 0) and the IEND chunk at its very end, which a cut or
// partly written file lacks. RenderError naming the file and the problem otherwise.
void check_png_complete(const std::filesystem::path& file, uint32_t* w, uint32_t* h);
Image to_rgb(const Image& image);                    // drops alpha (composited over white)

// Text with stb_easy_font, each font pixel drawn as a scale x scale block; (x, y) is the top-left.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]);
int text_width(const std::string& text, int scale);
int text_height(int scale);
// A label with a translucent white box behind it, so it reads on any background.
void draw_label(Image& image, int x, int y, const std::string& text, int scale);

// dst = src over dst, src premultiplied RGBA (as rendered with a transparent clear), scaled by opacity.
void composite_over(Image& dst, const Image& src_premultiplied, float opacity);
// Copies src into dst at (x, y) (same channel count, clipped).
void blit(Image& dst, const Image& src, int x, int y);

struct DiffOptions {
  int pixel_tolerance = 2;        // a pixel differs when some channel differs by more than this
  double max_fraction = 0.001;    // at most this fraction of pixels may differ
  double max_rms = 0.5;           // RMS over all pixels and channels, 0-255 scale
};

struct DiffResult {
  bool same_size = true;
  long differing = 0;
  double fraction = 0, rms = 0;
  int max_abs = 0;
  bool pass = false;
  std::string summary() const;    // "differing 0.012% (3 px), rms 0.041, max 5"
};

// Compares RGB (alpha ignored). `diff` (when non-null) gets a grey copy of expected with the
// differing pixels in red, brighter with larger differences.
DiffResult compare_images(const Image& actual, const Image& expected, const DiffOptions& options, Image* diff = nullptr);

}  // namespace gimbal::render
