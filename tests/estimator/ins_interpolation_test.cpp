// Gap bridging (total conserved, never duplicated), rate -> increment conversion, and the ImuBuffer contract.
#include "gvins/estimator/imu_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/ins_mechanization.h"
#include "ins_test_trajectory.h"

namespace gvins {
namespace {

constexpr TimeNs kDtNs = 5'000'000;
constexpr double kDt = 0.005;
const LocalFrame kFrame(Geodetic{30.0 * kDegToRad, 114.0 * kDegToRad, 25.0});

std::vector<ImuSample> movingSamples(int n) {
  auto truth = [](double t) { return test::movingTruth(t); };
  std::vector<ImuSample> out;
  for (int k = 1; k <= n; ++k) out.push_back(test::exactSample(kFrame, truth, (k - 1) * kDtNs, k * kDtNs));
  return out;
}

// Sample k+1 .. k+m-1 removed; sample k+m then carries the increments of the whole gap (an integrating sensor whose
// messages were dropped, or a rate sensor converted over the gap).
std::vector<ImuSample> withCoveredGap(const std::vector<ImuSample>& in, size_t k, size_t m) {
  std::vector<ImuSample> out(in.begin(), in.begin() + k + 1);
  ImuSample merged = in[k + m];
  merged.dtheta.setZero();
  merged.dvel.setZero();
  for (size_t i = k + 1; i <= k + m; ++i) {
    merged.dtheta += in[i].dtheta;
    merged.dvel += in[i].dvel;
  }
  merged.dt = nsToSeconds(in[k + m].t - in[k].t);
  out.push_back(merged);
  out.insert(out.end(), in.begin() + k + m + 1, in.end());
  return out;
}

TEST(ImuGap, CoveredGapConservesTotalAndNeverDuplicates) {
  const std::vector<ImuSample> truth = movingSamples(400);
  const std::vector<ImuSample> data = withCoveredGap(truth, 100, 10);  // 50 ms gap at 0.505 s
  ImuBuffer buffer(kDt);
  for (const ImuSample& s : data) buffer.push(s);
  ASSERT_EQ(buffer.gaps().size(), 1u);
  const ImuGap& gap = buffer.gaps()[0];
  EXPECT_EQ(gap.t_begin, truth[100].t);
  EXPECT_EQ(gap.t_end, truth[110].t);
  EXPECT_EQ(gap.bridged_samples, 10);
  EXPECT_FALSE(gap.increments_lost);
  ASSERT_EQ(buffer.size(), truth.size());
  const ImuSample& merged = data[101];
  Eigen::Vector3d sum_th = Eigen::Vector3d::Zero(), sum_v = Eigen::Vector3d::Zero();
  double max_err_th = 0.0, max_err_v = 0.0;
  for (size_t i = 101; i <= 110; ++i) {
    const ImuSample& b = buffer.samples()[i];
    EXPECT_EQ(b.t, truth[i].t);  // nominal spacing, last ends at the gap end
    EXPECT_NEAR(b.dt, kDt, 1e-12);
    if (i > 101) {
      EXPECT_NE(b.dtheta, buffer.samples()[i - 1].dtheta);  // no copies
    }
    sum_th += b.dtheta;
    sum_v += b.dvel;
    max_err_th = std::max(max_err_th, (b.dtheta - truth[i].dtheta).norm());
    max_err_v = std::max(max_err_v, (b.dvel - truth[i].dvel).norm());
  }
  // Conserved to rounding (each split is bit-exact; only this re-summation rounds).
  EXPECT_LT((sum_th - merged.dtheta).norm(), 4e-16 * merged.dtheta.norm() + 1e-19);
  EXPECT_LT((sum_v - merged.dvel).norm(), 4e-16 * merged.dvel.norm());
  // The rate line reproduces the lost shape well for smooth motion (rates change ~1 % over the gap).
  std::printf("covered gap: max increment error %.3e rad, %.3e m/s (increments ~%.1e rad, %.1e m/s)\n", max_err_th,
              max_err_v, truth[105].dtheta.norm(), truth[105].dvel.norm());
  EXPECT_LT(max_err_th, 2e-3 * truth[105].dtheta.norm());
  EXPECT_LT(max_err_v, 2e-3 * truth[105].dvel.norm());
}

TEST(ImuGap, LostIncrementsAreInterpolatedFromBothNeighbours) {
  const std::vector<ImuSample> truth = movingSamples(400);
  std::vector<ImuSample> data(truth.begin(), truth.begin() + 101);
  data.insert(data.end(), truth.begin() + 110, truth.end());  // samples 101..109 lost, 110 keeps its own 5 ms
  ImuBuffer buffer(kDt);
  for (const ImuSample& s : data) buffer.push(s);
  ASSERT_EQ(buffer.gaps().size(), 1u);
  EXPECT_TRUE(buffer.gaps()[0].increments_lost);
  EXPECT_EQ(buffer.gaps()[0].bridged_samples, 10);
  ASSERT_EQ(buffer.size(), truth.size());
  for (size_t i = 101; i <= 110; ++i) {
    EXPECT_EQ(buffer.samples()[i].t, truth[i].t);
    EXPECT_LT((buffer.samples()[i].dtheta - truth[i].dtheta).norm(), 2e-3 * truth[i].dtheta.norm());
    EXPECT_LT((buffer.samples()[i].dvel - truth[i].dvel).norm(), 2e-3 * truth[i].dvel.norm());
  }
  EXPECT_EQ(buffer.samples()[110].dtheta, truth[110].dtheta);  // the real sample is kept as it is
}

TEST(ImuGap, MechanizationAcrossBridgedGapStaysNearTruth) {
  const std::vector<ImuSample> truth = movingSamples(2000);
  const std::vector<ImuSample> data = withCoveredGap(truth, 1000, 20);  // 100 ms gap at 5 s
  ImuBuffer buffer(kDt);
  for (const ImuSample& s : data) buffer.push(s);
  const InsMechanization ins(kFrame);
  NavState s = test::truthState([](double t) { return test::movingTruth(t); }, 0);
  ImuSample prev;
  prev.dt = 0.0;
  for (const ImuSample& cur : buffer.samples()) {
    s = ins.propagate(s, prev, cur, ImuBias{});
    prev = cur;
  }
  const NavState ref = test::truthState([](double t) { return test::movingTruth(t); }, truth.back().t);
  const double dp = (s.p_w_b - ref.p_w_b).norm();
  std::printf("10 s with a bridged 100-ms gap: position error %.3e m\n", dp);
  EXPECT_LT(dp, 1e-4);
}

TEST(ImuGap, DetectionThresholdIsOneAndAHalfNominal) {
  EXPECT_FALSE(isImuGap(0, 7'500'000, kDt));
  EXPECT_TRUE(isImuGap(0, 7'500'001, kDt));
  // Jitter below the threshold: no gap, dt follows the timestamps so intervals tile time.
  ImuBuffer buffer(kDt);
  ImuSample s;
  s.t = kDtNs;
  s.dt = kDt;
  buffer.push(s);
  s.t = 2 * kDtNs + 2'000'000;
  buffer.push(s);
  EXPECT_TRUE(buffer.gaps().empty());
  EXPECT_DOUBLE_EQ(buffer.samples().back().dt, 0.007);
}

TEST(ImuBuffer, RejectsBadInput) {
  EXPECT_THROW(ImuBuffer(0.0), InputError);
  ImuBuffer buffer(kDt);
  ImuSample s;
  s.t = kDtNs;
  s.dt = 0.0;
  EXPECT_THROW(buffer.push(s), InputError);
  s.dt = kDt;
  buffer.push(s);
  EXPECT_THROW(buffer.push(s), InputError);  // duplicate timestamp
  s.t -= 1;
  EXPECT_THROW(buffer.push(s), InputError);  // going back
}

TEST(ImuBuffer, ExtractCoverageAndDiscard) {
  const std::vector<ImuSample> truth = movingSamples(100);
  ImuBuffer buffer(kDt);
  for (const ImuSample& s : truth) buffer.push(s);
  EXPECT_EQ(buffer.startTime(), 0);
  EXPECT_EQ(buffer.endTime(), 100 * kDtNs);
  EXPECT_FALSE(buffer.extract(-1, kDtNs).has_value());
  EXPECT_FALSE(buffer.extract(0, 100 * kDtNs + 1).has_value());
  EXPECT_FALSE(buffer.extract(kDtNs, kDtNs).has_value());
  // At sample boundaries: no split, previous is the stored sample.
  const std::optional<ImuInterval> a = buffer.extract(10 * kDtNs, 20 * kDtNs);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->samples.size(), 10u);
  EXPECT_EQ(a->previous.dtheta, truth[9].dtheta);
  EXPECT_EQ(a->samples.front().dtheta, truth[10].dtheta);
  // Both ends inside one sample.
  const std::optional<ImuInterval> b = buffer.extract(10 * kDtNs + 1'000'000, 10 * kDtNs + 3'000'000);
  ASSERT_TRUE(b.has_value());
  ASSERT_EQ(b->samples.size(), 1u);
  EXPECT_EQ(b->samples[0].t, 10 * kDtNs + 3'000'000);
  EXPECT_NEAR(b->samples[0].dt, 0.002, 1e-15);
  EXPECT_EQ(b->previous.t, 10 * kDtNs + 1'000'000);
  // From the very start: no previous sample.
  const std::optional<ImuInterval> c = buffer.extract(0, 2'500'000);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->previous.dt, 0.0);
  // Consecutive extractions tile a split sample exactly.
  const TimeNs node = 30 * kDtNs + 1'234'567;
  const ImuInterval left = *buffer.extract(20 * kDtNs, node);
  const ImuInterval right = *buffer.extract(node, 40 * kDtNs);
  EXPECT_EQ(left.samples.back().dtheta + right.samples.front().dtheta, truth[30].dtheta);
  EXPECT_EQ(right.previous.dtheta, left.samples.back().dtheta);
  buffer.discardBefore(node);
  EXPECT_EQ(buffer.samples().front().t, 30 * kDtNs);  // the sample ending before the node is kept as previous
  EXPECT_TRUE(buffer.extract(node, 40 * kDtNs).has_value());
}

