#include "gvins/estimator/preintegration.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <Eigen/Cholesky>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/imu_interpolation.h"

namespace gvins {

namespace {
// Error-state offsets (see header).
constexpr int kP = 0, kV = 3, kTh = 6, kBg = 9, kBa = 12, kS = 15, kSc = 18;
// Columns of the bias Jacobian jac_: [b_g, b_a, s_odo].
constexpr int kJBg = 0, kJBa = 3, kJSc = 6;
constexpr TimeNs kContiguityToleranceNs = 1000;  // 1 µs
}  // namespace

Eigen::Matrix3d gyroErrorMatrix(const GyroErrors& k) {
  Eigen::Matrix3d K;
  K << k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8];
  return K;
}

Preintegration::Preintegration(const PreintegrationParams& params, const NavState& start, const ImuBias& bias,
                               double odo_scale, const ImuSample* previous, const GyroErrors& gyro_errors)
    : params_(params), start_(start), bias_lin_(bias), odo_scale_lin_(odo_scale) {
  if (previous != nullptr) previous_ = *previous;
  if (params_.gyro_errors) gyro_errors_lin_ = gyro_errors;
  t_start_ = start.t;
  resetIncrements();
}

Eigen::Vector3d Preintegration::compensatedRotation(const ImuSample& sample) const {
  const Eigen::Vector3d phi = sample.dtheta - sample.dt * bias_lin_.gyro;
  return params_.gyro_errors ? Eigen::Vector3d(gyro_correction_ * phi) : phi;
}

void Preintegration::resetIncrements() {
  gyro_correction_ = Eigen::Matrix3d::Identity() - gyroErrorMatrix(gyro_errors_lin_);
  omega_b_ = start_.q_w_b.conjugate() * params_.earth_rate_w;
  t_end_ = t_start_;
  dt_sum_ = 0.0;
  dp_.setZero();
  dv_.setZero();
  ds_.setZero();
  dP_.setZero();
  dq_.setIdentity();
  covariance_.setZero();
  jac_.setZero();
  jac_k_.setZero();
  jac_.block<3, 3>(kBg, kJBg).setIdentity();
  jac_.block<3, 3>(kBa, kJBa).setIdentity();
  jac_(kSc, kJSc) = 1.0;
  if (previous_) {
    prev_phi_ = compensatedRotation(*previous_);
    prev_u_ = previous_->dvel - previous_->dt * bias_lin_.accel;
  } else {
    prev_phi_.setZero();
    prev_u_.setZero();
  }
}

void Preintegration::integrate(const ImuSample& sample, std::optional<double> odometer_speed) {
  GVINS_ASSERT(sample.dt > 0.0, "IMU sample with non-positive dt");
  GVINS_ASSERT(std::llabs(sample.t - secondsToNs(sample.dt) - t_end_) <= kContiguityToleranceNs + 1,
               "IMU sample does not start where the preintegration ends");
  GVINS_ASSERT(!params_.use_odometer || odometer_speed.has_value(), "odometer speed missing");
  const double speed = odometer_speed.value_or(0.0);
  samples_.push_back(sample);
  odometer_speeds_.push_back(speed);
  propagate(sample, speed);
}

void Preintegration::addUncertainty(double var_p, double var_v, double var_theta) {
  if (added_.empty() || added_.back().after_samples != samples_.size())
    added_.push_back({samples_.size(), Eigen::Vector3d::Zero()});
  added_.back().variance += Eigen::Vector3d(var_p, var_v, var_theta);
  addVarianceToCovariance(Eigen::Vector3d(var_p, var_v, var_theta));
}

void Preintegration::addVarianceToCovariance(const Eigen::Vector3d& variance) {
  for (int i = 0; i < 3; ++i) {
    covariance_(kP + i, kP + i) += variance[0];
    covariance_(kV + i, kV + i) += variance[1];
    covariance_(kTh + i, kTh + i) += variance[2];
  }
}

