// Affine refinement speed (drift-free tracks): ms per frame for 200 features at 1280x1024 on one core,
// i.e. one AffineRefiner::refine() per feature from an initial translation off by ~0.3 px (what frame-to-frame LK
// leaves), and the one-off template cost per new feature.
//
// Run: build/release/tests/gvins_bench_refiner

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/estimator/frontend/affine_refiner.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "../estimator/frontend_test_images.h"

namespace {

using namespace gvins;

struct Setup {
  cv::Mat ref, cur;
  std::vector<Eigen::Vector2d> points;
  std::vector<AffineWarp> initial;
  std::vector<std::shared_ptr<const AffineTemplate>> templates;
};

Setup makeSetup(const RefineConfig& rc) {
  Setup s;
  const int width = 1280, height = 1024;
  s.ref = test::randomTexture(width, height, 3);
  const double a = 0.01, sc = 1.02;
  const cv::Matx23d M(sc * std::cos(a), -sc * std::sin(a), 5.0, sc * std::sin(a), sc * std::cos(a), -3.0);
  cv::warpAffine(s.ref, s.cur, cv::Mat(M), s.ref.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  DetectorConfig dc;
  dc.max_features = 200;
  const AffineRefiner refiner(rc);
  std::mt19937 rng(1);
  std::normal_distribution<double> off(0.0, 0.3);
  for (const cv::Point2f& p : FeatureDetector(dc).detect(s.ref, {})) {
    const Eigen::Vector2d x(p.x, p.y);
    auto t = refiner.makeTemplate(s.ref, x);
    if (!t) continue;
    AffineWarp w;
    w.t = Eigen::Vector2d(M(0, 0) * x.x() + M(0, 1) * x.y() + M(0, 2) + off(rng),
                          M(1, 0) * x.x() + M(1, 1) * x.y() + M(1, 2) + off(rng));
    s.points.push_back(x);
    s.initial.push_back(w);
    s.templates.push_back(std::move(t));
  }
  return s;
}

void BM_RefineFrame(benchmark::State& state) {
  RefineConfig rc;
  rc.window_px = static_cast<int>(state.range(0));
  const Setup s = makeSetup(rc);
  const AffineRefiner refiner(rc);
  int ok = 0, iterations = 0;
  for (auto _ : state) {
    ok = 0;
    iterations = 0;
    for (size_t i = 0; i < s.templates.size(); ++i) {
      const RefineResult r = refiner.refine(*s.templates[i], s.cur, s.initial[i]);
      ok += r.status == RefineStatus::kOk;
      iterations += r.iterations;
      benchmark::DoNotOptimize(r.warp.t);
    }
  }
  state.counters["features"] = static_cast<double>(s.templates.size());
  state.counters["ok"] = ok;
  state.counters["iterations_mean"] = static_cast<double>(iterations) / std::max<size_t>(1, s.templates.size());
}
BENCHMARK(BM_RefineFrame)->Arg(11)->Arg(15)->Arg(21)->Unit(benchmark::kMillisecond);

void BM_MakeTemplates(benchmark::State& state) {
  RefineConfig rc;
  rc.window_px = static_cast<int>(state.range(0));
  const Setup s = makeSetup(rc);
  const AffineRefiner refiner(rc);
  for (auto _ : state)
    for (const Eigen::Vector2d& x : s.points) benchmark::DoNotOptimize(refiner.makeTemplate(s.ref, x));
  state.counters["features"] = static_cast<double>(s.points.size());
}
BENCHMARK(BM_MakeTemplates)->Arg(15)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