// Rates varying linearly in time: trapezoid increments are exact, backward rectangle is off by ½ slope dt².
TEST(RateToIncrement, TrapezoidExactOnLinearRatesRectangleNot) {
  const Eigen::Vector3d w0(0.1, -0.2, 0.3), w1(0.5, 0.4, -0.6), f0(0.2, -0.1, -9.8), f1(1.0, 2.0, -0.5);
  std::vector<ImuRateSample> rates;
  for (int k = 0; k <= 50; ++k) {
    ImuRateSample r;
    r.t = k * kDtNs;
    const double t = nsToSeconds(r.t);
    r.gyro = w0 + w1 * t;
    r.accel = f0 + f1 * t;
    rates.push_back(r);
  }
  const std::vector<ImuSample> trap = ratesToIncrements(rates, RateIntegration::kTrapezoid);
  const std::vector<ImuSample> rect = ratesToIncrements(rates, RateIntegration::kBackwardRectangle);
  ASSERT_EQ(trap.size(), 50u);  // the first reading starts the first interval
  ASSERT_EQ(rect.size(), 50u);
  for (size_t k = 0; k < trap.size(); ++k) {
    const double a = nsToSeconds(rates[k].t), b = nsToSeconds(rates[k + 1].t);
    const Eigen::Vector3d th = w0 * (b - a) + 0.5 * w1 * (b * b - a * a);
    const Eigen::Vector3d dv = f0 * (b - a) + 0.5 * f1 * (b * b - a * a);
    EXPECT_EQ(trap[k].t, rates[k + 1].t);
    EXPECT_NEAR(trap[k].dt, kDt, 1e-15);
    EXPECT_LT((trap[k].dtheta - th).norm(), 1e-15);
    EXPECT_LT((trap[k].dvel - dv).norm(), 1e-14);
    EXPECT_LT((rect[k].dtheta - th - 0.5 * w1 * kDt * kDt).norm(), 1e-15);
    EXPECT_GT((rect[k].dtheta - th).norm(), 1e-6);
  }
  RateToIncrementConverter conv;
  EXPECT_FALSE(conv.add(rates[3]).has_value());
  EXPECT_THROW(conv.add(rates[3]), InputError);
}

