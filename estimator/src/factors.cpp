#include "gvins/estimator/factors.h"

#include <cmath>

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include "gvins/common/error.h"
#include "gvins/estimator/pose_manifold.h"

namespace gvins {

namespace {

bool allFinite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

NavState navFromBlocks(const double* pose, const double* sb) {
  NavState s;
  s.p_w_b = Eigen::Map<const Eigen::Vector3d>(pose);
  s.q_w_b = Eigen::Map<const Eigen::Quaterniond>(pose + 3).normalized();
  s.v_w_b = Eigen::Map<const Eigen::Vector3d>(sb);
  return s;
}

ImuBias biasFromBlock(const double* sb) {
  ImuBias b;
  b.gyro = Eigen::Map<const Eigen::Vector3d>(sb + 3);
  b.accel = Eigen::Map<const Eigen::Vector3d>(sb + 6);
  return b;
}

// Writes rows [0, n) of a whitened tangent Jacobian into a Ceres row-major block.
template <int Cols>
void writeJacobian(const Eigen::MatrixXd& W, const Eigen::Matrix<double, 18, Cols>& J_t, int n, double* out) {
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>> m(out, n, Cols);
  m = W * J_t.topRows(n);
}

void writePoseJacobian(const Eigen::MatrixXd& W, const Eigen::Matrix<double, 18, 6>& J_t,
                       const Eigen::Quaterniond& q, int n, double* out) {
  const Eigen::Matrix<double, Eigen::Dynamic, 6> wj = W * J_t.topRows(n);
  const Eigen::Matrix<double, 3, 4> pinv = 4.0 * quaternionPlusJacobian(q).transpose();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>> m(out, n, 7);
  m.leftCols<3>() = wj.leftCols<3>();
  m.rightCols<4>() = wj.rightCols<3>() * pinv;
}

}  // namespace

PreintegrationFactor::PreintegrationFactor(std::shared_ptr<const Preintegration> preintegration)
    : pre_(std::move(preintegration)), sqrt_info_(pre_->sqrtInformation()) {
  set_num_residuals(pre_->residualSize());
  mutable_parameter_block_sizes()->assign({kPoseAmbientSize, kSpeedBiasSize, kPoseAmbientSize, kSpeedBiasSize});
  if (pre_->params().use_odometer) mutable_parameter_block_sizes()->push_back(1);
  if (pre_->params().gyro_errors) mutable_parameter_block_sizes()->push_back(9);
}

bool PreintegrationFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int n = pre_->residualSize();
  const bool odo = pre_->params().use_odometer;
  const bool gyro = pre_->params().gyro_errors;
  const int k_block = odo ? 5 : 4;  // the gyro error block follows the scale block when there is one
  if (!allFinite(parameters[0], 7) || !allFinite(parameters[1], 9) || !allFinite(parameters[2], 7) ||
      !allFinite(parameters[3], 9) || (odo && !allFinite(parameters[4], 1)) ||
      (gyro && !allFinite(parameters[k_block], 9)))
    return false;
  const NavState si = navFromBlocks(parameters[0], parameters[1]);
  const NavState sj = navFromBlocks(parameters[2], parameters[3]);
  const double scale = odo ? parameters[4][0] : 0.0;
  const GyroErrors k = gyro ? GyroErrors(Eigen::Map<const GyroErrors>(parameters[k_block])) : GyroErrors::Zero();
  PreintegrationJacobians J;
  const Preintegration::Residual r = pre_->residual(si, biasFromBlock(parameters[1]), sj,
                                                    biasFromBlock(parameters[3]), scale,
                                                    jacobians != nullptr ? &J : nullptr, k);
  Eigen::Map<Eigen::VectorXd> res(residuals, n);
  res = sqrt_info_ * r.head(n);
  if (!res.allFinite()) return false;
  if (jacobians == nullptr) return true;
  if (jacobians[0] != nullptr) writePoseJacobian(sqrt_info_, J.d_r_d_pose_i, si.q_w_b, n, jacobians[0]);
  if (jacobians[1] != nullptr) writeJacobian<9>(sqrt_info_, J.d_r_d_sb_i, n, jacobians[1]);
  if (jacobians[2] != nullptr) writePoseJacobian(sqrt_info_, J.d_r_d_pose_j, sj.q_w_b, n, jacobians[2]);
  if (jacobians[3] != nullptr) writeJacobian<9>(sqrt_info_, J.d_r_d_sb_j, n, jacobians[3]);
  if (odo && jacobians[4] != nullptr) writeJacobian<1>(sqrt_info_, J.d_r_d_odo_scale, n, jacobians[4]);
  if (gyro && jacobians[k_block] != nullptr) writeJacobian<9>(sqrt_info_, J.d_r_d_gyro_errors, n, jacobians[k_block]);
  return true;
}

namespace {

template <typename T>
bool finiteJets(const T* x, int n) {
  using std::isfinite;
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i])) return false;
  return true;
}

// Hamilton product helpers on (x, y, z, w)-stored quaternions via Eigen maps.
struct GnssCost {
  Eigen::Vector3d p_gnss, inv_std, lever;
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    if (!finiteJets(pose, 7)) return false;
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p(pose);
    Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Matrix<T, 3, 1> ant = p + q.normalized() * lever.cast<T>() - p_gnss.cast<T>();
    for (int i = 0; i < 3; ++i) residual[i] = ant[i] * T(inv_std[i]);
    return true;
  }
};

