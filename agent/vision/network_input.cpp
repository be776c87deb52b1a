#include "agent/vision/network_input.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace agent {

namespace {

// 8-bit rounding of a row of sums (ties to even, as cvRound) and the network's scaling, as
// cv::Mat::convertTo(CV_32F, 1 / 255.0) computes it: k * float(1 / 255.0)
void round_and_scale(const float* sum, std::size_t n, float* out) {
  const auto scale = static_cast<float>(1.0 / 255.0);
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 lo = _mm_setzero_ps(), hi = _mm_set1_ps(255.0f), scale4 = _mm_set1_ps(scale);
  for (; i + 4 <= n; i += 4) {
    const __m128 v = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(sum + i), lo), hi);
    _mm_storeu_ps(out + i, _mm_mul_ps(_mm_cvtepi32_ps(_mm_cvtps_epi32(v)), scale4));
  }
#endif
  for (; i < n; ++i) out[i] = static_cast<float>(std::lrintf(std::clamp(sum[i], 0.0f, 255.0f))) * scale;
}

}  // namespace

NetworkInput::Taps NetworkInput::area_taps(int in_px, int out_px) {
  Taps t;
  const double scale = static_cast<double>(in_px) / out_px;
  t.first.reserve(static_cast<std::size_t>(out_px) + 1);
  for (int d = 0; d < out_px; ++d) {
    t.first.push_back(static_cast<int>(t.taps.size()));
    // the output pixel covers [d scale, (d + 1) scale) of the input
    const double begin = d * scale, end = (d + 1) * scale;
    for (int k = static_cast<int>(std::floor(begin)); k < std::min(in_px, static_cast<int>(std::ceil(end))); ++k) {
      const double overlap = std::min<double>(end, k + 1) - std::max<double>(begin, k);
      if (overlap > 1e-9) t.taps.push_back({k, static_cast<float>(overlap / scale)});
    }
  }
  t.first.push_back(static_cast<int>(t.taps.size()));
  return t;
}

NetworkInput::NetworkInput(int in_width_px, int in_height_px, int out_width_px, int out_height_px)
    : in_width_px_(in_width_px),
      in_height_px_(in_height_px),
      out_width_px_(out_width_px),
      out_height_px_(out_height_px) {
  if (out_width_px <= 0 || out_height_px <= 0 || out_width_px > in_width_px || out_height_px > in_height_px)
    throw std::invalid_argument("vision: the network input " + std::to_string(out_width_px) + " x " +
                                std::to_string(out_height_px) + " must not be larger than the camera image " +
                                std::to_string(in_width_px) + " x " + std::to_string(in_height_px));
  rows_ = area_taps(in_height_px, out_height_px);
  columns_ = area_taps(in_width_px, out_width_px);
  row_sum_.resize(static_cast<std::size_t>(in_width_px) * 3);
  row_across_.resize(static_cast<std::size_t>(out_width_px) * 3);
  row_value_.resize(static_cast<std::size_t>(out_width_px) * 3);
}

void NetworkInput::fill(const std::uint8_t* rgb, float* planes) const {
  const std::size_t in_row = static_cast<std::size_t>(in_width_px_) * 3;
  const std::size_t out_row = static_cast<std::size_t>(out_width_px_) * 3;
  const std::size_t plane = static_cast<std::size_t>(out_width_px_) * out_height_px_;
  const bool same_width = in_width_px_ == out_width_px_;
  float* sum = row_sum_.data();
  float* across = row_across_.data();
  float* value = row_value_.data();
  for (int y = 0; y < out_height_px_; ++y) {
    // vertical: the covered rows, weighted
    const Tap* r = rows_.taps.data() + rows_.first[static_cast<std::size_t>(y)];
    const Tap* r_end = rows_.taps.data() + rows_.first[static_cast<std::size_t>(y) + 1];
    const std::uint8_t* src = rgb + static_cast<std::size_t>(r->index) * in_row;
    for (std::size_t i = 0; i < in_row; ++i) sum[i] = r->weight * static_cast<float>(src[i]);
    for (++r; r < r_end; ++r) {
      src = rgb + static_cast<std::size_t>(r->index) * in_row;
      for (std::size_t i = 0; i < in_row; ++i) sum[i] += r->weight * static_cast<float>(src[i]);
    }
    // horizontal
    if (!same_width) {
      for (int x = 0; x < out_width_px_; ++x) {
        float v[3] = {0.0f, 0.0f, 0.0f};
        const Tap* c = columns_.taps.data() + columns_.first[static_cast<std::size_t>(x)];
        const Tap* c_end = columns_.taps.data() + columns_.first[static_cast<std::size_t>(x) + 1];
        for (; c < c_end; ++c)
          for (int ch = 0; ch < 3; ++ch) v[ch] += c->weight * sum[3 * c->index + ch];
        for (int ch = 0; ch < 3; ++ch) across[3 * x + ch] = v[ch];
      }
    }
    round_and_scale(same_width ? sum : across, out_row, value);
    // interleaved RGB to the three planes
    float* out_r = planes + static_cast<std::size_t>(y) * out_width_px_;
    float* out_g = out_r + plane;
    float* out_b = out_g + plane;
    for (int x = 0; x < out_width_px_; ++x) {
      out_r[x] = value[3 * x];
      out_g[x] = value[3 * x + 1];
      out_b[x] = value[3 * x + 2];
    }
  }
}

}  // namespace agent
