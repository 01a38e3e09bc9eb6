// Videos through FFmpeg, checked with ffprobe: codec, pixel format, even size, 30 fps, the frame
// count and the duration (not hashes: the bitstream depends on threads).
#include <gtest/gtest.h>

#include "common/errors.h"
#include "render/frames.h"
#include "render/video.h"
#include "tests/unit/render/render_test_support.h"

namespace gimbal::render::test {
namespace {
namespace fs = std::filesystem;

EncodeOptions options_for(const std::string& f) {
  EncodeOptions o;
  o.format = f;
  return o;
}

fs::path rendered(const std::string& test, int w, int h) {
  const fs::path dir = gimbal::test::scratch_dir(test);
  fs::copy(case_dir("pendulum"), dir, fs::copy_options::recursive);
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.quiet = true;
  render_frames(read_run(dir), o);   // 31 frames of view "side"
  return dir;
}

TEST(Encode, Mp4IsH264Yuv420pAt30FpsWithEveryFrame) {
  const fs::path dir = rendered("encode_mp4", 160, 120);
  const VideoInfo v = encode_video(dir / "frames" / "side", dir / "out.mp4", options_for("mp4"));
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pix_fmt, "yuv420p");
  EXPECT_EQ(v.width, 160);
  EXPECT_EQ(v.height, 120);
  EXPECT_DOUBLE_EQ(v.fps, 30.0);
  EXPECT_EQ(v.frames, 31);
  EXPECT_NEAR(v.duration, 31.0 / 30, 0.02);
}

TEST(Encode, OddSizesArePaddedToEven) {
  const fs::path dir = rendered("encode_odd", 97, 61);
  const VideoInfo v = encode_video(dir / "frames" / "side", dir / "out.mp4", options_for("mp4"));
  EXPECT_EQ(v.width, 98);
  EXPECT_EQ(v.height, 62);
  EXPECT_EQ(v.frames, 31);
}

TEST(Encode, GifThroughAPaletteKeepsEveryFrame) {
  const fs::path dir = rendered("encode_gif", 96, 72);
  const VideoInfo v = encode_video(dir / "frames" / "side", dir / "out.gif", options_for("gif"));
  EXPECT_EQ(v.codec, "gif");
  EXPECT_EQ(v.frames, 31);
  EXPECT_EQ(v.width, 96);
}

TEST(Encode, GapInTheNumberingIsAnError) {
  const fs::path dir = rendered("encode_gap", 64, 48);
  fs::remove(dir / "frames" / "side" / "000010.png");
  try {
    encode_video(dir / "frames" / "side", dir / "out.mp4", options_for("mp4"));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("000010.png is missing"), std::string::npos) << e.what();
  }
}

TEST(Encode, SpeedKeepsSimulatedTimeByDroppingOrRepeatingFrames) {
  // 31 frames at 30 Hz (t = 0 .. 1 s). Real time at 30 fps: every frame once. At --speed 0.25 the
  // second of motion lasts 4 s of video: each frame shown 4 times (124 video frames). At --speed
  // 2 it lasts half a second: every other frame (about 16).
  const fs::path dir = rendered("encode_speed", 96, 72);
  EncodeOptions o = options_for("mp4");
  o.frame_rate = 30;
  o.speed = 0.25;
  EXPECT_EQ(video_frames(31, o), 124);
  const VideoInfo slow = encode_video(dir / "frames" / "side", dir / "slow.mp4", o);
  EXPECT_NEAR(slow.frames, 124, 1);
  EXPECT_NEAR(slow.duration, 124.0 / 30, 0.05);
  o.speed = 2;
  const VideoInfo fast = encode_video(dir / "frames" / "side", dir / "fast.mp4", o);
  EXPECT_NEAR(fast.frames, 16, 1);
  o.frame_rate = 100;   // a 100 Hz run in real time: 31 frames are 0.31 s, 9 frames at 30 fps
  o.speed = 1;
  EXPECT_EQ(video_frames(31, o), 9);
  o.speed = -1;
  EXPECT_THROW(encode_video(dir / "frames" / "side", dir / "bad.mp4", o), InputError);
}

}  // namespace
}  // namespace gimbal::render::test
