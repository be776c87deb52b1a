#include "render/video_writer.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>

using adultsim::test::ScratchDir;

namespace {

robots::CameraImage flat_frame(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  robots::CameraImage image;
  image.width_px = w;
  image.height_px = h;
  image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t p = 0; p < image.rgb.size(); p += 3) {
    image.rgb[p] = r;
    image.rgb[p + 1] = g;
    image.rgb[p + 2] = b;
  }
  return image;
}

TEST(VideoWriter, WritesAnMp4ThatReadsBack) {
  const ScratchDir dir("video");
  const auto file = dir / "match.mp4";
  {
    render::VideoWriter video(file, 160, 120, 30.0);
    for (int i = 0; i < 15; ++i) video.write(flat_frame(160, 120, 200, static_cast<std::uint8_t>(10 * i), 30));
    EXPECT_EQ(video.frames_written(), 15);
    EXPECT_THROW(video.write(flat_frame(80, 60, 0, 0, 0)), std::runtime_error) << "wrong size";
  }
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_GT(std::filesystem::file_size(file), 1000u);
  cv::VideoCapture capture(file.string());
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  cv::Mat frame, last;
  while (capture.read(frame)) {
    ++frames;
    last = frame.clone();
  }
  EXPECT_EQ(frames, 15);
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(last.cols, 160);
  EXPECT_EQ(last.rows, 120);
  const cv::Scalar mean = cv::mean(last);  // BGR
  EXPECT_NEAR(mean[2], 200, 12);
  EXPECT_NEAR(mean[1], 140, 12);
  EXPECT_NEAR(mean[0], 30, 12);
  std::filesystem::remove_all(dir);
}

TEST(VideoWriter, UnwritablePathIsAnError) {
  EXPECT_THROW(render::VideoWriter("/nonexistent/dir/match.mp4", 160, 120, 30.0), std::runtime_error);
}

TEST(ImageFiles, PngRoundTripIsExact) {
  const ScratchDir dir("png");
  robots::CameraImage image = flat_frame(7, 5, 1, 2, 3);
  image.rgb[3 * 12 + 1] = 250;
  render::write_png(dir / "a.png", image);
  const robots::CameraImage back = render::read_png(dir / "a.png");
  EXPECT_EQ(back.width_px, 7);
  EXPECT_EQ(back.height_px, 5);
  EXPECT_EQ(back.rgb, image.rgb);
  std::filesystem::remove_all(dir);
}

}  // namespace
