// Images: PNG round trip, text, premultiplied compositing, the diff metric, strip layout.
#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.h"
#include "render/image.h"
#include "render/png_reader.h"
#include "render/strip.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {

TEST(Image, PngRoundTripIsExact) {
  Image img(7, 5, 3);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 37);
  const auto f = gimbal::test::scratch_dir("png_round") / "a.png";
  write_png(f, img);
  const Image back = read_png(f);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, img.pixels);
  EXPECT_THROW(write_png("/nonexistent/dir/a.png", img), RenderError);
}

TEST(Image, PngRoundTripRgbaAndGrey) {
  const auto dir = gimbal::test::scratch_dir("png_round_channels");
  Image rgba(9, 4, 4);
  for (size_t i = 0; i < rgba.pixels.size(); ++i) rgba.pixels[i] = uint8_t(i * 53 + 7);
  write_png(dir / "rgba.png", rgba);
  const Image back = read_png(dir / "rgba.png");
  EXPECT_EQ(back.channels, 4);
  EXPECT_EQ(back.pixels, rgba.pixels);
  Image grey(3, 2, 1);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = uint8_t(40 * i);
  write_png(dir / "grey.png", grey);
  const Image g = read_png(dir / "grey.png");   // read back as RGB
  ASSERT_EQ(g.channels, 3);
  for (size_t i = 0; i < grey.pixels.size(); ++i) EXPECT_EQ(g.pixels[3 * i + 1], grey.pixels[i]);
}

TEST(Image, TextDrawsInkInsideItsBox) {
  Image img(120, 30, 3, 255);
  const uint8_t ink[3] = {0, 0, 0};
  draw_text(img, 5, 5, "t = 1.250 s", 2, ink);
  int dark = 0, outside = 0;
  const int w = text_width("t = 1.250 s", 2);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)[0] == 0) {
        ++dark;
        if (x < 5 || x > 5 + w || y < 5 || y > 5 + text_height(2)) ++outside;
      }
  EXPECT_GT(dark, 50);
  EXPECT_EQ(outside, 0);
}

TEST(Image, PremultipliedOver) {
  Image dst(1, 1, 3);
  dst.fill(255, 255, 255);
  Image src(1, 1, 4);
  src.fill(100, 0, 0, 128);  // premultiplied: half-covered (200, 0, 0)
  composite_over(dst, src, 1.0f);
  EXPECT_NEAR(dst.at(0, 0)[0], 100 + 127, 1);
  EXPECT_NEAR(dst.at(0, 0)[1], 127, 1);
  Image faint(1, 1, 3);
  faint.fill(255, 255, 255);
  src.fill(200, 0, 0, 255);
  composite_over(faint, src, 0.25f);
  EXPECT_NEAR(faint.at(0, 0)[0], 50 + 191, 1);
  EXPECT_NEAR(faint.at(0, 0)[1], 191, 1);
}

TEST(ImageDiff, ToleranceFractionAndRms) {
  Image a(100, 100, 3, 100), b = a;
  DiffOptions opt;  // tolerance 2, 0.1 % of pixels, rms 0.5
  DiffResult r = compare_images(a, b, opt);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.differing, 0);
  for (auto& p : b.pixels) p = 102;  // within the channel tolerance, but rms 2
  r = compare_images(a, b, opt);
  EXPECT_EQ(r.differing, 0);
  EXPECT_NEAR(r.rms, 2.0, 1e-9);
  EXPECT_FALSE(r.pass);
  b = a;
  b.at(3, 3)[1] = 200;  // one pixel of 10000 = 0.01 %: allowed, rms 100/sqrt(30000) = 0.577 > 0.5
  Image diff;
  r = compare_images(a, b, opt, &diff);
  EXPECT_EQ(r.differing, 1);
  EXPECT_EQ(r.max_abs, 100);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(diff.at(3, 3)[0], 250);  // differing pixels in red
  EXPECT_EQ(diff.at(3, 3)[1], 0);
  opt.max_rms = 1;
  EXPECT_TRUE(compare_images(a, b, opt).pass);
  Image c(50, 100, 3);
  EXPECT_FALSE(compare_images(a, c, opt).same_size);
}

TEST(Strip, LayoutOfTilesAndLabels) {
  const StripLayout l = strip_layout(4, 1, 4, 160, 120, 8, 20);
  EXPECT_EQ(l.width, 8 + 4 * (160 + 8));
  EXPECT_EQ(l.height, 8 + 120 + 20 + 8);
  ASSERT_EQ(l.tiles.size(), 4u);
  EXPECT_EQ(l.tiles[0].x, 8);
  EXPECT_EQ(l.tiles[3].x, 8 + 3 * 168);
  EXPECT_EQ(l.label_x[1], l.tiles[1].x + 80);
  for (const auto& t : l.tiles) EXPECT_LE(t.x + t.width, l.width - 8);
}