void Preintegration::reintegrate(const ImuBias& bias, double odo_scale, const Eigen::Quaterniond& q_w_b_start,
                                 const GyroErrors& gyro_errors) {
  bias_lin_ = bias;
  odo_scale_lin_ = odo_scale;
  if (params_.gyro_errors) gyro_errors_lin_ = gyro_errors;
  start_.q_w_b = q_w_b_start;
  resetIncrements();
  // Each added variance goes back where it was added (as their sum, one term per place), so the samples after
  // it propagate it again.
  auto term = added_.cbegin();
  for (; term != added_.cend() && term->after_samples == 0; ++term) addVarianceToCovariance(term->variance);
  for (size_t k = 0; k < samples_.size(); ++k) {
    propagate(samples_[k], odometer_speeds_[k]);
    for (; term != added_.cend() && term->after_samples == k + 1; ++term) addVarianceToCovariance(term->variance);
  }
}

std::optional<Preintegration> Preintegration::merge(const Preintegration& first, const Preintegration& second) {
  if (first.t_end_ != second.t_start_ || second.samples_.empty()) return std::nullopt;
  if (first.params_.gyro_errors != second.params_.gyro_errors) return std::nullopt;
  PreintegrationParams params = first.params_;
  params.use_odometer = first.params_.use_odometer && second.params_.use_odometer;
  // The samples of the whole interval, with the two parts of a sample split at the joint put back together.
  std::vector<ImuSample> samples(first.samples_.begin(), first.samples_.end());
  std::vector<double> speeds(first.odometer_speeds_.begin(), first.odometer_speeds_.end());
  size_t second_begin = 0;  // second's first sample not yet in `samples`
  if (!samples.empty() && (samples.back().cut_at_end || second.samples_.front().cut_at_start)) {
    const std::optional<ImuSample> whole = joinImuSplit(samples.back(), second.samples_.front());
    if (!whole || (params.use_odometer && speeds.back() != second.odometer_speeds_.front())) return std::nullopt;
    samples.back() = *whole;
    second_begin = 1;
  }
  const size_t n_first = first.samples_.size();
  const size_t offset = n_first - second_begin;  // index in `samples` of second's sample j is offset + j
  samples.insert(samples.end(), second.samples_.begin() + static_cast<std::ptrdiff_t>(second_begin),
                 second.samples_.end());
  speeds.insert(speeds.end(), second.odometer_speeds_.begin() + static_cast<std::ptrdiff_t>(second_begin),
                second.odometer_speeds_.end());
  // Added variances at their places in `samples`; one at the joint (first's end, second's start) goes after the
  // joined sample, the first place after the joint.
  std::vector<AddedVariance> terms = first.added_;
  for (const AddedVariance& a : second.added_)
    terms.push_back({std::max(n_first, offset + a.after_samples), a.variance});

  Preintegration out(params, first.start_, first.bias_lin_, first.odo_scale_lin_, first.previous_ptr(),
                     first.gyro_errors_lin_);
  auto term = terms.cbegin();
  auto addDue = [&](size_t integrated) {
    for (; term != terms.cend() && term->after_samples == integrated; ++term)
      out.addUncertainty(term->variance[0], term->variance[1], term->variance[2]);
  };
  addDue(0);
  for (size_t k = 0; k < samples.size(); ++k) {
    out.integrate(samples[k], speeds[k]);
    addDue(k + 1);
  }
  GVINS_ASSERT(term == terms.cend(), "merge: an added variance outside the merged interval");
  return out;
}

