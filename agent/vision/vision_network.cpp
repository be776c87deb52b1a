#include "agent/vision/vision_network.h"

#include "agent/vision/network_input.h"
#include "agent/vision/onnx_info.h"

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include <algorithm>

namespace agent {

namespace {

constexpr const char* kHeatmapOutput = "heatmaps";
constexpr const char* kSegmentOutput = "segmentation";

std::string shape_text(const cv::Mat& m) {
  std::vector<std::int64_t> dims(m.size.p, m.size.p + m.dims);
  return dims_text(dims);
}

}  // namespace

std::filesystem::path resolve_model_path(const std::string& file) {
  const std::filesystem::path path(file);
  if (path.is_absolute()) return path;
  return std::filesystem::path(ADULTSIM_DATA_DIR) / path;
}

struct VisionNetwork::Impl {
  std::filesystem::path path;
  std::string size;
  int camera_width_px = 0;
  int camera_height_px = 0;
  int input_width_px = 0;
  int input_height_px = 0;
  int out_width = 0;
  int out_height = 0;
  cv::dnn::Net net;
  std::vector<cv::String> output_names{kHeatmapOutput, kSegmentOutput};
  std::unique_ptr<NetworkInput> input;
  cv::Mat blob;

  [[noreturn]] void fail(const std::string& problem) const {
    throw VisionModelError("vision: model '" + path.string() + "': " + problem);
  }

  // `rgb`: a camera image, RGB already, as the network was trained
  std::vector<cv::Mat> forward(const std::uint8_t* rgb) {
    input->fill(rgb, blob.ptr<float>());
    net.setInput(blob);
    std::vector<cv::Mat> outputs;
    net.forward(outputs, output_names);
    return outputs;
  }
};

VisionNetwork::VisionNetwork(const VisionNetworkParams& params, int camera_width_px, int camera_height_px)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = resolve_model_path(params.model_file);
  m.camera_width_px = camera_width_px;
  m.camera_height_px = camera_height_px;
  m.input_width_px = params.input_width_px;
  m.input_height_px = params.input_height_px;
  if (params.input_width_px % 32 || params.input_height_px % 32)
    m.fail("input_width_px and input_height_px must be divisible by 32, not " + std::to_string(params.input_width_px) +
           " x " + std::to_string(params.input_height_px));
  if (!std::filesystem::is_regular_file(m.path)) m.fail("no such file");

  OnnxModelInfo info;
  try {
    info = read_onnx_info(m.path);
  } catch (const std::exception& e) {
    m.fail(e.what());
  }
  const std::vector<std::int64_t> expected_input{1, 3, params.input_height_px, params.input_width_px};
  if (info.inputs.size() != 1) m.fail("expected one input, found " + std::to_string(info.inputs.size()));
  if (info.inputs[0].dims != expected_input)
    m.fail("input '" + info.inputs[0].name + "' is " + dims_text(info.inputs[0].dims) + ", expected " +
           dims_text(expected_input) + " (input_height_px x input_width_px)");
  m.out_width = params.input_width_px / 4;
  m.out_height = params.input_height_px / 4;
  const std::vector<std::int64_t> expected_output{1, 3, m.out_height, m.out_width};
  std::string found;
  for (const OnnxTensorInfo& o : info.outputs) found += (found.empty() ? "" : ", ") + o.name + " " + dims_text(o.dims);
  for (const char* name : {kHeatmapOutput, kSegmentOutput}) {
    const auto it = std::find_if(info.outputs.begin(), info.outputs.end(),
                                 [&](const OnnxTensorInfo& o) { return o.name == name; });
    if (it == info.outputs.end() || it->dims != expected_output)
      m.fail("expected outputs heatmaps and segmentation of " + dims_text(expected_output) + ", found " + found);
  }
  if (const auto it = info.metadata.find("size"); it != info.metadata.end()) m.size = it->second;
  try {
    m.input = std::make_unique<NetworkInput>(camera_width_px, camera_height_px, m.input_width_px, m.input_height_px);
  } catch (const std::invalid_argument& e) {
    m.fail(e.what());
  }
  const int blob_dims[4] = {1, 3, m.input_height_px, m.input_width_px};
  m.blob.create(4, blob_dims, CV_32F);

  try {
    m.net = cv::dnn::readNetFromONNX(m.path.string());
    m.net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    m.net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    // one run at start-up: the importer accepted it, and it gives what it declares
    const std::vector<std::uint8_t> black(static_cast<std::size_t>(camera_width_px) * camera_height_px * 3, 0);
    const std::vector<cv::Mat> outputs = m.forward(black.data());
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const cv::Mat& o = outputs[i];
      if (o.dims != 4 || o.size[0] != 1 || o.size[1] != 3 || o.size[2] != m.out_height || o.size[3] != m.out_width)
        m.fail(std::string("output ") + m.output_names[i] + " is " + shape_text(o) + " when run, expected " +
               dims_text(expected_output));
    }
  } catch (const cv::Exception& e) {
    m.fail(std::string("OpenCV cannot run it: ") + e.what());
  }
}

VisionNetwork::~VisionNetwork() = default;

NetworkOutput VisionNetwork::infer(const robots::CameraImage& image) {
  Impl& m = *impl_;
  if (image.width_px != m.camera_width_px || image.height_px != m.camera_height_px ||
      image.rgb.size() != static_cast<std::size_t>(image.width_px) * image.height_px * 3)
    throw std::invalid_argument("vision: camera image is " + std::to_string(image.width_px) + " x " +
                                std::to_string(image.height_px) + ", the network was set up for " +
                                std::to_string(m.camera_width_px) + " x " + std::to_string(m.camera_height_px));
  const std::vector<cv::Mat> outputs = m.forward(image.rgb.data());
  NetworkOutput out;
  out.width_cells = m.out_width;
  out.height_cells = m.out_height;
  const std::size_t cells = static_cast<std::size_t>(m.out_width) * m.out_height;
  const float* heat = outputs[0].ptr<float>();
  for (int c = 0; c < kNumHeatmapClasses; ++c) out.heatmaps[c].assign(heat + c * cells, heat + (c + 1) * cells);
  const float* logits = outputs[1].ptr<float>();
  out.segments.width = m.out_width;
  out.segments.height = m.out_height;
  out.segments.class_id.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    // ties go to the lower class, so that the result is deterministic
    std::uint8_t best = 0;
    for (std::uint8_t c = 1; c < 3; ++c)
      if (logits[c * cells + i] > logits[best * cells + i]) best = c;
    out.segments.class_id[i] = best;
  }
  return out;
}

const std::filesystem::path& VisionNetwork::model_path() const { return impl_->path; }
const std::string& VisionNetwork::model_size() const { return impl_->size; }
double VisionNetwork::pixels_per_cell_x() const { return static_cast<double>(impl_->camera_width_px) / impl_->out_width; }
double VisionNetwork::pixels_per_cell_y() const {
  return static_cast<double>(impl_->camera_height_px) / impl_->out_height;
}

}  // namespace agent
