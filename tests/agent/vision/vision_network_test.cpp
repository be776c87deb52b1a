#include "agent/vision/vision_network.h"

#include "agent/vision/onnx_info.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using adultsim::test::ScratchDir;

namespace {

namespace fs = std::filesystem;

// a tiny protobuf writer, enough for an ONNX graph of one Relu
std::string varint(std::uint64_t v) {
  std::string s;
  while (v >= 0x80) {
    s.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  s.push_back(static_cast<char>(v));
  return s;
}
std::string field_varint(int number, std::uint64_t v) { return varint(static_cast<std::uint64_t>(number) << 3) + varint(v); }
std::string field_bytes(int number, const std::string& bytes) {
  return varint((static_cast<std::uint64_t>(number) << 3) | 2) + varint(bytes.size()) + bytes;
}
std::string value_info(const std::string& name, const std::vector<int>& dims) {
  std::string shape;
  for (int d : dims) shape += field_bytes(1, field_varint(1, d));
  const std::string tensor_type = field_varint(1, 1) + field_bytes(2, shape);  // float, shape
  return field_bytes(1, name) + field_bytes(2, field_bytes(1, tensor_type));
}
// a model image -> Relu -> each of `outputs` (name, dims)
std::string relu_model(const std::vector<int>& input_dims,
                       const std::vector<std::pair<std::string, std::vector<int>>>& outputs) {
  std::string graph;
  for (const auto& [name, dims] : outputs)
    graph += field_bytes(1, field_bytes(1, "image") + field_bytes(2, name) + field_bytes(4, "Relu"));
  graph += field_bytes(2, "g") + field_bytes(11, value_info("image", input_dims));
  for (const auto& [name, dims] : outputs) graph += field_bytes(12, value_info(name, dims));
  const std::string opset = field_bytes(1, "") + field_varint(2, 11);
  return field_varint(1, 7) + field_bytes(8, opset) + field_bytes(7, graph);
}
fs::path write(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

// the error message of constructing a network from `file`
std::string load_error(const fs::path& file, agent::VisionNetworkParams params = {}) {
  params.model_file = file.string();
  try {
    agent::VisionNetwork net(params, 320, 240);
  } catch (const agent::VisionModelError& e) {
    return e.what();
  }
  return "";
}

TEST(VisionNetwork, MissingFileIsNamed) {
  const ScratchDir dir;
  const fs::path file = dir / "no_such_model.onnx";
  const std::string error = load_error(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
}

TEST(VisionNetwork, FileThatIsNotOnnxIsNamed) {
  const ScratchDir dir;
  const fs::path file = write(dir / "garbage.onnx", "\xff\xff\xff\xff this is no protobuf");
  const std::string error = load_error(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("not a well-formed ONNX model"), std::string::npos) << error;
}

TEST(VisionNetwork, WrongInputSizeIsNamed) {
  const ScratchDir dir;
  const fs::path file = write(dir / "wrong_input.onnx",
                              relu_model({1, 3, 240, 320}, {{"heatmaps", {1, 3, 60, 80}}, {"segmentation", {1, 3, 60, 80}}}));
  const std::string error = load_error(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("input 'image' is 1x3x240x320, expected 1x3x224x320"), std::string::npos) << error;
}

TEST(VisionNetwork, WrongOutputsAreNamed) {
  const ScratchDir dir;
  const fs::path renamed =
      write(dir / "renamed.onnx", relu_model({1, 3, 224, 320}, {{"y", {1, 3, 56, 80}}, {"z", {1, 3, 56, 80}}}));
  std::string error = load_error(renamed);
  EXPECT_NE(error.find(renamed.string()), std::string::npos) << error;
  EXPECT_NE(error.find("expected outputs heatmaps and segmentation of 1x3x56x80, found y 1x3x56x80, z 1x3x56x80"),
            std::string::npos)
      << error;
  const fs::path full_res = write(
      dir / "full_res.onnx", relu_model({1, 3, 224, 320}, {{"heatmaps", {1, 3, 224, 320}}, {"segmentation", {1, 3, 224, 320}}}));
  error = load_error(full_res);
  EXPECT_NE(error.find("found heatmaps 1x3x224x320, segmentation 1x3x224x320"), std::string::npos) << error;
}

TEST(VisionNetwork, DeclaredShapesThatDoNotRunAreCaught) {
  // declares the right outputs, but a Relu gives them at the input's size
  const ScratchDir dir;
  const fs::path file = write(dir / "lies.onnx",
                              relu_model({1, 3, 224, 320}, {{"heatmaps", {1, 3, 56, 80}}, {"segmentation", {1, 3, 56, 80}}}));
  const std::string error = load_error(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("when run"), std::string::npos) << error;
}

TEST(VisionNetwork, CommittedModelLoadsAndDeclaresItsShape) {
  agent::VisionNetworkParams params;
  const agent::OnnxModelInfo info = agent::read_onnx_info(agent::resolve_model_path(params.model_file));
  ASSERT_EQ(info.inputs.size(), 1u);
  EXPECT_EQ(agent::dims_text(info.inputs[0].dims), "1x3x224x320");
  EXPECT_EQ(info.metadata.at("size"), "light");
  agent::VisionNetwork net(params, 320, 240);
  EXPECT_DOUBLE_EQ(net.pixels_per_cell_x(), 4.0);
  EXPECT_NEAR(net.pixels_per_cell_y(), 240.0 / 56.0, 1e-12);
  robots::CameraImage image{0, 320, 240, std::vector<std::uint8_t>(320 * 240 * 3, 90)};
  const agent::NetworkOutput out = net.infer(image);
  EXPECT_EQ(out.width_cells, 80);
  EXPECT_EQ(out.height_cells, 56);
  EXPECT_EQ(out.segments.class_id.size(), 80u * 56u);
  image.width_px = 640;
  EXPECT_THROW(net.infer(image), std::invalid_argument);
}

TEST(VisionNetwork, OutputsDoNotDependOnTheThreadCount) {
  agent::VisionNetwork net(agent::VisionNetworkParams{}, 320, 240);
  robots::CameraImage image{0, 320, 240, std::vector<std::uint8_t>(320 * 240 * 3)};
  for (std::size_t k = 0; k < image.rgb.size(); ++k) image.rgb[k] = static_cast<std::uint8_t>((k * 2654435761u) >> 24);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const agent::NetworkOutput one = net.infer(image);
  cv::setNumThreads(2);
  const agent::NetworkOutput two = net.infer(image);
  cv::setNumThreads(threads);
  for (int c = 0; c < agent::kNumHeatmapClasses; ++c) EXPECT_EQ(one.heatmaps[c], two.heatmaps[c]) << c;
  EXPECT_EQ(one.segments.class_id, two.segments.class_id);
}

TEST(VisionNetwork, ConfiguredInputSizeMustMatchTheModel) {
  agent::VisionNetworkParams params;
  params.input_height_px = 256;
  const std::string error = load_error(agent::resolve_model_path(params.model_file), params);
  EXPECT_NE(error.find("vision_light.onnx"), std::string::npos) << error;
  EXPECT_NE(error.find("is 1x3x224x320, expected 1x3x256x320"), std::string::npos) << error;
}

TEST(VisionNetwork, CameraImageSmallerThanTheInputIsRefused) {
  const agent::VisionNetworkParams params;
  try {
    agent::VisionNetwork net(params, 320, 200);
    FAIL() << "no error";
  } catch (const agent::VisionModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vision_light.onnx"), std::string::npos) << what;
    EXPECT_NE(what.find("must not be larger than the camera image 320 x 200"), std::string::npos) << what;
  }
}

}  // namespace