void Preintegration::propagate(const ImuSample& sample, double odometer_speed) {
  const double dt = sample.dt;
  const Eigen::Vector3d phi = compensatedRotation(sample);
  const Eigen::Vector3d u = sample.dvel - dt * bias_lin_.accel;
  // Coning and sculling corrections from the previous increments (Savage's two-sample forms, as used by the
  // i2Nav mechanization).
  const Eigen::Vector3d phi_c = phi + prev_phi_.cross(phi) / 12.0;
  const Eigen::Vector3d dv_f = u + 0.5 * phi.cross(u) + (prev_phi_.cross(u) + prev_u_.cross(phi)) / 12.0;

  // Attitude of b(τ) in b_i at mid-step, with the rotation of w (Earth) over the elapsed time compensated.
  const Eigen::Matrix3d dR_prev = dq_.toRotationMatrix();
  const Eigen::Matrix3d C = so3Exp(-omega_b_ * (dt_sum_ + 0.5 * dt)) * dR_prev;
  const Eigen::Vector3d c_dv = C * dv_f;

  // Odometer displacement over the step in body: R_b_v [(1 + s) v dt, 0, 0] − φ × l (rigid lever arm).
  Eigen::Vector3d odo_v = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d M_lever = Eigen::Matrix3d::Zero();  // ∂u_s/∂φ
  if (params_.use_odometer) {
    const Eigen::Vector3d fwd = params_.odometer.R_b_v.col(0);
    const Eigen::Vector3d l_nhc = params_.odometer.nhc_lever_b.value_or(params_.odometer.lever_b);
    const Eigen::Vector3d d = params_.odometer.lever_b - l_nhc;
    odo_v = fwd * (odometer_speed * dt);
    // The lever-arm velocity uses the rotation relative to the Earth: remove ω_ie seen in b (ΔRᵀ ω_b).
    const Eigen::Vector3d phi_eb = phi - dR_prev.transpose() * omega_b_ * dt;
    // Measured forward speed at the odometer point → forward speed of the NHC point → IMU displacement.
    u_s = (1.0 + odo_scale_lin_) * odo_v - fwd * fwd.dot(phi_eb.cross(d)) - phi_eb.cross(l_nhc);
    M_lever = fwd * fwd.transpose() * skew(d) + skew(l_nhc);
    // Rotation of the body within the step (the odometer analogue of the ½ φ × Δv term).
    u_s += 0.5 * phi.cross(u_s);
  }

  // Error-state transition A and noise input B (noise: [n_θ, n_v, n_bg, n_ba, n_odo]).
  ErrorMatrix A = ErrorMatrix::Identity();
  Eigen::Matrix<double, kErrorSize, 15> B = Eigen::Matrix<double, kErrorSize, 15>::Zero();
  const Eigen::Matrix3d C_dvx = C * skew(dv_f);
  A.block<3, 3>(kP, kV) = dt * Eigen::Matrix3d::Identity();
  A.block<3, 3>(kP, kTh) = -0.5 * dt * C_dvx;
  A.block<3, 3>(kP, kBa) = -0.5 * dt * dt * C;
  A.block<3, 3>(kV, kTh) = -C_dvx;
  A.block<3, 3>(kV, kBa) = -dt * C;
  const Eigen::Matrix3d Jr = rightJacobian(phi);
  A.block<3, 3>(kTh, kTh) = so3Exp(phi).transpose();
  A.block<3, 3>(kTh, kBg) = -dt * Jr;
  B.block<3, 3>(kP, 3) = -0.5 * dt * C;
  B.block<3, 3>(kV, 3) = -C;
  B.block<3, 3>(kTh, 0) = -Jr;
  B.block<3, 3>(kBg, 6).setIdentity();
  B.block<3, 3>(kBa, 9).setIdentity();
  if (params_.use_odometer) {
    const Eigen::Matrix3d C_lx = C * M_lever;
    A.block<3, 3>(kS, kTh) = -C * skew(u_s);
    A.block<3, 3>(kS, kBg) = -dt * C_lx;
    A.block<3, 1>(kS, kSc) = C * odo_v;
    B.block<3, 3>(kS, 0) = -C_lx;
    B.block<3, 3>(kS, 12) = C * params_.odometer.R_b_v;
  }
  Eigen::Matrix<double, 15, 1> q;
  const ImuNoiseModel& n = params_.noise;
  const double q_bg = 2.0 * n.gyro_bias_std * n.gyro_bias_std / n.bias_corr_time;
  const double q_ba = 2.0 * n.accel_bias_std * n.accel_bias_std / n.bias_corr_time;
  q.segment<3>(0).setConstant(n.gyro_arw * n.gyro_arw * dt);
  q.segment<3>(3).setConstant(n.accel_vrw * n.accel_vrw * dt);
  q.segment<3>(6).setConstant(q_bg * dt);
  q.segment<3>(9).setConstant(q_ba * dt);
  q.segment<3>(12) = params_.odometer.velocity_noise.cwiseProduct(params_.odometer.velocity_noise) * dt;
  covariance_ = A * covariance_ * A.transpose() + B * q.asDiagonal() * B.transpose();
  jac_ = A * jac_;
  if (params_.gyro_errors) {
    // φ = (I − K)(φ_meas − b_g dt): ∂φ/∂vec(K) = −[uᵀ 0 0; 0 uᵀ 0; 0 0 uᵀ] with u = φ_meas − b_g dt, entering
    // the error state where φ does (as b_g does through ∂φ/∂b_g = −dt I: the θ rows by Jr, the Δs rows by C M).
    const Eigen::Vector3d u_g = sample.dtheta - dt * bias_lin_.gyro;
    Eigen::Matrix<double, 3, 9> D = Eigen::Matrix<double, 3, 9>::Zero();
    for (int r = 0; r < 3; ++r) D.block<1, 3>(r, 3 * r) = -u_g.transpose();
    jac_k_ = A * jac_k_;
    jac_k_.block<3, 9>(kTh, 0) += Jr * D;
    if (params_.use_odometer) jac_k_.block<3, 9>(kS, 0) += C * M_lever * D;
  }

  // Increments (trapezoidal position, exact cubic for ΔP).
  dP_ += dp_ * dt + 0.5 * dv_ * dt * dt + c_dv * dt * dt / 6.0;
  dp_ += dv_ * dt + 0.5 * c_dv * dt;
  dv_ += c_dv;
  if (params_.use_odometer) ds_ += C * u_s;
  dq_ = (dq_ * quatExp(phi_c)).normalized();

  prev_phi_ = phi;
  prev_u_ = u;
  dt_sum_ += dt;
  t_end_ = sample.t;
}

