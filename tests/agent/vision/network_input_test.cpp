#include "agent/vision/network_input.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

cv::Mat random_rgb(int width_px, int height_px, std::uint64_t seed) {
  cv::Mat image(height_px, width_px, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  return image;
}

// what training computes (python3-opencv): INTER_AREA on the bytes, then x / 255 as planes
cv::Mat opencv_reference(const cv::Mat& rgb, int out_width_px, int out_height_px) {
  cv::Mat resized;
  cv::resize(rgb, resized, cv::Size(out_width_px, out_height_px), 0.0, 0.0, cv::INTER_AREA);
  return cv::dnn::blobFromImage(resized, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
}

std::vector<float> ours(const cv::Mat& rgb, int out_width_px, int out_height_px) {
  const agent::NetworkInput input(rgb.cols, rgb.rows, out_width_px, out_height_px);
  std::vector<float> planes(static_cast<std::size_t>(3) * out_width_px * out_height_px, -1.0f);
  input.fill(rgb.ptr<std::uint8_t>(), planes.data());
  return planes;
}

TEST(NetworkInput, CameraToNetworkInputIsOpenCvAreaResizeBitForBit) {
  // the agent's case: 320 x 240 to 320 x 224, a scale of 15 / 14 down the image
  const cv::Mat rgb = random_rgb(320, 240, 7);
  const cv::Mat reference = opencv_reference(rgb, 320, 224);
  const std::vector<float> planes = ours(rgb, 320, 224);
  ASSERT_EQ(planes.size(), reference.total());
  const float* ref = reference.ptr<float>();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) differing += planes[i] != ref[i];
  EXPECT_EQ(differing, 0u);
}

TEST(NetworkInput, ShrinkingBothWaysAgreesWithOpenCvWithinOneLevel) {
  // OpenCV accumulates its float sums in another order: a rounding tie may fall the other way
  const cv::Mat rgb = random_rgb(333, 251, 11);
  const cv::Mat reference = opencv_reference(rgb, 160, 96);
  const std::vector<float> planes = ours(rgb, 160, 96);
  const float* ref = reference.ptr<float>();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    EXPECT_LE(std::abs(planes[i] - ref[i]), 1.01f / 255.0f) << i;
    differing += planes[i] != ref[i];
  }
  EXPECT_LT(differing, planes.size() / 1000);
}

TEST(NetworkInput, SameSizeGivesEachByteOver255InItsPlane) {
  const cv::Mat rgb = random_rgb(8, 4, 3);
  const std::vector<float> planes = ours(rgb, 8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x)
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_FLOAT_EQ(planes[static_cast<std::size_t>((ch * 4 + y) * 8 + x)], rgb.at<cv::Vec3b>(y, x)[ch] / 255.0f)
            << x << "," << y << "," << ch;
}

TEST(NetworkInput, HalvingAveragesEachTwoByTwoBlock) {
  cv::Mat rgb(2, 2, CV_8UC3);
  rgb.at<cv::Vec3b>(0, 0) = {0, 10, 255};
  rgb.at<cv::Vec3b>(0, 1) = {100, 20, 255};
  rgb.at<cv::Vec3b>(1, 0) = {0, 30, 0};
  rgb.at<cv::Vec3b>(1, 1) = {100, 41, 0};
  const std::vector<float> planes = ours(rgb, 1, 1);
  EXPECT_FLOAT_EQ(planes[0], 50.0f / 255.0f);
  EXPECT_FLOAT_EQ(planes[1], 25.0f / 255.0f);  // 25.25 rounds down
  EXPECT_FLOAT_EQ(planes[2], 128.0f / 255.0f);  // 127.5 rounds to even
}

TEST(NetworkInput, EnlargingIsRefusedWithBothSizes) {
  try {
    const agent::NetworkInput input(320, 200, 320, 224);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("320 x 224"), std::string::npos) << what;
    EXPECT_NE(what.find("320 x 200"), std::string::npos) << what;
  }
}

}  // namespace
