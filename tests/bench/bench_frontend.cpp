// Front-end speed: median ms per frame at 1280x1024 with 200 features, split into pyramid, tracking,
// detection and RANSAC (issue 6). Frames: a seeded random texture moved by a smooth homography (translation,
// rotation, zoom), played forwards and backwards so the motion stays continuous however many iterations run.
// One core: OpenCV's own threading is switched off and the detector uses one thread (unless --threads is given
// through the benchmark argument).
//
// Run: build/release/tests/gvins_bench_frontend [--benchmark_min_time=...]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/common/camera_model.h"
#include "gvins/estimator/frontend/visual_frontend.h"
#include "../estimator/frontend_test_images.h"

namespace {

using namespace gvins;

/// A pose source that always answers identity: the benchmark measures the cost, not the INS benefit.
class IdentityPoses : public PoseSource {
 public:
  std::optional<Eigen::Isometry3d> poseAt(TimeNs) const override { return Eigen::Isometry3d::Identity(); }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_FrontendFrame(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  cv::setNumThreads(threads > 1 ? threads : 0);  // 0: OpenCV runs everything sequentially
  const int width = 1280, height = 1024, n_frames = 30;
  const cv::Mat base = test::randomTexture(width + 400, height + 400, 1);
  std::vector<cv::Mat> frames;
  for (int k = 0; k < n_frames; ++k) {
    const double a = 0.002 * k, s = 1.0 + 0.001 * k;
    const cv::Matx23d M(s * std::cos(a), -s * std::sin(a), -200.0 + 6.0 * k, s * std::sin(a), s * std::cos(a),
                        -200.0 + 2.0 * k);
    cv::Mat f;
    cv::warpAffine(base, f, cv::Mat(M), cv::Size(width, height), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    frames.push_back(f);
  }
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 800.0;
  k.cx = 639.5;
  k.cy = 511.5;
  k.k1 = -0.09;
  k.k2 = 0.08;
  FrontendConfig config;
  config.detector.num_threads = threads;
  VisualFrontend frontend(config, CameraModel(k), Eigen::Isometry3d::Identity(), 0);
  const IdentityPoses poses;

  std::vector<double> total, pyramid, tracking, ransac, detection, detection_kf, features;
  int64_t i = 0;
  for (auto _ : state) {
    const int64_t cycle = i % (2 * n_frames - 2);
    const int index = static_cast<int>(cycle < n_frames ? cycle : 2 * n_frames - 2 - cycle);
    const FrameResult r = frontend.processImage((i + 1) * 50'000'000, frames[static_cast<size_t>(index)], poses);
    ++i;
    benchmark::DoNotOptimize(r.observations.data());
    total.push_back(r.timing.total_ms);
    pyramid.push_back(r.timing.pyramid_ms);
    tracking.push_back(r.timing.tracking_ms);
    ransac.push_back(r.timing.ransac_ms);
    detection.push_back(r.timing.detection_ms);
    if (r.type == FrameType::kKeyframe) detection_kf.push_back(r.timing.detection_ms);
    features.push_back(static_cast<double>(r.observations.size()));
  }
  state.counters["total_ms_median"] = median(total);
  state.counters["pyramid_ms_median"] = median(pyramid);
  state.counters["tracking_ms_median"] = median(tracking);
  state.counters["ransac_ms_median"] = median(ransac);
  state.counters["detection_ms_median"] = median(detection);
  state.counters["detection_ms_median_keyframes"] = median(detection_kf);
  state.counters["keyframe_fraction"] = static_cast<double>(detection_kf.size()) / std::max<size_t>(1, total.size());
  state.counters["features_median"] = median(features);
}

// Arg: detector threads (1 = the single-core figure of the issue).
BENCHMARK(BM_FrontendFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(300);

}  // namespace

BENCHMARK_MAIN();
