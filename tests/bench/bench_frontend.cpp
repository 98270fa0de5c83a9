// Front-end speed: ms per frame at 1280x1024 with 200 features on one core, split into the stages of
// FrontendTiming. Frames: a seeded random texture moved by a smooth similarity (6 px/frame translation,
// rotation, zoom), played forwards and backwards so the motion stays continuous however many iterations run. The
// pose source answers identity, so the initial flow is the previous pixel (the ~6 px motion is found by the
// pyramid): the cost without the INS benefit.
//
// One core: OpenCV's own threading is switched off (cv::setNumThreads(0): every parallel_for_ runs inline) and the
// detector uses one thread; run it under `taskset -c 0` as well. Two cases per thread count: the tracker and
// detector settings before the speed work (window 21, 30 iterations, ...), the current defaults and the fast
// option (17 x 17 window), in the same run. Then micro-benchmarks of the OpenCV calls behind each stage.
//
// Run: taskset -c 0 build/release/tests/gvins_bench_frontend [--benchmark_filter=Frame]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "gvins/common/camera_model.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "gvins/estimator/frontend/visual_frontend.h"
#include "../estimator/frontend_test_images.h"

namespace {

using namespace gvins;

/// A pose source that always answers identity: the benchmark measures the cost, not the INS benefit.
class IdentityPoses : public PoseSource {
 public:
  std::optional<Eigen::Isometry3d> poseAt(TimeNs) const override { return Eigen::Isometry3d::Identity(); }
};

constexpr int kWidth = 1280, kHeight = 1024, kFrames = 30;

/// The sequence moving `step_px` per frame (6: the flow the identity pose source leaves to the pyramid; 1: the
/// residual an INS prediction good to ~1 px leaves, so LK converges as in the aided tracker).
const std::vector<cv::Mat>& frames(int step_px = 6) {
  static std::map<int, std::vector<cv::Mat>> cache;
  std::vector<cv::Mat>& out = cache[step_px];
  if (out.empty()) {
    const cv::Mat base = test::randomTexture(kWidth + 400, kHeight + 400, 1);
    const double r = step_px / 6.0;
    for (int k = 0; k < kFrames; ++k) {
      const double a = 0.002 * r * k, s = 1.0 + 0.001 * r * k;
      const cv::Matx23d M(s * std::cos(a), -s * std::sin(a), -200.0 + 6.0 * r * k, s * std::sin(a), s * std::cos(a),
                          -200.0 + 2.0 * r * k);
      cv::Mat img;
      cv::warpAffine(base, img, cv::Mat(M), cv::Size(kWidth, kHeight), cv::INTER_LINEAR, cv::BORDER_REFLECT);
      out.push_back(img);
    }
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// The tracker settings before the speed work (for the same-run comparison).
FrontendConfig previousDefaults() {
  FrontendConfig c;
  c.tracker.window_px = 21;
  c.tracker.max_iterations = 30;
  c.tracker.max_pyramid_level = 3;
  c.tracker.backward_max_pyramid_level = 3;
  return c;
}

void BM_FrontendFrame(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int settings = static_cast<int>(state.range(1));
  cv::setNumThreads(threads > 1 ? threads : 0);  // 0: OpenCV runs everything sequentially
  CameraIntrinsics k;
  k.width = kWidth;
  k.height = kHeight;
  k.fx = k.fy = 800.0;
  k.cx = 639.5;
  k.cy = 511.5;
  k.k1 = -0.09;
  k.k2 = 0.08;
  FrontendConfig config = settings == 0 ? previousDefaults() : FrontendConfig{};
  if (settings == 2) config.tracker.window_px = 17;  // the documented fast option (see TrackerConfig::window_px)
  config.detector.num_threads = threads;
  VisualFrontend frontend(config, CameraModel(k), Eigen::Isometry3d::Identity(), 0);
  const IdentityPoses poses;
  const std::vector<cv::Mat>& f = frames(static_cast<int>(state.range(2)));

  struct Series {
    const char* name;
    double FrontendTiming::*field;
    std::vector<double> all, keyframes;
  };
  std::vector<Series> series = {{"total", &FrontendTiming::total_ms, {}, {}},
                                {"pyramid", &FrontendTiming::pyramid_ms, {}, {}},
                                {"tracking", &FrontendTiming::tracking_ms, {}, {}},
                                {"ransac", &FrontendTiming::ransac_ms, {}, {}},
                                {"detection", &FrontendTiming::detection_ms, {}, {}},
                                {"triangulation", &FrontendTiming::triangulation_ms, {}, {}},
                                {"preprocess", &FrontendTiming::preprocess_ms, {}, {}}};
  std::vector<double> features;
  int64_t i = 0;
  for (auto _ : state) {
    const int64_t cycle = i % (2 * kFrames - 2);
    const int index = static_cast<int>(cycle < kFrames ? cycle : 2 * kFrames - 2 - cycle);
    const FrameResult r = frontend.processImage((i + 1) * 50'000'000, f[static_cast<size_t>(index)], poses);
    ++i;
    benchmark::DoNotOptimize(r.observations.data());
    if (i <= 2) continue;  // the start-up (first detection on an empty image) is not a steady-state frame
    for (Series& s : series) {
      s.all.push_back(r.timing.*s.field);
      if (r.type == FrameType::kKeyframe) s.keyframes.push_back(r.timing.*s.field);
    }
    features.push_back(static_cast<double>(r.observations.size()));
  }
  for (const Series& s : series) {
    const std::string n = s.name;
    state.counters[n + "_med"] = percentile(s.all, 0.5);
    state.counters[n + "_mean"] = mean(s.all);
    state.counters[n + "_p95"] = percentile(s.all, 0.95);
  }
  state.counters["kf_total_med"] = percentile(series[0].keyframes, 0.5);
  state.counters["kf_detection_med"] = percentile(series[4].keyframes, 0.5);
  state.counters["kf_fraction"] =
      static_cast<double>(series[0].keyframes.size()) / std::max<size_t>(1, series[0].all.size());
  state.counters["features_med"] = percentile(features, 0.5);
}

// Args: detector threads (1 = one core, the figure doc/visual_frontend.md quotes), settings (0 = the tracker
// settings before the speed work, 1 = current defaults, 2 = current defaults with the fast 17 x 17 LK window), image
// motion per frame (px; 6 = unpredicted flow, 1 = what is left after an INS prediction).
BENCHMARK(BM_FrontendFrame)
    ->ArgNames({"threads", "settings", "step_px"})
    ->Args({1, 0, 6})
    ->Args({1, 1, 6})
    ->Args({1, 2, 6})
    ->Args({2, 1, 6})
    ->Args({1, 1, 1})
    ->Args({1, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(302);

// ---- Micro-benchmarks of the OpenCV calls behind each stage (one core) ----

struct MicroData {
  cv::Mat a, b;
  std::vector<cv::Point2f> pts, guess;
  MicroData() {
    a = frames()[10];
    b = frames()[11];
    pts = FeatureDetector(DetectorConfig{}).detect(a, {});
    // The guess: the previous pixel moved by the mean translation of the sequence (6, 2) px plus (0.7, -0.5) px;
    // the frames also rotate and zoom about the image origin, so it is off by ~1-4 px, like a rough prediction.
    for (const cv::Point2f& p : pts) guess.push_back(p + cv::Point2f(6.0f + 0.7f, 2.0f - 0.5f));
  }
};
const MicroData& micro() {
  static const MicroData d;
  return d;
}

// Args: window, max level, derivatives.
void BM_BuildOpticalFlowPyramid(benchmark::State& state) {
  cv::setNumThreads(0);
  const MicroData& d = micro();
  const int win = static_cast<int>(state.range(0));
  std::vector<cv::Mat> p;
  for (auto _ : state) {
    cv::buildOpticalFlowPyramid(d.a, p, cv::Size(win, win), static_cast<int>(state.range(1)), state.range(2) != 0);
    benchmark::DoNotOptimize(p.data());
  }
}
BENCHMARK(BM_BuildOpticalFlowPyramid)
    ->ArgNames({"win", "levels", "deriv"})
    ->Args({21, 3, 1})
    ->Args({21, 3, 0})
    ->Args({21, 0, 1})
    ->Args({21, 0, 0})
    ->Unit(benchmark::kMillisecond);

// Args: window, max level, iterations, error output; one forward pass over ~200 points.
void BM_CalcOpticalFlowPyrLK(benchmark::State& state) {
  cv::setNumThreads(0);
  const MicroData& d = micro();
  const int win = static_cast<int>(state.range(0)), levels = static_cast<int>(state.range(1));
  std::vector<cv::Mat> pa, pb;
  cv::buildOpticalFlowPyramid(d.a, pa, cv::Size(win, win), levels, true);
  cv::buildOpticalFlowPyramid(d.b, pb, cv::Size(win, win), levels, true);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, static_cast<int>(state.range(2)),
                                  0.01);
  std::vector<uchar> status;
  std::vector<float> error;
  for (auto _ : state) {
    std::vector<cv::Point2f> cur = d.guess;
    if (state.range(3) != 0)
      cv::calcOpticalFlowPyrLK(pa, pb, d.pts, cur, status, error, cv::Size(win, win), levels, criteria,
                               cv::OPTFLOW_USE_INITIAL_FLOW);
    else
      cv::calcOpticalFlowPyrLK(pa, pb, d.pts, cur, status, cv::noArray(), cv::Size(win, win), levels, criteria,
                               cv::OPTFLOW_USE_INITIAL_FLOW);
    benchmark::DoNotOptimize(cur.data());
  }
  state.counters["points"] = static_cast<double>(d.pts.size());
}
BENCHMARK(BM_CalcOpticalFlowPyrLK)
    ->ArgNames({"win", "levels", "iter", "err"})
    ->Args({21, 3, 30, 1})
    ->Args({21, 3, 30, 0})
    ->Args({21, 3, 10, 0})
    ->Args({21, 2, 30, 0})
    ->Args({21, 1, 30, 0})
    ->Args({17, 3, 30, 0})
    ->Args({15, 3, 30, 0})
    ->Args({25, 3, 30, 0})
    ->Unit(benchmark::kMillisecond);

// The detector on a whole image (first keyframe) and with 60 % of the features already there.
void BM_Detect(benchmark::State& state) {
  cv::setNumThreads(0);
  const MicroData& d = micro();
  const FeatureDetector detector(DetectorConfig{});
  const std::vector<cv::Point2f> existing(d.pts.begin(),
                                          d.pts.begin() + static_cast<long>(d.pts.size() * state.range(0) / 100));
  for (auto _ : state) {
    const std::vector<cv::Point2f> c = detector.detect(d.a, existing);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(BM_Detect)->ArgName("existing_pct")->Arg(0)->Arg(60)->Unit(benchmark::kMillisecond);

void BM_GoodFeaturesToTrackCell(benchmark::State& state) {
  cv::setNumThreads(0);
  const cv::Mat cell = micro().a(cv::Rect(0, 0, 213, 204));
  std::vector<cv::Point2f> c;
  for (auto _ : state) {
    cv::goodFeaturesToTrack(cell, c, 7, 0.01, 62);
    benchmark::DoNotOptimize(c.data());
  }
}
BENCHMARK(BM_GoodFeaturesToTrackCell)->Unit(benchmark::kMicrosecond);

void BM_CornerSubPix(benchmark::State& state) {
  cv::setNumThreads(0);
  const MicroData& d = micro();
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.01);
  for (auto _ : state) {
    std::vector<cv::Point2f> c = d.pts;
    cv::cornerSubPix(d.a, c, cv::Size(2, 2), cv::Size(-1, -1), criteria);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["points"] = static_cast<double>(d.pts.size());
}
BENCHMARK(BM_CornerSubPix)->Unit(benchmark::kMicrosecond);

void BM_FindFundamentalMat(benchmark::State& state) {
  cv::setNumThreads(0);
  const MicroData& d = micro();
  std::vector<cv::Point2f> b;
  for (const cv::Point2f& p : d.pts) b.push_back(p + cv::Point2f(6.0f, 2.0f));
  std::vector<uchar> mask;
  for (auto _ : state) {
    const cv::Mat F = cv::findFundamentalMat(d.pts, b, cv::FM_RANSAC, 1.5, 0.99, mask);
    benchmark::DoNotOptimize(F.data);
  }
}
BENCHMARK(BM_FindFundamentalMat)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  // Record what "one core" means in this run: OpenCV's parallel back-end and its thread count once switched off.
  cv::setNumThreads(0);
  const std::string info = cv::getBuildInformation();
  const size_t at = info.find("Parallel framework:");
  benchmark::AddCustomContext("opencv_parallel_framework",
                              at == std::string::npos ? "?" : info.substr(at + 19, info.find('\n', at) - at - 19));
  benchmark::AddCustomContext("opencv_threads_after_setNumThreads_0", std::to_string(cv::getNumThreads()));
  benchmark::AddCustomContext("opencv_version", CV_VERSION);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