TEST(Strip, GridOfRowsAndColumnsWithACaption) {
  // 5 tiles in 2 rows of 3: the second row starts one tile, label and margin lower.
  const StripLayout l = strip_layout(5, 2, 3, 100, 80, 6, 14, 24);
  EXPECT_EQ(l.width, 6 + 3 * (100 + 6));
  EXPECT_EQ(l.height, 6 + 2 * (80 + 14 + 6) + 24 + 6);
  ASSERT_EQ(l.tiles.size(), 5u);
  EXPECT_EQ(l.tiles[3].x, 6);
  EXPECT_EQ(l.tiles[3].y, 6 + 80 + 14 + 6);
  EXPECT_EQ(l.label_y[4], l.tiles[4].y + 80 + 3);
  EXPECT_EQ(l.caption_y, 6 + 2 * (80 + 14 + 6));
  int rows = 0, columns = 0;
  strip_grid(100, rows, columns);   // a long strip becomes about square, not 100 tiles wide
  EXPECT_EQ(rows, 10);
  EXPECT_EQ(columns, 10);
  rows = columns = 0;
  strip_grid(5, rows, columns);
  EXPECT_EQ(rows, 1);
  EXPECT_EQ(columns, 5);
  rows = 2;
  columns = 2;
  EXPECT_THROW(strip_grid(5, rows, columns), InputError);   // 2x2 cannot hold 5
}

TEST(Strip, SnapshotFramesFromTimesAndCount) {
  const RunData run = read_run(case_dir("pendulum"));   // 31 frames, t = 0 .. 1
  EXPECT_EQ(snapshot_frames(run, {}, 5), (std::vector<int>{0, 8, 15, 23, 30}));
  EXPECT_EQ(snapshot_frames(run, {0.0, 0.5, 0.51, 1.0}, 0), (std::vector<int>{0, 15, 15, 30}));
  EXPECT_THROW(snapshot_frames(run, {2.0}, 0), InputError);
  EXPECT_EQ(snapshot_frames(run, {}, 100).size(), 31u);
}

TEST(Png, FrameTimeTravelsInATextChunkAndTheFastReaderMatchesStb) {
  Image img(37, 21, 3);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t((i * 7919) % 251);
  img.time = 0.1 + 0.2;   // 17 digits: read back exactly
  const auto dir = gimbal::test::scratch_dir("png_time");
  write_png(dir / "t.png", img);
  Image fast;
  ASSERT_TRUE(read_png_fast(dir / "t.png", fast));
  EXPECT_EQ(fast.pixels, img.pixels);
  ASSERT_TRUE(fast.time.has_value());
  EXPECT_EQ(*fast.time, 0.1 + 0.2);
  EXPECT_EQ(read_png(dir / "t.png").pixels, img.pixels);   // stb skips the chunk
  // Another writer's PNG with the four row filters (sub, up, average, Paeth; made with Python's
  // zlib): the fast reader undoes them as stb does, and finds no time.
  const unsigned char filtered[] = {
      0x89,0x50,0x4e,0x47,0x0d,0x0a,0x1a,0x0a,0x00,0x00,0x00,0x0d,0x49,0x48,0x44,0x52,0x00,0x00,0x00,0x04,0x00,0x00,
      0x00,0x04,0x08,0x02,0x00,0x00,0x00,0x26,0x93,0x09,0x29,0x00,0x00,0x00,0x2f,0x49,0x44,0x41,0x54,0x78,0x9c,0x63,
      0x64,0x30,0x62,0x30,0x95,0xe7,0x35,0x95,0x57,0x37,0x95,0x77,0x64,0x4a,0x14,0x64,0x87,0x23,0xe6,0x49,0xc6,0xdc,
      0xde,0x12,0x5c,0xde,0x12,0xe2,0xde,0x12,0x2a,0x2c,0x40,0x01,0x53,0xb0,0x30,0x90,0x04,0x00,0xc2,0x83,0x07,0x5c,
      0x6d,0x18,0xc9,0x1a,0x00,0x00,0x00,0x00,0x49,0x45,0x4e,0x44,0xae,0x42,0x60,0x82};
  std::ofstream(dir / "filtered.png", std::ios::binary).write(reinterpret_cast<const char*>(filtered), sizeof filtered);
  Image back;
  ASSERT_TRUE(read_png_fast(dir / "filtered.png", back));
  EXPECT_EQ(back.pixels, read_png(dir / "filtered.png").pixels);
  EXPECT_EQ(back.pixels[3 * 5 + 0], 150);   // pixel (1, 1): 1*53 + 97 = 150
  EXPECT_FALSE(back.time.has_value());
  // Truncated: an error naming the file, not a crash.
  std::string bytes;
  {
    std::ifstream in(dir / "t.png", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  Image cut;
  EXPECT_FALSE(read_png_fast(dir / "cut.png", cut));   // no IEND: left to read_png, which fails
  EXPECT_THROW(read_png_with_time(dir / "cut.png"), RenderError);
}

}  // namespace
}  // namespace gimbal::render::test
