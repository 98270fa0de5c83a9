// The preintegration's bias Jacobians (dΔp/db_g, dΔp/db_a, dΔv/db_g, dΔv/db_a, dΔθ/db_g, dΔs/db_g, dΔs/dscale),
// which the first-order bias correction uses, against central differences by re-integrating the same samples with
// the bias (or odometer scale) moved, as GTSAM's and Basalt's preintegration tests do. A 1 s interval of exact IMU
// along a turning, accelerating path, Earth rotation on, odometer on, non-zero linearization biases.
// Steps: 1e-6 rad/s (gyro), 1e-4 m/s² (accel), 1e-4 (scale). Tolerances, relative to the Jacobian's largest entry:
// - dΔθ/db_g is the exact derivative of the discrete attitude product: 1e-6 (measured 6e-8).
// - The others are propagated to first order: the Jacobian transition (preintegration.cpp, propagate) leaves out
//   the bias dependence of the mid-step rotation, of the coning/sculling terms and of the odometer's ½ φ × u_s
//   term. Each is O(dt) against the terms kept, so over N = 200 steps of dt = 5 ms the relative error is about
//   (dt / 2T) ln N ≈ 1 %: bound 2 % (measured: dΔp/db_g 0.76 %, dΔv/db_g 0.50 %, dΔs/db_g 0.53 %, the accel
//   columns 0.04 %). dΔs/dscale only misses the ½ φ × term, |φ| ~ 1e-3 per step: bound 1e-3 (measured 4.5e-4).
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

struct Increments {
  Eigen::Vector3d dp, dv, ds;
  Eigen::Quaterniond dq;
};

class BiasJacobians : public ::testing::Test {
 protected:
  void SetUp() override {
    const test::JacobianTestRun t = test::jacobianTestRun();
    run_ = t.run;
    params_ = t.params;
    bias_ = t.bias;
    pre_ = std::make_unique<Preintegration>(params_, run_.states[0], bias_, kScale);
    for (int k = 0; k < 200; ++k) pre_->integrate(run_.samples[k], run_.odo_speeds[k]);
  }

  /// The increments re-integrated from the same samples with other linearization biases and scale.
  Increments reintegrated(const ImuBias& b, double scale) const {
    Preintegration p = *pre_;
    p.reintegrate(b, scale, run_.states[0].q_w_b);
    return {p.deltaP(), p.deltaV(), p.deltaS(), p.deltaQ()};
  }

  /// Central differences of every increment along one bias component (0..2 gyro, 3..5 accel) or the scale (6).
  void numericColumn(int k, double h, Eigen::Vector3d* dp, Eigen::Vector3d* dv, Eigen::Vector3d* dth,
                     Eigen::Vector3d* ds) const {
    Increments r[2];
    for (int s = 0; s < 2; ++s) {
      ImuBias b = bias_;
      double scale = kScale;
      const double step = s == 0 ? h : -h;
      if (k < 3) b.gyro[k] += step;
      else if (k < 6) b.accel[k - 3] += step;
      else scale += step;
      r[s] = reintegrated(b, scale);
    }
    *dp = (r[0].dp - r[1].dp) / (2 * h);
    *dv = (r[0].dv - r[1].dv) / (2 * h);
    *ds = (r[0].ds - r[1].ds) / (2 * h);
    // Right perturbation: ΔQ(b + δ) = ΔQ(b) Exp(J δ).
    const Eigen::Quaterniond& q0 = pre_->deltaQ();
    *dth = (so3Log((q0.conjugate() * r[0].dq).toRotationMatrix()) -
            so3Log((q0.conjugate() * r[1].dq).toRotationMatrix())) / (2 * h);
  }

  static void expectClose(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric, const char* what,
                          double rel_tol) {
    const double scale = std::max(1e-12, analytic.cwiseAbs().maxCoeff());
    const double err = (analytic - numeric).cwiseAbs().maxCoeff();
    std::printf("%-10s max |J| %.3e, max |J - numeric| %.3e\n", what, scale, err);
    EXPECT_LT(err, rel_tol * scale + 1e-9) << what << "\nanalytic\n" << analytic << "\nnumeric\n" << numeric;
  }

  static constexpr double kScale = 0.01;
  test::ExactRun run_;
  PreintegrationParams params_;
  ImuBias bias_;
  std::unique_ptr<Preintegration> pre_;
};

TEST_F(BiasJacobians, MatchReintegration) {
  Eigen::Matrix3d p_bg, p_ba, v_bg, v_ba, th_bg, s_bg, th_ba, s_ba;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d dp, dv, dth, ds;
    numericColumn(k, k < 3 ? 1e-6 : 1e-4, &dp, &dv, &dth, &ds);
    if (k < 3) {
      p_bg.col(k) = dp;
      v_bg.col(k) = dv;
      th_bg.col(k) = dth;
      s_bg.col(k) = ds;
    } else {
      p_ba.col(k - 3) = dp;
      v_ba.col(k - 3) = dv;
      th_ba.col(k - 3) = dth;
      s_ba.col(k - 3) = ds;
    }
  }
  constexpr double kFirstOrder = 2e-2;
  expectClose(pre_->dPdBg(), p_bg, "dP/dbg", kFirstOrder);
  expectClose(pre_->dPdBa(), p_ba, "dP/dba", kFirstOrder);
  expectClose(pre_->dVdBg(), v_bg, "dV/dbg", kFirstOrder);
  expectClose(pre_->dVdBa(), v_ba, "dV/dba", kFirstOrder);
  expectClose(pre_->dThetadBg(), th_bg, "dθ/dbg", 1e-6);
  expectClose(pre_->dSdBg(), s_bg, "dS/dbg", kFirstOrder);
  // The attitude and the odometer displacement do not depend on the accelerometer bias at all.
  EXPECT_LT(th_ba.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(s_ba.cwiseAbs().maxCoeff(), 1e-9);
  Eigen::Vector3d dp, dv, dth, ds;
  numericColumn(6, 1e-4, &dp, &dv, &dth, &ds);
  expectClose(pre_->dSdScale(), ds, "dS/dscale", 1e-3);
}

}  // namespace
}  // namespace gvins
