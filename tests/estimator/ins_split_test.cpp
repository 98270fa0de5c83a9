// IMU split invariance: splitting samples (at node times) and mechanizing the parts gives the whole's result, and
// the parts add back to the original increments bit-exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gvins/common/rotation.h"
#include "gvins/estimator/imu_interpolation.h"
#include "gvins/estimator/ins_mechanization.h"
#include "ins_test_trajectory.h"

namespace gvins {
namespace {

constexpr TimeNs kDtNs = 5'000'000;  // 200 Hz

const LocalFrame kFrame(Geodetic{30.0 * kDegToRad, 114.0 * kDegToRad, 25.0});

std::vector<ImuSample> movingSamples(int n) {
  auto truth = [](double t) { return test::movingTruth(t); };
  std::vector<ImuSample> out;
  for (int k = 0; k <= n; ++k) out.push_back(test::exactSample(kFrame, truth, (k - 1) * kDtNs, k * kDtNs));
  return out;  // out[0] is the sample before t = 0 (only the "previous" of out[1])
}

NavState mechanize(const InsMechanization& ins, NavState s, ImuSample prev, const std::vector<ImuSample>& samples,
                   const ImuBias& b) {
  for (const ImuSample& cur : samples) {
    s = ins.propagate(s, prev, cur, b);
    prev = cur;
  }
  return s;
}

TEST(ImuSplit, PartsAddBackBitExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<TimeNs> offset(1, kDtNs - 1);
  const std::vector<ImuSample> samples = movingSamples(400);
  for (size_t k = 1; k < samples.size(); ++k) {
    const ImuSample& s = samples[k];
    const TimeNs t_split = imuSampleStart(s) + offset(rng);
    const ImuSplit sp = splitImuSample(s, t_split);
    EXPECT_EQ(sp.first.t, t_split);
    EXPECT_EQ(sp.second.t, s.t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(sp.first.dtheta(i) + sp.second.dtheta(i), s.dtheta(i));
      EXPECT_EQ(sp.second.dtheta(i), s.dtheta(i) - sp.first.dtheta(i));
      EXPECT_EQ(sp.first.dvel(i) + sp.second.dvel(i), s.dvel(i));
      EXPECT_EQ(sp.second.dvel(i), s.dvel(i) - sp.first.dvel(i));
    }
    EXPECT_EQ(sp.first.dt + sp.second.dt, s.dt);
    EXPECT_EQ(imuSampleStart(sp.second), t_split);
    // The split is the constant-rate one: both parts carry the mean rate of the whole.
    EXPECT_NEAR((sp.first.dtheta / sp.first.dt - s.dtheta / s.dt).norm(), 0.0, 1e-12);
  }
}

TEST(ImuSplit, SplitExactHandlesSignsAndZero) {
  Eigen::Vector3d a, b;
  splitExact(Eigen::Vector3d(-0.3, 0.0, 1e-300), Eigen::Vector3d(-0.1, 0.0, 3e-301), &a, &b);
  EXPECT_EQ(a.x() + b.x(), -0.3);
  EXPECT_EQ(a.y(), 0.0);
  EXPECT_EQ(b.y(), 0.0);
  EXPECT_EQ(a.z() + b.z(), 1e-300);
}

// Every sample split once at a random time: the mechanized result moves by far less than the 60-s algorithm error
// (2e-6 m) scaled to 10 s. Measured: see the printed figures.
TEST(ImuSplit, MechanizationInvariantUnderSplitting) {
  const InsMechanization ins(kFrame);
  const ImuBias bias{Eigen::Vector3d(1e-4, -2e-4, 3e-5), Eigen::Vector3d(0.01, -0.02, 0.03)};
  std::vector<ImuSample> samples = movingSamples(2000);  // 10 s
  // Make the data a biased sensor's output, so the split also has to commute with the compensation.
  for (ImuSample& s : samples) {
    s.dtheta += bias.gyro * s.dt;
    s.dvel += bias.accel * s.dt;
  }
  const NavState start = test::truthState([](double t) { return test::movingTruth(t); }, 0);
  const std::vector<ImuSample> whole(samples.begin() + 1, samples.end());
  const NavState ref = mechanize(ins, start, samples[0], whole, bias);

  std::mt19937_64 rng(11);
  std::uniform_int_distribution<TimeNs> offset(1, kDtNs - 1);
  std::vector<ImuSample> split, split_lin;
  for (size_t k = 1; k < samples.size(); ++k) {
    const ImuSample& s = samples[k];
    const TimeNs t_split = imuSampleStart(s) + offset(rng);
    const ImuSplit sp = splitImuSample(s, t_split);
    split.push_back(sp.first);
    split.push_back(sp.second);
    const ImuSplit sl = splitImuSample(s, t_split, samples[k - 1]);
    split_lin.push_back(sl.first);
    split_lin.push_back(sl.second);
  }
  const NavState out_lin = mechanize(ins, start, samples[0], split_lin, bias);
  const NavState out = mechanize(ins, start, samples[0], split, bias);
  EXPECT_EQ(out.t, ref.t);
  EXPECT_EQ(out_lin.t, ref.t);
  const double dp = (out.p_w_b - ref.p_w_b).norm(), dv = (out.v_w_b - ref.v_w_b).norm();
  const double dq = rotationAngleBetween(out.q_w_b, ref.q_w_b);
  const double dp_lin = (out_lin.p_w_b - ref.p_w_b).norm(), dv_lin = (out_lin.v_w_b - ref.v_w_b).norm();
  const double dq_lin = rotationAngleBetween(out_lin.q_w_b, ref.q_w_b);
  std::printf("split every sample, 10 s: constant-rate split dp %.3e m, dv %.3e m/s, dq %.3e rad; "
              "linear-rate split dp %.3e m, dv %.3e m/s, dq %.3e rad\n", dp, dv, dq, dp_lin, dv_lin, dq_lin);
  // Linear-rate split (what ImuBuffer uses), measured 2.6e-7 m, 2.1e-9 m/s, 1.9e-11 rad: at the level of the
  // trapezoid position error of the whole; the two-sample corrections see a consistent rate model.
  EXPECT_LT(dp_lin, 1e-6);
  EXPECT_LT(dv_lin, 2e-8);
  EXPECT_LT(dq_lin, 2e-10);
  // Constant-rate split (IC-GVINS'), measured 1.8e-5 m, 2.9e-6 m/s, 2.6e-8 rad: each part's mean rate is the whole
  // sample's, attributed to the part's own midpoint, which biases the next coning/sculling slope estimate.
  EXPECT_LT(dp, 1e-4);
  EXPECT_LT(dq, 1e-7);
  EXPECT_GT(dq, 100.0 * dq_lin);
}

TEST(ImuSplit, LinearRatePartsAddBackBitExactly) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<TimeNs> offset(1, kDtNs - 1);
  const std::vector<ImuSample> samples = movingSamples(400);
  ImuSample zero_crossing = samples[5];
  zero_crossing.dtheta.x() = 1e-12;  // nearly zero whole with a large slope: the clamp keeps the split exact
  for (size_t k = 1; k < samples.size(); ++k) {
    const ImuSample& s = (k == 6) ? zero_crossing : samples[k];
    const ImuSplit sp = splitImuSample(s, imuSampleStart(s) + offset(rng), samples[k - 1]);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(sp.first.dtheta(i) + sp.second.dtheta(i), s.dtheta(i));
      EXPECT_EQ(sp.second.dtheta(i), s.dtheta(i) - sp.first.dtheta(i));
      EXPECT_EQ(sp.first.dvel(i) + sp.second.dvel(i), s.dvel(i));
      EXPECT_EQ(sp.second.dvel(i), s.dvel(i) - sp.first.dvel(i));
    }
  }
  // On a linear rate the linear-rate split is exact: rate 1 + 10 t (rad/s) per axis, samples of 5 ms.
  auto lin = [](double a, double b) { return (b - a) + 5.0 * (b * b - a * a); };
  ImuSample prev, cur;
  prev.t = kDtNs;
  prev.dt = 0.005;
  prev.dtheta.setConstant(lin(0.0, 0.005));
  cur.t = 2 * kDtNs;
  cur.dt = 0.005;
  cur.dtheta.setConstant(lin(0.005, 0.010));
  const ImuSplit sp = splitImuSample(cur, 7'000'000, prev);
  EXPECT_NEAR(sp.first.dtheta.x(), lin(0.005, 0.007), 1e-17);
}

