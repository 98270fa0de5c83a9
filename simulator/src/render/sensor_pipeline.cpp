#include "sensor_pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render {

namespace {

// Standard-normal quantiles at (i + 0.5) / 65536: a sensor-noise sample is one table entry picked by 16 bits of a
// counter-based hash. A full-resolution frame needs a million normal draws; Box-Muller costs ~20 ns each, the table
// ~1 ns, and its tails (|x| <= 4.3) are more than a camera's noise model resolves.
const std::array<float, 65536>& normalQuantiles() {
  static const std::array<float, 65536> table = [] {
    std::array<float, 65536> t{};
    for (size_t i = 0; i < t.size(); ++i) {
      const double p = (static_cast<double>(i) + 0.5) / 65536.0;
      double lo = -9.0;
      double hi = 9.0;
      for (int k = 0; k < 60; ++k) {  // bisection on Φ(x) = erfc(-x/√2)/2
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      t[i] = static_cast<float>(0.5 * (lo + hi));
    }
    return t;
  }();
  return table;
}

// Bilinear weights per 1/32-pixel fraction, built as OpenCV's initInterTab2D builds them for INTER_LINEAR
// (INTER_TAB_SIZE = 32): w = {(1-fy)(1-fx), (1-fy)fx, fy(1-fx), fy fx} in float.
constexpr int kTabBits = 5;
constexpr int kTabSize = 1 << kTabBits;
const std::array<std::array<float, 4>, kTabSize * kTabSize>& bilinearTable() {
  static const auto table = [] {
    std::array<std::array<float, 4>, kTabSize * kTabSize> t{};
    const float scale = 1.f / kTabSize;
    for (int i = 0; i < kTabSize; ++i) {
      const float y[2] = {1.f - static_cast<float>(i) * scale, static_cast<float>(i) * scale};
      for (int j = 0; j < kTabSize; ++j) {
        const float x[2] = {1.f - static_cast<float>(j) * scale, static_cast<float>(j) * scale};
        t[static_cast<size_t>(i * kTabSize + j)] = {y[0] * x[0], y[0] * x[1], y[1] * x[0], y[1] * x[1]};
      }
    }
    return t;
  }();
  return table;
}

// A radiance source: value at render pixel index i (float radiance units).
struct R16Source {
  const uint16_t* data;
  float scale;
  float operator()(size_t i) const { return static_cast<float>(data[i]) * scale; }
};
struct FloatSource {
  const float* data;
  float operator()(size_t i) const { return data[i]; }
};

// Electrons, noise, gain and 8-bit quantization of n pixels whose radiance is already warped (in `work`, which it
// overwrites); returns the sum of the output. Two loops without branches or look-ups that the compiler vectorizes
// (one fused loop it does not: the float and byte lanes differ in width).
template <bool kNoise>
uint32_t expose(int n, float* __restrict work, const float* __restrict vignette, const float* __restrict normal,
                float electrons_per_radiance, float read_var, float dn_per_electron, uint8_t* __restrict dst) {
  for (int j = 0; j < n; ++j) {
    float s = work[j] * vignette[j] * electrons_per_radiance;
    if constexpr (kNoise) s += std::sqrt(std::max(s, 0.0f) + read_var) * normal[j];
    float dn = s * dn_per_electron + 0.5f;
    dn = dn < 0.0f ? 0.0f : dn;  // std::clamp(dn, 0, 255), written as selects
    dn = dn > 255.0f ? 255.0f : dn;
    work[j] = dn;
  }
  uint32_t sum = 0;
  for (int j = 0; j < n; ++j) {
    const auto q = static_cast<uint8_t>(static_cast<int32_t>(work[j]));
    dst[j] = q;
    sum += q;
  }
  return sum;
}

}  // namespace

SensorPipeline::SensorPipeline(int width, int height, const std::vector<float>& map_u, const std::vector<float>& map_v,
                               std::vector<float> vignette, int render_w, int render_h,
                               const PhotometricConfig& photometric)
    : width_(width), height_(height), render_w_(render_w), render_h_(render_h), vignette_(std::move(vignette)),
      photometric_(photometric) {
  const size_t count = static_cast<size_t>(width) * height;
  GVINS_ASSERT(render_w < 32000 && render_h < 32000, "render too large for 16-bit taps");
  GVINS_ASSERT(map_u.size() == count && map_v.size() == count && vignette_.size() == count,
               "sensor maps must have width x height entries");
  taps_.resize(count);
  for (size_t i = 0; i < count; ++i) {
    // cv::convertMaps(CV_32FC1 -> CV_16SC2): round to 1/32 pixel (to nearest, ties to even), integer part by an
    // arithmetic shift, fraction in the low bits.
    const auto ix = static_cast<int32_t>(std::lrint(map_u[i] * static_cast<float>(kTabSize)));
    const auto iy = static_cast<int32_t>(std::lrint(map_v[i] * static_cast<float>(kTabSize)));
    // Stored in 16 bits (8-byte taps: the tap array is streamed once per frame). A tap left of, above, right of or
    // below the render by more than a pixel samples only black, which it still does when clamped to one pixel beyond.
    taps_[i].x = static_cast<int16_t>(std::clamp(ix >> kTabBits, -2, render_w));
    taps_[i].y = static_cast<int16_t>(std::clamp(iy >> kTabBits, -2, render_h));
    taps_[i].frac = static_cast<uint16_t>((iy & (kTabSize - 1)) * kTabSize + (ix & (kTabSize - 1)));
  }
}

void SensorPipeline::begin(int subframes) {
  GVINS_ASSERT(subframes >= 1, "at least one sub-frame");
  subframes_ = subframes;
  added_ = 0;
  single_ = nullptr;
}

void SensorPipeline::add(const std::vector<uint16_t>& radiance) {
  GVINS_ASSERT(radiance.size() == static_cast<size_t>(render_w_) * render_h_, "render of the wrong size");
  GVINS_ASSERT(added_ < subframes_, "more sub-frames than begin() announced");
  ++added_;
  if (subframes_ == 1) {
    single_ = &radiance;
    return;
  }
  // The mean as the float sum of scaled renders, added in time order (what cv::Mat += did).
  const auto scale = static_cast<float>(RawFrame::kRadianceRange / 65535.0 / subframes_);
  sum_.resize(radiance.size());
  if (added_ == 1) {
    for (size_t i = 0; i < radiance.size(); ++i) sum_[i] = static_cast<float>(radiance[i]) * scale;
  } else {
    for (size_t i = 0; i < radiance.size(); ++i) sum_[i] += static_cast<float>(radiance[i]) * scale;
  }
}

double SensorPipeline::develop(const SensorFrameParams& frame, std::vector<uint8_t>* pixels) const {
  GVINS_ASSERT(added_ == subframes_, "develop() before every sub-frame was added");
  if (subframes_ == 1) {
    return developFrom(R16Source{single_->data(), static_cast<float>(RawFrame::kRadianceRange / 65535.0)}, frame,
                       pixels);
  }
  return developFrom(FloatSource{sum_.data()}, frame, pixels);
}

template <typename Source>
double SensorPipeline::developFrom(const Source& source, const SensorFrameParams& frame,
                                   std::vector<uint8_t>* pixels) const {
  const PhotometricConfig& p = photometric_;
  const double e_per_dn = p.full_well / 255.0;
  const auto electrons_per_radiance = static_cast<float>(frame.exposure_ms * p.responsivity * e_per_dn);
  const auto dn_per_electron = static_cast<float>(frame.gain / e_per_dn);
  const auto read_var = static_cast<float>(p.read_noise * p.read_noise);
  const std::array<float, 65536>& quantiles = normalQuantiles();
  const auto& weights = bilinearTable();
  const uint64_t frame_key = frame.noise_key;
  const int rw = render_w_;
  const int rh = render_h_;
  pixels->resize(static_cast<size_t>(width_) * height_);
  // Rows in parallel (OpenCV's pool): each pixel's noise depends only on its index, so the result does not depend
  // on the thread count; the row sums are integers (exact in any order).
  //
  // Each row goes in blocks of kBlock pixels through two loops: the gathers (bilinear taps, noise-table entries)
  // into small buffers, then the arithmetic (vignetting, electrons, noise, gain, quantization, the sum) as a loop
  // without branches or table look-ups that the compiler vectorizes. The operations and their order per pixel are
  // those of the single loop this replaced (bit-identical, render_sensor_pipeline_test.cpp); the split removes the
  // data-dependent branches of the clamp and the serial double-precision sum, which cost as much as the rest.
  std::vector<uint32_t> row_sums(static_cast<size_t>(height_), 0);
  const bool noise = p.noise;
  cv::parallel_for_(cv::Range(0, height_), [&](const cv::Range& rows) {
    constexpr int kBlock = 256;
    alignas(64) float radiance[kBlock];
    alignas(64) float normal[kBlock];
    for (int v = rows.start; v < rows.end; ++v) {
      const size_t row_index = static_cast<size_t>(v) * width_;
      uint32_t sum = 0;
      for (int u0 = 0; u0 < width_; u0 += kBlock) {
        const int n = std::min(kBlock, width_ - u0);
        const size_t first = row_index + static_cast<size_t>(u0);
        for (int j = 0; j < n; ++j) {
          const Tap& tap = taps_[first + static_cast<size_t>(j)];
          const std::array<float, 4>& w = weights[tap.frac];
          float L = 0.0f;
          if (static_cast<unsigned>(tap.x) < static_cast<unsigned>(rw - 1) &&
              static_cast<unsigned>(tap.y) < static_cast<unsigned>(rh - 1)) {
            const size_t i0 = static_cast<size_t>(tap.y) * rw + tap.x;
            L = source(i0) * w[0] + source(i0 + 1) * w[1] + source(i0 + rw) * w[2] + source(i0 + rw + 1) * w[3];
          } else if (tap.x < rw && tap.x + 1 >= 0 && tap.y < rh && tap.y + 1 >= 0) {
            // At the render's edge: samples outside it are black (cv::remap's BORDER_CONSTANT 0).
            float s[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            for (int k = 0; k < 4; ++k) {
              const int x = tap.x + (k & 1);
              const int y = tap.y + (k >> 1);
              if (x >= 0 && y >= 0 && x < rw && y < rh) s[k] = source(static_cast<size_t>(y) * rw + x);
            }
            L = s[0] * w[0] + s[1] * w[1] + s[2] * w[2] + s[3] * w[3];
          }
          radiance[j] = L;
        }
        if (noise) {
          // 4 draws of 16 bits per hash of (frame key, pixel index / 4).
          uint64_t bits = splitMix64(frame_key + (first >> 2)) >> (16 * (first & 3));
          for (int j = 0; j < n; ++j) {
            const size_t index = first + static_cast<size_t>(j);
            if ((index & 3) == 0) bits = splitMix64(frame_key + (index >> 2));
            normal[j] = quantiles[bits & 0xffff];
            bits >>= 16;
          }
        }
        const float* vignette = vignette_.data() + first;
        uint8_t* dst = pixels->data() + first;
        if (noise) {
          sum += expose<true>(n, radiance, vignette, normal, electrons_per_radiance, read_var, dn_per_electron, dst);
        } else {
          sum += expose<false>(n, radiance, vignette, normal, electrons_per_radiance, read_var, dn_per_electron, dst);
        }
      }
      row_sums[static_cast<size_t>(v)] = sum;
    }
  });
  uint64_t total = 0;
  for (uint32_t r : row_sums) total += r;
  return static_cast<double>(total) / static_cast<double>(pixels->size());
}

}  // namespace gvins::sim::render
