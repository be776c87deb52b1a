// The vision network in the agent: an ONNX model (tools/vision) run with OpenCV's DNN module on
// the CPU. Input: the camera image resized to the network's input (320 x 224 for the 320 x 240
// camera: every dimension must be divisible by 32, and resizing keeps the whole field of view)
// by area resampling, as OpenCV's INTER_AREA in training (network_input.h). Outputs at 1/4 of
// the input: heatmaps for ball, goalpost and robot, and segmentation logits for background,
// field and line.
//
// Threads and determinism: OpenCV DNN parallelises each layer over cv::getNumThreads() threads,
// a process-wide setting (cv::setNumThreads) that this class never changes; a program that runs
// one network per worker thread sets it once (vision_eval sets 1). Each net gets its own
// preferences: the OpenCV back end on the CPU target. The outputs do not depend on the thread
// count (each output value is computed by one thread, in a fixed order; a test checks it).
#pragma once

#include "agent/vision/segmentation.h"
#include "robots/config/config.h"
#include "robots/io/robot_io.h"

#include <array>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace agent {

/// The model file is missing, unreadable, or does not fit (input size, outputs); the message
/// names the file and what is wrong.
class VisionModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VisionNetworkParams {
  /// ONNX model; a relative path is taken from the source tree (ADULTSIM_DATA_DIR).
  std::string model_file = "agent/vision/models/vision_light.onnx";
  /// What the model must take (both divisible by 32).
  int input_width_px = 320;
  int input_height_px = 224;

  template <class V>
  void visit(V& v) {
    v("model_file", model_file);
    v("input_width_px", input_width_px, config::Range{32, 4096});
    v("input_height_px", input_height_px, config::Range{32, 4096});
  }
};

enum class HeatmapClass { Ball = 0, Goalpost = 1, Robot = 2 };
constexpr int kNumHeatmapClasses = 3;

/// One frame through the network, at its output resolution (cells).
struct NetworkOutput {
  int width_cells = 0;
  int height_cells = 0;
  /// Row-major heatmaps, indexed by HeatmapClass.
  std::array<std::vector<float>, kNumHeatmapClasses> heatmaps;
  /// Arg-max of the segmentation logits.
  SegmentMap segments;
};

class VisionNetwork {
 public:
  /// Loads and checks the model for camera images of `camera_width_px` x `camera_height_px`:
  /// the file must exist and parse, declare one input of 1 x 3 x input_height_px x
  /// input_width_px, and give outputs `heatmaps` and `segmentation` of 1 x 3 x H/4 x W/4 (also
  /// checked by running it once). Throws VisionModelError otherwise.
  VisionNetwork(const VisionNetworkParams& params, int camera_width_px, int camera_height_px);
  ~VisionNetwork();
  VisionNetwork(const VisionNetwork&) = delete;
  VisionNetwork& operator=(const VisionNetwork&) = delete;

  /// Runs the network on an RGB camera image of the size given at construction (throws
  /// std::invalid_argument otherwise).
  NetworkOutput infer(const robots::CameraImage& image);

  /// The resolved model path.
  const std::filesystem::path& model_path() const;
  /// The model's metadata "size" ("light", "resnet18"), or "" if it has none.
  const std::string& model_size() const;
  /// Camera pixels per output cell, horizontally and vertically.
  double pixels_per_cell_x() const;
  double pixels_per_cell_y() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// `file` as the model path: absolute, or relative to the source tree.
std::filesystem::path resolve_model_path(const std::string& file);

}  // namespace agent