// Time nodes at random times: mechanizing the intervals the buffer extracts (with their `previous` sample) chains
// to the same result as mechanizing the whole stream.
TEST(ImuSplit, BufferExtractionAtNodesMatchesWhole) {
  const InsMechanization ins(kFrame);
  const std::vector<ImuSample> samples = movingSamples(2000);
  ImuBuffer buffer(0.005);
  for (const ImuSample& s : samples) buffer.push(s);
  EXPECT_TRUE(buffer.gaps().empty());
  const NavState start = test::truthState([](double t) { return test::movingTruth(t); }, 0);
  const std::vector<ImuSample> whole(samples.begin() + 1, samples.end());
  const NavState ref = mechanize(ins, start, samples[0], whole, ImuBias{});

  std::mt19937_64 rng(5);
  std::uniform_int_distribution<TimeNs> step(20'000'000, 400'000'000);  // nodes 0.02 .. 0.4 s apart
  NavState s = start;
  TimeNs t0 = 0;
  const TimeNs t_end = samples.back().t;
  int nodes = 0;
  while (t0 < t_end) {
    const TimeNs t1 = std::min(t_end, t0 + step(rng));
    const std::optional<ImuInterval> iv = buffer.extract(t0, t1);
    ASSERT_TRUE(iv.has_value());
    ASSERT_EQ(iv->previous.t, t0);
    ASSERT_EQ(iv->samples.front().t - secondsToNs(iv->samples.front().dt), t0);
    ASSERT_EQ(iv->samples.back().t, t1);
    const NavState via_interval = ins.propagate(s, *iv, ImuCompensation{});
    s = mechanize(ins, s, iv->previous, iv->samples, ImuBias{});
    ASSERT_EQ(via_interval.p_w_b, s.p_w_b);
    t0 = t1;
    ++nodes;
  }
  const double dp = (s.p_w_b - ref.p_w_b).norm();
  const double dq = rotationAngleBetween(s.q_w_b, ref.q_w_b);
  std::printf("%d nodes over 10 s: dp %.3e m, dq %.3e rad\n", nodes, dp, dq);
  // Measured 6.7e-9 m and 5.7e-13 rad for 53 nodes.
  EXPECT_LT(dp, 5e-8);
  EXPECT_LT(dq, 5e-12);
  EXPECT_EQ(s.t, ref.t);
}

