// The gyro scale-factor and misalignment matrix K in the preintegration (preintegration.h): its Jacobians against
// central differences by re-integrating the same samples with K moved (as the bias Jacobian test does for the
// biases), and the correction itself against the truth: samples made with a known K, integrated with that K as
// the linearization point, give the increments of the error-free samples.
// Steps 1e-6 in K. Tolerances relative to the Jacobian's largest entry, for the reasons given in
// preintegration_bias_jacobian_test.cpp: dΔθ/dK is the exact derivative of the discrete attitude product (1e-6);
// the others are propagated to first order (2 %).
#include <algorithm>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "exact_imu.h"
#include "jacobian_test_run.h"
#include "gvins/common/earth.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/preintegration.h"

namespace gvins {
namespace {

class GyroErrorJacobians : public ::testing::Test {
 protected:
  void SetUp() override {
    const test::JacobianTestRun t = test::jacobianTestRun();
    run_ = t.run;
    params_ = t.params;
    params_.odometer.nhc_lever_b = Eigen::Vector3d(-0.2, 0.0, 0.3);  // d ≠ 0: the lever term depends on φ
    params_.gyro_errors = true;
    bias_ = t.bias;
    k0_ = t.gyro_errors;
    pre_ = std::make_unique<Preintegration>(params_, run_.states[0], bias_, 0.01, nullptr, k0_);
    for (int k = 0; k < 200; ++k) pre_->integrate(run_.samples[k], run_.odo_speeds[k]);
  }

  static void expectClose(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric, const char* what,
                          double rel_tol) {
    const double scale = std::max(1e-12, analytic.cwiseAbs().maxCoeff());
    const double err = (analytic - numeric).cwiseAbs().maxCoeff();
    std::printf("%-8s max |J| %.3e, max |J - numeric| %.3e\n", what, scale, err);
    EXPECT_LT(err, rel_tol * scale + 1e-9) << what << "\nanalytic\n" << analytic << "\nnumeric\n" << numeric;
  }

  test::ExactRun run_;
  PreintegrationParams params_;
  ImuBias bias_;
  GyroErrors k0_;
  std::unique_ptr<Preintegration> pre_;
};

TEST_F(GyroErrorJacobians, MatchReintegration) {
  Eigen::Matrix<double, 3, 9> dp, dv, dth, ds;
  constexpr double h = 1e-6;
  for (int c = 0; c < 9; ++c) {
    Preintegration plus = *pre_, minus = *pre_;
    GyroErrors kp = k0_, km = k0_;
    kp[c] += h;
    km[c] -= h;
    plus.reintegrate(bias_, 0.01, run_.states[0].q_w_b, kp);
    minus.reintegrate(bias_, 0.01, run_.states[0].q_w_b, km);
    dp.col(c) = (plus.deltaP() - minus.deltaP()) / (2 * h);
    dv.col(c) = (plus.deltaV() - minus.deltaV()) / (2 * h);
    ds.col(c) = (plus.deltaS() - minus.deltaS()) / (2 * h);
    const Eigen::Quaterniond& q0 = pre_->deltaQ();
    dth.col(c) = (so3Log((q0.conjugate() * plus.deltaQ()).toRotationMatrix()) -
                  so3Log((q0.conjugate() * minus.deltaQ()).toRotationMatrix())) / (2 * h);
  }
  expectClose(pre_->dThetadK(), dth, "dθ/dK", 1e-6);
  expectClose(pre_->dPdK(), dp, "dP/dK", 2e-2);
  expectClose(pre_->dVdK(), dv, "dV/dK", 2e-2);
  expectClose(pre_->dSdK(), ds, "dS/dK", 2e-2);
  // A 1 s turn of this size makes a K of 1e-3 worth more than a millidegree: the Jacobians are not trivially 0.
  EXPECT_GT(pre_->dThetadK().cwiseAbs().maxCoeff(), 0.05);
}

TEST_F(GyroErrorJacobians, KnownMatrixRestoresTheErrorFreeIncrements) {
  // Samples of a gyro with error matrix K (φ_meas = (I + K) φ_true), integrated with K as the linearization point,
  // against the error-free samples integrated without the option: the difference is second order in K (~1e-7).
  const Eigen::Matrix3d K = gyroErrorMatrix(k0_);
  PreintegrationParams plain = params_;
  plain.gyro_errors = false;
  Preintegration truth(plain, run_.states[0], bias_, 0.01);
  Preintegration corrected(params_, run_.states[0], bias_, 0.01, nullptr, k0_);
  Preintegration uncorrected(plain, run_.states[0], bias_, 0.01);
  for (int k = 0; k < 200; ++k) {
    ImuSample s = run_.samples[k];
    truth.integrate(s, run_.odo_speeds[k]);
    const Eigen::Vector3d phi_true = s.dtheta - s.dt * bias_.gyro;
    s.dtheta = (Eigen::Matrix3d::Identity() + K) * phi_true + s.dt * bias_.gyro;
    corrected.integrate(s, run_.odo_speeds[k]);
    uncorrected.integrate(s, run_.odo_speeds[k]);
  }
  const auto angle = [](const Preintegration& a, const Preintegration& b) {
    return so3Log((a.deltaQ().conjugate() * b.deltaQ()).toRotationMatrix()).norm();
  };
  const double err_corrected = angle(truth, corrected), err_uncorrected = angle(truth, uncorrected);
  std::printf("attitude increment error: uncorrected %.3e rad, corrected %.3e rad\n", err_uncorrected, err_corrected);
  EXPECT_GT(err_uncorrected, 1e-4);
  EXPECT_LT(err_corrected, 1e-3 * err_uncorrected);
  EXPECT_LT((truth.deltaV() - corrected.deltaV()).norm(), 1e-3 * (truth.deltaV() - uncorrected.deltaV()).norm());

  // The first-order correction from K = 0 to the true K lands on the same increments (residual's model).
  Preintegration from_zero(params_, run_.states[0], bias_, 0.01, nullptr, GyroErrors::Zero());
  for (int k = 0; k < 200; ++k) {
    ImuSample s = run_.samples[k];
    s.dtheta = (Eigen::Matrix3d::Identity() + K) * (s.dtheta - s.dt * bias_.gyro) + s.dt * bias_.gyro;
    from_zero.integrate(s, run_.odo_speeds[k]);
  }
  const NavState predicted = from_zero.predict(run_.states[0], bias_, 0.01, k0_);
  const NavState reference = truth.predict(run_.states[0], bias_, 0.01);
  const double att = so3Log((predicted.q_w_b.conjugate() * reference.q_w_b).toRotationMatrix()).norm();
  std::printf("first-order correction from K = 0: attitude %.3e rad, velocity %.3e m/s\n", att,
              (predicted.v_w_b - reference.v_w_b).norm());
  EXPECT_LT(att, 1e-3 * err_uncorrected);
}

}  // namespace
}  // namespace gvins
