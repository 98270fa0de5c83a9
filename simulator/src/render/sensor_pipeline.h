#pragma once
/// The sensor half of the camera (internal to CameraSimulator): from the ideal R16 radiance render (or the mean of
/// several, motion blur) to the 8-bit image, in one pass over the output pixels — lens warp by bilinear sampling at
/// the pixel's undistorted position, vignetting, shot and read noise, gain, quantization.
///
/// It computes exactly what the former chain did (R16 -> float image (convertTo), cv::remap INTER_LINEAR with the
/// fixed-point maps of cv::convertMaps, then the noise loop): the same 1/32-pixel map quantization, the same float
/// bilinear weights and summation order, the same noise hash. Fusing the steps removes a float image the size of
/// the margin render, a remapped float image and two passes over memory. A GL second pass doing the same was
/// measured slower on llvmpipe (doc/camera_pipeline.md).

#include <cstdint>
#include <vector>

#include "gvins/simulator/render/camera_config.h"

namespace gvins::sim::render {

/// Exposure state and noise key of one frame.
struct SensorFrameParams {
  double exposure_ms = 8.0;
  double gain = 1.0;
  uint64_t noise_key = 0;  ///< per-frame key of the counter-based noise hash
};

class SensorPipeline {
 public:
  SensorPipeline() = default;
  /// map_u/map_v: ideal-render position (render pixels, pixel-centre convention) of each output pixel, row-major
  /// width x height; vignette: relative exposure per output pixel; the render is render_w x render_h.
  SensorPipeline(int width, int height, const std::vector<float>& map_u, const std::vector<float>& map_v,
                 std::vector<float> vignette, int render_w, int render_h, const PhotometricConfig& photometric);

  /// Starts a frame of `subframes` renders; add() each R16 render (render_w x render_h) in time order.
  void begin(int subframes);
  void add(const std::vector<uint16_t>& radiance);
  /// Develops the frame into `pixels` (width x height) and returns their mean (DN).
  double develop(const SensorFrameParams& frame, std::vector<uint8_t>* pixels) const;

 private:
  template <typename Source>
  double developFrom(const Source& source, const SensorFrameParams& frame, std::vector<uint8_t>* pixels) const;

  struct Tap {
    int16_t x = 0, y = 0;  // top-left sample in the render (clamped to [-2, render size])
    uint16_t frac = 0;     // (fy * 32 + fx), 1/32-pixel fractions
  };
  int width_ = 0, height_ = 0, render_w_ = 0, render_h_ = 0;
  std::vector<Tap> taps_;
  std::vector<float> vignette_;
  PhotometricConfig photometric_;
  int subframes_ = 1;
  int added_ = 0;
  const std::vector<uint16_t>* single_ = nullptr;  // the render itself when subframes == 1 (no copy)
  std::vector<float> sum_;                         // the radiance mean when subframes > 1
};

}  // namespace gvins::sim::render