Eigen::MatrixXd Preintegration::residualCovariance() const {
  const int n = residualSize();
  Eigen::MatrixXd cov = covariance_.topLeftCorner(n, n);
  // Guard against a singular covariance (very short interval or zero noise): a tiny diagonal floor.
  for (int i = 0; i < n; ++i) cov(i, i) += 1e-18;
  return cov;
}

Eigen::MatrixXd Preintegration::sqrtInformation() const {
  const Eigen::MatrixXd cov = residualCovariance();
  const int n = residualSize();
  const Eigen::LLT<Eigen::MatrixXd> llt(cov);
  GVINS_ASSERT(llt.info() == Eigen::Success, "preintegration covariance not positive definite");
  // cov = L Lᵀ → rᵀ cov⁻¹ r = |L⁻¹ r|².
  Eigen::MatrixXd L_inv = Eigen::MatrixXd::Identity(n, n);
  llt.matrixL().solveInPlace(L_inv);
  return L_inv;
}

Preintegration::Residual Preintegration::residual(const NavState& si, const ImuBias& bi, const NavState& sj,
                                                  const ImuBias& bj, double odo_scale,
                                                  PreintegrationJacobians* jacobians,
                                                  const GyroErrors& gyro_errors) const {
  const double T = dt_sum_;
  const Eigen::Vector3d& g = params_.gravity_w;
  const Eigen::Vector3d& w = params_.earth_rate_w;
  const Eigen::Matrix3d wx = skew(w);
  const Eigen::Matrix3d Ri = si.q_w_b.toRotationMatrix();
  const Eigen::Matrix3d RiT = Ri.transpose();
  const Eigen::Vector3d dbg = bi.gyro - bias_lin_.gyro;
  const Eigen::Vector3d dba = bi.accel - bias_lin_.accel;
  const double dsc = odo_scale - odo_scale_lin_;

  Eigen::Vector3d dp_c = dp_ + dPdBg() * dbg + dPdBa() * dba;
  Eigen::Vector3d dv_c = dv_ + dVdBg() * dbg + dVdBa() * dba;
  Eigen::Vector3d th_corr = dThetadBg() * dbg;
  GyroErrors dk = GyroErrors::Zero();
  if (params_.gyro_errors) {
    dk = gyro_errors - gyro_errors_lin_;
    dp_c += dPdK() * dk;
    dv_c += dVdK() * dk;
    th_corr += dThetadK() * dk;
  }
  // Coriolis position term of the preintegrated part, at the linearization attitude (held constant).
  const Eigen::Vector3d c_P = 2.0 * omega_b_.cross(dP_);

  const Eigen::Vector3d a_p =
      sj.p_w_b - si.p_w_b - si.v_w_b * T - 0.5 * g * T * T + wx * (si.v_w_b * T * T + g * T * T * T / 3.0);
  const Eigen::Vector3d a_v = sj.v_w_b - si.v_w_b - g * T + 2.0 * wx * (sj.p_w_b - si.p_w_b);
  const Eigen::Matrix3d E = so3Exp(-w * T);
  const Eigen::Matrix3d dR_c = dq_.toRotationMatrix() * so3Exp(th_corr);
  const Eigen::Matrix3d R_pred = E * Ri * dR_c;
  const Eigen::Matrix3d Rj = sj.q_w_b.toRotationMatrix();

  Residual r = Residual::Zero();
  r.segment<3>(kP) = RiT * a_p + c_P - dp_c;
  r.segment<3>(kV) = RiT * a_v - dv_c;
  r.segment<3>(kTh) = so3Log(R_pred.transpose() * Rj);
  r.segment<3>(kBg) = bj.gyro - bi.gyro;
  r.segment<3>(kBa) = bj.accel - bi.accel;
  if (params_.use_odometer) {
    Eigen::Vector3d ds_c = ds_ + dSdBg() * dbg + dSdScale() * dsc;
    if (params_.gyro_errors) ds_c += dSdK() * dk;
    r.segment<3>(kS) = RiT * (sj.p_w_b - si.p_w_b) - ds_c;
  }
  if (jacobians == nullptr) return r;

  PreintegrationJacobians& J = *jacobians;
  J.d_r_d_pose_i.setZero();
  J.d_r_d_sb_i.setZero();
  J.d_r_d_pose_j.setZero();
  J.d_r_d_sb_j.setZero();
  J.d_r_d_odo_scale.setZero();
  J.d_r_d_gyro_errors.setZero();
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d r_th = r.segment<3>(kTh);
  const Eigen::Matrix3d Jr_inv = rightJacobianInverse(r_th);
  // r_p
  J.d_r_d_pose_i.block<3, 3>(kP, 0) = -RiT;
  J.d_r_d_pose_i.block<3, 3>(kP, 3) = skew(RiT * a_p);
  J.d_r_d_sb_i.block<3, 3>(kP, 0) = RiT * (-T * I3 + T * T * wx);
  J.d_r_d_sb_i.block<3, 3>(kP, 3) = -dPdBg();
  J.d_r_d_sb_i.block<3, 3>(kP, 6) = -dPdBa();
  J.d_r_d_pose_j.block<3, 3>(kP, 0) = RiT;
  // r_v
  J.d_r_d_pose_i.block<3, 3>(kV, 0) = -2.0 * RiT * wx;
  J.d_r_d_pose_i.block<3, 3>(kV, 3) = skew(RiT * a_v);
  J.d_r_d_sb_i.block<3, 3>(kV, 0) = -RiT;
  J.d_r_d_sb_i.block<3, 3>(kV, 3) = -dVdBg();
  J.d_r_d_sb_i.block<3, 3>(kV, 6) = -dVdBa();
  J.d_r_d_pose_j.block<3, 3>(kV, 0) = 2.0 * RiT * wx;
  J.d_r_d_sb_j.block<3, 3>(kV, 0) = RiT;
  // r_θ = Log(R̂ⱼᵀ Rⱼ), R̂ⱼ = E Rᵢ ΔR Exp(J δb_g)
  J.d_r_d_pose_i.block<3, 3>(kTh, 3) = -Jr_inv * Rj.transpose() * E * Ri;
  const Eigen::Matrix3d d_r_th_d_corr = -Jr_inv * so3Exp(r_th).transpose() * rightJacobian(th_corr);
  J.d_r_d_sb_i.block<3, 3>(kTh, 3) = d_r_th_d_corr * dThetadBg();
  J.d_r_d_pose_j.block<3, 3>(kTh, 3) = Jr_inv;
  // biases
  J.d_r_d_sb_i.block<3, 3>(kBg, 3) = -I3;
  J.d_r_d_sb_i.block<3, 3>(kBa, 6) = -I3;
  J.d_r_d_sb_j.block<3, 3>(kBg, 3) = I3;
  J.d_r_d_sb_j.block<3, 3>(kBa, 6) = I3;
  if (params_.use_odometer) {
    J.d_r_d_pose_i.block<3, 3>(kS, 0) = -RiT;
    J.d_r_d_pose_i.block<3, 3>(kS, 3) = skew(RiT * (sj.p_w_b - si.p_w_b));
    J.d_r_d_sb_i.block<3, 3>(kS, 3) = -dSdBg();
    J.d_r_d_pose_j.block<3, 3>(kS, 0) = RiT;
    J.d_r_d_odo_scale.segment<3>(kS) = -dSdScale();
  }
  if (params_.gyro_errors) {
    J.d_r_d_gyro_errors.block<3, 9>(kP, 0) = -dPdK();
    J.d_r_d_gyro_errors.block<3, 9>(kV, 0) = -dVdK();
    J.d_r_d_gyro_errors.block<3, 9>(kTh, 0) = d_r_th_d_corr * dThetadK();
    if (params_.use_odometer) J.d_r_d_gyro_errors.block<3, 9>(kS, 0) = -dSdK();
  }
  return r;
}