// A rate gap converted by trapezoid and then bridged: the bridged samples sum to the trapezoid over the gap.
TEST(RateToIncrement, GapIsPassedOnAsOneSampleAndBridgedWithoutDuplication) {
  std::vector<ImuRateSample> rates;
  for (int k = 0; k <= 40; ++k) {
    if (k > 10 && k < 20) continue;  // 50 ms without readings
    ImuRateSample r;
    r.t = k * kDtNs;
    r.gyro = Eigen::Vector3d(0.1, 0.2, 0.3) * (1.0 + nsToSeconds(r.t));
    r.accel = Eigen::Vector3d(0.0, 0.0, -9.8);
    rates.push_back(r);
  }
  const std::vector<ImuSample> inc = ratesToIncrements(rates);
  ImuBuffer buffer(kDt);
  for (const ImuSample& s : inc) buffer.push(s);
  ASSERT_EQ(buffer.gaps().size(), 1u);
  EXPECT_EQ(buffer.size(), 40u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const ImuSample& s : buffer.samples()) sum += s.dtheta;
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const ImuSample& s : inc) ref += s.dtheta;
  EXPECT_LT((sum - ref).norm(), 1e-16);
  // For a linear rate the bridged samples are the exact integrals.
  for (const ImuSample& s : buffer.samples()) {
    const double a = nsToSeconds(s.t) - s.dt, b = nsToSeconds(s.t);
    const Eigen::Vector3d exact = Eigen::Vector3d(0.1, 0.2, 0.3) * ((b - a) + 0.5 * (b * b - a * a));
    EXPECT_LT((s.dtheta - exact).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace gvins
