// The network's input from a camera image: area resampling (OpenCV's INTER_AREA, which
// training uses through python3-opencv: each output pixel is the mean of the input pixels it
// covers, rounded to 8 bits) and the conversion to planar RGB floats in [0, 1], in one pass.
// cv::resize followed by cv::dnn::blobFromImage did the same in two passes and a copy, about
// 2 ms of the 320 x 240 frame's 9 ms on one thread.
#pragma once

#include <cstdint>
#include <vector>

namespace agent {

class NetworkInput {
 public:
  /// From an interleaved RGB image of in_width_px x in_height_px to planes of out_width_px x
  /// out_height_px; shrinks or keeps each dimension (throws std::invalid_argument to enlarge).
  NetworkInput(int in_width_px, int in_height_px, int out_width_px, int out_height_px);

  /// `rgb`: in_height_px rows of in_width_px x 3 bytes; `planes`: 3 x out_height_px x
  /// out_width_px floats (R, G, B planes, each row-major).
  void fill(const std::uint8_t* rgb, float* planes) const;

  int out_width_px() const { return out_width_px_; }
  int out_height_px() const { return out_height_px_; }

 private:
  struct Tap {
    int index;
    float weight;
  };
  /// Per output row (column): the input rows (columns) it covers, with their shares.
  struct Taps {
    std::vector<int> first;  ///< offset into taps of each output index, one more at the end
    std::vector<Tap> taps;
  };
  static Taps area_taps(int in_px, int out_px);

  int in_width_px_, in_height_px_, out_width_px_, out_height_px_;
  Taps rows_, columns_;
  // one row's work space (interleaved RGB): vertical sums at the input's width; horizontal
  // sums and the final values at the output's
  mutable std::vector<float> row_sum_, row_across_, row_value_;
};

}  // namespace agent