NavState Preintegration::predict(const NavState& si, const ImuBias& bi, double odo_scale,
                                 const GyroErrors& gyro_errors) const {
  (void)odo_scale;
  const double T = dt_sum_;
  const Eigen::Vector3d& g = params_.gravity_w;
  const Eigen::Vector3d& w = params_.earth_rate_w;
  const Eigen::Vector3d dbg = bi.gyro - bias_lin_.gyro;
  const Eigen::Vector3d dba = bi.accel - bias_lin_.accel;
  const Eigen::Matrix3d Ri = si.q_w_b.toRotationMatrix();
  Eigen::Vector3d dp_c = dp_ + dPdBg() * dbg + dPdBa() * dba;
  Eigen::Vector3d dv_c = dv_ + dVdBg() * dbg + dVdBa() * dba;
  Eigen::Vector3d th_corr = dThetadBg() * dbg;
  if (params_.gyro_errors) {
    const GyroErrors dk = gyro_errors - gyro_errors_lin_;
    dp_c += dPdK() * dk;
    dv_c += dVdK() * dk;
    th_corr += dThetadK() * dk;
  }
  const Eigen::Vector3d c_P = 2.0 * omega_b_.cross(dP_);
  NavState sj;
  sj.t = t_end_;
  sj.p_w_b = si.p_w_b + si.v_w_b * T + 0.5 * g * T * T - w.cross(si.v_w_b * T * T + g * T * T * T / 3.0) +
             Ri * (dp_c - c_P);
  sj.v_w_b = si.v_w_b + g * T - 2.0 * w.cross(sj.p_w_b - si.p_w_b) + Ri * dv_c;
  sj.q_w_b = Eigen::Quaterniond(so3Exp(-w * T) * Ri * dq_.toRotationMatrix() * so3Exp(th_corr));
  sj.q_w_b.normalize();
  return sj;
}

}  // namespace gvins
