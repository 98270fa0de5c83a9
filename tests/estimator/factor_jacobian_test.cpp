// Analytic Jacobians of the factors vs central differences through the manifold Plus, at non-trivial states
// (rotation far from identity, biases and lever arms non-zero, states off the measurement). Step 1e-6 in the
// tangent, tolerance 1e-6 relative to the Jacobian's largest entry (plus 1e-7 absolute).
#include <memory>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <ceres/cost_function.h>

#include "exact_imu.h"
#include "jacobian_test_run.h"
#include "jacobian_check.h"
#include "gvins/common/earth.h"
#include "gvins/estimator/factors.h"
#include "gvins/estimator/pose_manifold.h"

namespace gvins {
namespace {

using test::checkJacobians;

std::vector<double> poseBlock(const NavState& s) {
  return {s.p_w_b.x(), s.p_w_b.y(), s.p_w_b.z(), s.q_w_b.x(), s.q_w_b.y(), s.q_w_b.z(), s.q_w_b.w()};
}
std::vector<double> sbBlock(const NavState& s, const ImuBias& b) {
  return {s.v_w_b.x(), s.v_w_b.y(), s.v_w_b.z(), b.gyro.x(), b.gyro.y(), b.gyro.z(),
          b.accel.x(), b.accel.y(), b.accel.z()};
}

/// Parameters: with the odometer, with the gyro error matrix K.
class PreintegrationFactorJacobians : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(PreintegrationFactorJacobians, MatchCentralDifferences) {
  const auto [odometer, gyro_errors] = GetParam();
  const test::JacobianTestRun t = test::jacobianTestRun();
  const test::ExactRun& run = t.run;
  PreintegrationParams params = t.params;
  params.use_odometer = odometer;
  params.gyro_errors = gyro_errors;
  const GyroErrors& k_lin = t.gyro_errors;
  const ImuBias& b_lin = t.bias;
  auto pre = std::make_shared<Preintegration>(params, run.states[0], b_lin, 0.01, nullptr, k_lin);
  for (int k = 0; k < 200; ++k) pre->integrate(run.samples[k], run.odo_speeds[k]);
  const PreintegrationFactor factor(pre);

  // States off the truth and biases off the linearization point.
  Eigen::Matrix<double, 9, 1> di, dj;
  di << 0.1, -0.2, 0.05, 0.02, -0.01, 0.03, 0.01, -0.02, 0.015;
  dj << -0.05, 0.1, 0.2, -0.03, 0.02, 0.01, -0.01, 0.02, 0.03;
  const NavState si = run.states[0].boxplus(di);
  const NavState sj = run.states[200].boxplus(dj);
  ImuBias bi = b_lin, bj = b_lin;
  bi.gyro += Eigen::Vector3d(3e-4, -2e-4, 1e-4);
  bi.accel += Eigen::Vector3d(0.01, -0.02, 0.005);
  bj.gyro += Eigen::Vector3d(-1e-4, 2e-4, 1e-4);
  bj.accel += Eigen::Vector3d(-0.01, 0.03, 0.01);
  std::vector<std::vector<double>> blocks = {poseBlock(si), sbBlock(si, bi), poseBlock(sj), sbBlock(sj, bj)};
  if (odometer) blocks.push_back({0.015});
  if (gyro_errors) blocks.push_back({-2e-4, 1e-4, 3e-4, 4e-4, 1e-4, -2e-4, 3e-4, -1e-4, 2e-4});  // off k_lin
  checkJacobians(factor, blocks);
}

INSTANTIATE_TEST_SUITE_P(OdometerAndGyroErrors, PreintegrationFactorJacobians,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()));

TEST(FactorJacobians, GnssAndPriorsMatchCentralDifferences) {
  const NavState s = [] {
    NavState n;
    n.p_w_b = Eigen::Vector3d(100.0, -20.0, 3.0);
    n.q_w_b = quaternionFromEuler(Eigen::Vector3d(0.1, -0.2, 2.5));
    return n;
  }();
  std::unique_ptr<ceres::CostFunction> gnss(makeGnssFactor(Eigen::Vector3d(100.3, -20.1, 2.0),
                                                            Eigen::Vector3d(0.01, 0.015, 0.03),
                                                            Eigen::Vector3d(-0.37, 0.008, 0.353)));
  checkJacobians(*gnss, {poseBlock(s)});
  std::unique_ptr<ceres::CostFunction> prior(
      makePosePriorFactor(Eigen::Vector3d(99.0, -21.0, 3.5), quaternionFromEuler(Eigen::Vector3d(0.12, -0.25, 2.4)),
                          Eigen::Vector3d(0.1, 0.1, 0.2), Eigen::Vector3d(0.01, 0.01, 0.03)));
  checkJacobians(*prior, {poseBlock(s)});
  // ZUPT and zero-rotation (static nodes): near rest, as they are used, and away from it.
  std::unique_ptr<ceres::CostFunction> zupt(makeZeroVelocityFactor(0.02));
  checkJacobians(*zupt, {{0.01, -0.02, 0.005, 1e-4, -2e-4, 3e-5, 0.01, -0.02, 0.03}});
  std::unique_ptr<ceres::CostFunction> zrot(makeZeroRotationFactor(1e-4));
  NavState s2 = s;
  s2.q_w_b = s.q_w_b * Eigen::Quaterniond(so3Exp(Eigen::Vector3d(2e-4, -1e-4, 3e-4)));
  checkJacobians(*zrot, {poseBlock(s), poseBlock(s2)});
  s2.q_w_b = s.q_w_b * Eigen::Quaterniond(so3Exp(Eigen::Vector3d(0.2, -0.1, 0.3)));
  checkJacobians(*zrot, {poseBlock(s), poseBlock(s2)});
}

TEST(Factors, ReturnFalseOnNonFiniteInput) {
  std::unique_ptr<ceres::CostFunction> gnss(
      makeGnssFactor(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.02), Eigen::Vector3d::Zero()));
  std::vector<double> pose = {std::nan(""), 0, 0, 0, 0, 0, 1};
  const double* p[] = {pose.data()};
  double r[3];
  EXPECT_FALSE(gnss->Evaluate(p, r, nullptr));
}

}  // namespace
}  // namespace gvins