TEST(ImuSplit, StaticSplitIsExact) {
  // Constant rates: the algorithm is exact, so splitting changes nothing beyond rounding.
  const InsMechanization ins(kFrame);
  const Eigen::Matrix3d R = rotationFromEuler(Eigen::Vector3d(0.1, -0.2, 2.0));
  ImuSample s;
  s.dt = 0.005;
  s.dtheta = R.transpose() * kFrame.earthRateW() * s.dt;
  s.dvel = -R.transpose() * kFrame.gravityW(Eigen::Vector3d::Zero()) * s.dt;
  NavState a, b;
  a.q_w_b = b.q_w_b = Eigen::Quaterniond(R);
  ImuSample prev_a = s, prev_b = s;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<TimeNs> offset(1, kDtNs - 1);
  for (int k = 1; k <= 2000; ++k) {
    ImuSample cur = s;
    cur.t = k * kDtNs;
    a = ins.propagate(a, prev_a, cur, ImuBias{});
    prev_a = cur;
    const ImuSplit sp = splitImuSample(cur, cur.t - kDtNs + offset(rng));
    b = ins.propagate(b, prev_b, sp.first, ImuBias{});
    b = ins.propagate(b, sp.first, sp.second, ImuBias{});
    prev_b = sp.second;
  }
  EXPECT_LT((a.p_w_b - b.p_w_b).norm(), 1e-12);
  EXPECT_LT(rotationAngleBetween(a.q_w_b, b.q_w_b), 1e-13);
}

}  // namespace
}  // namespace gvins