struct BiasErrorCost {
  double inv_g, inv_a;
  template <typename T>
  bool operator()(const T* sb, T* residual) const {
    if (!finiteJets(sb, 9)) return false;
    for (int i = 0; i < 3; ++i) {
      residual[i] = sb[3 + i] * T(inv_g);
      residual[3 + i] = sb[6 + i] * T(inv_a);
    }
    return true;
  }
};

struct PosePriorCost {
  Eigen::Vector3d p0, inv_p, inv_th;
  Eigen::Quaterniond q0;
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    if (!finiteJets(pose, 7)) return false;
    Eigen::Map<const Eigen::Quaternion<T>> q(pose + 3);
    const Eigen::Quaternion<T> dq = q0.conjugate().cast<T>() * q.normalized();
    // Log via angle-axis (ceres handles the small-angle branch with jets).
    T wxyz[4] = {dq.w(), dq.x(), dq.y(), dq.z()};
    T aa[3];
    ceres::QuaternionToAngleAxis(wxyz, aa);
    for (int i = 0; i < 3; ++i) {
      residual[i] = (pose[i] - T(p0[i])) * T(inv_p[i]);
      residual[3 + i] = aa[i] * T(inv_th[i]);
    }
    return true;
  }
};

struct VectorPriorCost {
  Eigen::Matrix<double, 9, 1> x0, inv_std;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    if (!finiteJets(x, 9)) return false;
    for (int i = 0; i < 9; ++i) residual[i] = (x[i] - T(x0[i])) * T(inv_std[i]);
    return true;
  }
};

struct ScalarPriorCost {
  double s0, inv_std;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    if (!finiteJets(x, 1)) return false;
    residual[0] = (x[0] - T(s0)) * T(inv_std);
    return true;
  }
};

struct ZeroVelocityCost {
  double inv_std;
  template <typename T>
  bool operator()(const T* sb, T* residual) const {
    if (!finiteJets(sb, 9)) return false;
    for (int i = 0; i < 3; ++i) residual[i] = sb[i] * T(inv_std);
    return true;
  }
};

struct ZeroRotationCost {
  double inv_std;
  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, T* residual) const {
    if (!finiteJets(pose_i, 7) || !finiteJets(pose_j, 7)) return false;
    Eigen::Map<const Eigen::Quaternion<T>> qi(pose_i + 3), qj(pose_j + 3);
    const Eigen::Quaternion<T> dq = qi.normalized().conjugate() * qj.normalized();
    T wxyz[4] = {dq.w(), dq.x(), dq.y(), dq.z()};
    T aa[3];
    ceres::QuaternionToAngleAxis(wxyz, aa);
    for (int i = 0; i < 3; ++i) residual[i] = aa[i] * T(inv_std);
    return true;
  }
};

struct ScalarRandomWalkCost {
  double inv_std;
  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    if (!finiteJets(a, 1) || !finiteJets(b, 1)) return false;
    residual[0] = (b[0] - a[0]) * T(inv_std);
    return true;
  }
};

}  // namespace

ceres::CostFunction* makeScalarRandomWalkFactor(double std) {
  return new ceres::AutoDiffCostFunction<ScalarRandomWalkCost, 1, 1, 1>(new ScalarRandomWalkCost{1.0 / std});
}

ceres::CostFunction* makeGnssFactor(const Eigen::Vector3d& p_gnss_w, const Eigen::Vector3d& std_w,
                                    const Eigen::Vector3d& lever_b) {
  GVINS_ASSERT((std_w.array() > 0.0).all(), "GNSS σ must be positive");
  return new ceres::AutoDiffCostFunction<GnssCost, 3, 7>(
      new GnssCost{p_gnss_w, std_w.cwiseInverse(), lever_b});
}

ceres::CostFunction* makeBiasErrorFactor(double gyro_std, double accel_std) {
  return new ceres::AutoDiffCostFunction<BiasErrorCost, 6, 9>(new BiasErrorCost{1.0 / gyro_std, 1.0 / accel_std});
}

ceres::CostFunction* makePosePriorFactor(const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0,
                                         const Eigen::Vector3d& std_p, const Eigen::Vector3d& std_theta) {
  return new ceres::AutoDiffCostFunction<PosePriorCost, 6, 7>(
      new PosePriorCost{p0, std_p.cwiseInverse(), std_theta.cwiseInverse(), q0.normalized()});
}

ceres::CostFunction* makeSpeedBiasPriorFactor(const Eigen::Matrix<double, 9, 1>& x0,
                                              const Eigen::Matrix<double, 9, 1>& std) {
  return new ceres::AutoDiffCostFunction<VectorPriorCost, 9, 9>(new VectorPriorCost{x0, std.cwiseInverse()});
}

ceres::CostFunction* makeZeroVelocityFactor(double std_v) {
  GVINS_ASSERT(std_v > 0.0, "ZUPT σ must be positive");
  return new ceres::AutoDiffCostFunction<ZeroVelocityCost, 3, 9>(new ZeroVelocityCost{1.0 / std_v});
}

ceres::CostFunction* makeZeroRotationFactor(double std_theta) {
  GVINS_ASSERT(std_theta > 0.0, "zero-rotation σ must be positive");
  return new ceres::AutoDiffCostFunction<ZeroRotationCost, 3, 7, 7>(new ZeroRotationCost{1.0 / std_theta});
}

ceres::CostFunction* makeScalarPriorFactor(double s0, double std) {
  return new ceres::AutoDiffCostFunction<ScalarPriorCost, 1, 1>(new ScalarPriorCost{s0, 1.0 / std});
}

}  // namespace gvins
