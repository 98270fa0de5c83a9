#pragma once
/// Earth-rotation-aware IMU preintegration with an optional wheel-odometer term (IC-GVINS paper eq. 4;
/// refined preintegration of Tang et al., "Exploring the accuracy potential of IMU preintegration in factor
/// graph optimization", IEEE Sensors J. 2022; odometer term as in OB_GINS, github.com/i2Nav-WHU/OB_GINS).
/// One implementation: Earth rotation off means earth_rate_w = 0, odometer off means no Δs rows.
/// Derivation and the approximations made: doc/preintegration.md.
///
/// World frame w (local NED, Earth-fixed), kinematics between nodes i (start) and j (end), Δt = t_j − t_i:
///   ṗ = v,  v̇ = R f + g − 2 ω×v,  Ṙ = R [ω_ib×] − [ω×] R,   ω = ω_ie^w (constant), g = g^w (constant).
/// Hence exactly R_j = Exp(−ω Δt) R_i ΔR, and v_j − v_i = R_i Δv + g Δt − 2 ω×(p_j − p_i), and to first order
/// in ω: p_j − p_i = v_i Δt + ½ g Δt² + R_i Δp − 2 ω×(v_i Δt²/2 + g Δt³/6 + R_i ΔP), where Δv, Δp are the body
/// increments rotated by Exp(−ω_b Δτ) ΔR(τ), ω_b = R_iᵀ ω at the linearization attitude, and ΔP = ∫Δp dτ.
/// Odometer: p_j − p_i = R_i Δs with Δs = ∫ Exp(−ω_b τ) ΔR (f ((1 + s) v_odo − fᵀ(ω × d)) − ω × l_nhc) dτ,
/// f = R_b_v e_x the vehicle forward axis, l_nhc the point with zero lateral/vertical velocity (non-holonomic
/// constraint, up to the odometer noise), d = l_odo − l_nhc (zero when both are the same point).
///
/// Error state of the preintegration (19): [δΔp, δΔv, δΔθ, δb_g, δb_a, δΔs, δs_odo]; residual rows (15 or 18):
/// [r_p, r_v, r_θ, r_bg, r_ba, (r_s)].
///
/// Gyro scale factor and misalignment (optional, PreintegrationParams::gyro_errors): the gyro measures
/// φ_meas = (I + K) φ_true + b_g dt with K a small constant 3×3 matrix (scale factors on the diagonal, axis
/// misalignments off it), so φ_true ≈ (I − K)(φ_meas − b_g dt) to first order in K. The increments are integrated
/// with a linearization K₀ and corrected to first order in δK = K − K₀ (9 parameters, row-major), like the biases.
/// Unmodelled, K makes an attitude error proportional to the rotation, coherent over a turn; an inflated noise
/// cannot stand for it (doc/gins_estimator.md, consistency).

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/measurements.h"
#include "gvins/common/nav_state.h"
#include "gvins/common/imu_noise_model.h"

namespace gvins {

/// Wheel-odometer calibration and noise.
struct OdometerParams {
  Eigen::Vector3d lever_b = Eigen::Vector3d::Zero();       ///< point whose forward speed is measured, body FRD (m)
  /// Point with zero lateral and vertical velocity (non-holonomic constraint), body FRD (m). On a real vehicle
  /// the odometer wheels' axle, i.e. lever_b; absent: lever_b.
  std::optional<Eigen::Vector3d> nhc_lever_b;
  Eigen::Matrix3d R_b_v = Eigen::Matrix3d::Identity();     ///< vehicle frame (forward-right-down) to body
  /// White-noise density of the vehicle-frame velocity [forward, lateral, vertical] (m/s/√Hz, i.e. the
  /// displacement σ in m after 1 s). Lateral and vertical encode the non-holonomic constraint.
  Eigen::Vector3d velocity_noise = Eigen::Vector3d(0.05, 0.05, 0.05);
};

/// Everything a preintegration needs besides the IMU samples.
struct PreintegrationParams {
  ImuNoiseModel noise;                                     ///< assumed IMU noise (SI)
  Eigen::Vector3d gravity_w = Eigen::Vector3d(0, 0, 9.8);  ///< gravity vector in w (m/s^2), held constant
  /// Earth rotation rate in w (rad/s): LocalFrame::earthRateW() of the TRUE origin, or zero to switch the
  /// Earth-rotation terms off.
  Eigen::Vector3d earth_rate_w = Eigen::Vector3d::Zero();
  bool use_odometer = false;                               ///< adds the Δs term and residual rows 15..17
  OdometerParams odometer;
  /// Corrects the gyro increments by K (file comment) and gives the Jacobians for it (the factor gets a 9-vector
  /// block). Off: K is zero and not estimated, bit-identical to a preintegration without the option.
  bool gyro_errors = false;
};

/// The gyro error matrix K (scale factors and misalignment, see the file comment) as 9 numbers, row-major.
using GyroErrors = Eigen::Matrix<double, 9, 1>;
/// K from its 9 row-major numbers.
Eigen::Matrix3d gyroErrorMatrix(const GyroErrors& k);

/// Tangent-space Jacobians of the (unwhitened) residual, 18 rows (rows 15..17 zero without odometer).
/// Pose tangent [δp, δθ]; speed-bias block [v, b_g, b_a] (additive).
struct PreintegrationJacobians {
  Eigen::Matrix<double, 18, 6> d_r_d_pose_i;
  Eigen::Matrix<double, 18, 9> d_r_d_sb_i;
  Eigen::Matrix<double, 18, 6> d_r_d_pose_j;
  Eigen::Matrix<double, 18, 9> d_r_d_sb_j;
  Eigen::Matrix<double, 18, 1> d_r_d_odo_scale;
  Eigen::Matrix<double, 18, 9> d_r_d_gyro_errors;  ///< zero unless params().gyro_errors
};

/// Preintegrated IMU (and odometer) increments between two time nodes.
class Preintegration {
 public:
  static constexpr int kErrorSize = 19;
  using ErrorMatrix = Eigen::Matrix<double, kErrorSize, kErrorSize>;
  using Residual = Eigen::Matrix<double, 18, 1>;

  /// Starts an interval at state `start` (its attitude fixes ω_b = R_iᵀ ω) with linearization biases `bias`
  /// and odometer scale factor `odo_scale`. `previous` is the IMU sample ending at start.t, used only for the
  /// coning and sculling corrections of the first sample (may be null).
  /// `gyro_errors` is the linearization K₀ (used only with params.gyro_errors).
  Preintegration(const PreintegrationParams& params, const NavState& start, const ImuBias& bias,
                 double odo_scale = 0.0, const ImuSample* previous = nullptr,
                 const GyroErrors& gyro_errors = GyroErrors::Zero());

  /// Adds one IMU sample (must start where the last one ended: sample.t − dt == end time within 1 µs).
  /// `odometer_speed` is the forward wheel speed (m/s) over the sample; required when use_odometer.
  void integrate(const ImuSample& sample, std::optional<double> odometer_speed = std::nullopt);

  /// Adds independent variance to the error state (e.g. for an interval bridged over an IMU gap whose
  /// increments are uncertain): variance of [δΔp, δΔv, δΔθ] per axis (m², (m/s)², rad²), at the current end of
  /// the interval, i.e. after the samples integrated so far. Kept through re-integration at the same place: the
  /// samples integrated afterwards propagate it like the IMU noise (a merged interval, doc/observation_frames.md).
  void addUncertainty(double var_p, double var_v, double var_theta);

  /// Re-integrates all stored samples with new linearization biases, scale and start attitude.
  void reintegrate(const ImuBias& bias, double odo_scale, const Eigen::Quaterniond& q_w_b_start,
                   const GyroErrors& gyro_errors = GyroErrors::Zero());

  /// Merges two consecutive intervals (first ends where second starts) into one, as when the node between them
  /// is removed (an observation frame's node, doc/observation_frames.md). The result is the preintegration built
  /// directly from `first`'s linearization point (start state, biases, odometer scale, parameters with gravity at
  /// the start, previous sample) over the samples of both, the two parts of a sample split at the joint joined
  /// back into it (joinImuSplit), with every addUncertainty term at the same sample as before (a term at the joint
  /// goes after the joined sample): bit for bit what integrate() and addUncertainty() give when called in that
  /// order. The odometer term is kept when both intervals have it. Nothing when that cannot be exact: the
  /// intervals are not contiguous, second is empty, a part at the joint was cut at both ends (joinImuSplit), or the
  /// two parts of a split sample carry different odometer speeds.
  static std::optional<Preintegration> merge(const Preintegration& first, const Preintegration& second);

  /// One addUncertainty() term: variances [p, v, θ] added after the first `after_samples` samples.
  struct AddedVariance {
    size_t after_samples = 0;
    Eigen::Vector3d variance = Eigen::Vector3d::Zero();
  };
  /// The addUncertainty() terms in order; calls at the same place are summed (in call order) into one.
  const std::vector<AddedVariance>& addedVariances() const { return added_; }
  /// The odometer speed integrate() was given with each sample (0 where none was given).
  const std::vector<double>& odometerSpeeds() const { return odometer_speeds_; }

  /// Unwhitened residual (see file comment) for node states i and j; fills tangent Jacobians when asked.
  /// `gyro_errors` is the current estimate of K (ignored without params().gyro_errors).
  Residual residual(const NavState& state_i, const ImuBias& bias_i, const NavState& state_j, const ImuBias& bias_j,
                    double odo_scale, PreintegrationJacobians* jacobians = nullptr,
                    const GyroErrors& gyro_errors = GyroErrors::Zero()) const;

  /// The state at the end of the interval predicted from state_i and bias_i (first-order bias correction).
  NavState predict(const NavState& state_i, const ImuBias& bias_i, double odo_scale = 0.0,
                   const GyroErrors& gyro_errors = GyroErrors::Zero()) const;

  /// Number of residual rows: 15, or 18 with odometer.
  int residualSize() const { return params_.use_odometer ? 18 : 15; }
  /// Upper-triangular-free square root of the inverse residual covariance: r_whitened = sqrtInformation() r.
  Eigen::MatrixXd sqrtInformation() const;
  /// Covariance of the error state (19×19); rows/cols 18 (odo scale) carry no noise.
  const ErrorMatrix& covariance() const { return covariance_; }
  /// Residual covariance (residualSize() square).
  Eigen::MatrixXd residualCovariance() const;

  double deltaTime() const { return dt_sum_; }               ///< s
  TimeNs startTime() const { return t_start_; }
  TimeNs endTime() const { return t_end_; }
  const Eigen::Vector3d& deltaP() const { return dp_; }       ///< m, frame b_i (Earth-rotation compensated)
  const Eigen::Vector3d& deltaV() const { return dv_; }       ///< m/s, frame b_i
  const Eigen::Quaterniond& deltaQ() const { return dq_; }    ///< body rotation b_i → b_j
  const Eigen::Vector3d& deltaS() const { return ds_; }       ///< odometer displacement (m), frame b_i
  const ImuBias& linearizationBias() const { return bias_lin_; }
  double linearizationOdoScale() const { return odo_scale_lin_; }
  const GyroErrors& linearizationGyroErrors() const { return gyro_errors_lin_; }
  const PreintegrationParams& params() const { return params_; }
  const std::vector<ImuSample>& samples() const { return samples_; }
  /// The last integrated sample (for the coning correction of the next interval), or null.
  const ImuSample* lastSample() const { return samples_.empty() ? previous_ptr() : &samples_.back(); }
  /// Bias Jacobians of the increments (first-order correction), rows of Δp, Δv, Δθ, Δs.
  Eigen::Matrix<double, 3, 3> dPdBg() const { return jac_.block<3, 3>(0, 0); }
  Eigen::Matrix<double, 3, 3> dPdBa() const { return jac_.block<3, 3>(0, 3); }
  Eigen::Matrix<double, 3, 3> dVdBg() const { return jac_.block<3, 3>(3, 0); }
  Eigen::Matrix<double, 3, 3> dVdBa() const { return jac_.block<3, 3>(3, 3); }
  Eigen::Matrix<double, 3, 3> dThetadBg() const { return jac_.block<3, 3>(6, 0); }
  Eigen::Matrix<double, 3, 3> dSdBg() const { return jac_.block<3, 3>(15, 0); }
  Eigen::Matrix<double, 3, 1> dSdScale() const { return jac_.block<3, 1>(15, 6); }
  /// Jacobians of the increments by the gyro error matrix K (9 row-major columns; zero without the option).
  Eigen::Matrix<double, 3, 9> dPdK() const { return jac_k_.block<3, 9>(0, 0); }
  Eigen::Matrix<double, 3, 9> dVdK() const { return jac_k_.block<3, 9>(3, 0); }
  Eigen::Matrix<double, 3, 9> dThetadK() const { return jac_k_.block<3, 9>(6, 0); }
  Eigen::Matrix<double, 3, 9> dSdK() const { return jac_k_.block<3, 9>(15, 0); }

 private:
  void resetIncrements();
  void propagate(const ImuSample& sample, double odometer_speed);
  /// The sample's rotation increment with the linearization bias (and K₀) removed.
  Eigen::Vector3d compensatedRotation(const ImuSample& sample) const;
  void addVarianceToCovariance(const Eigen::Vector3d& variance);
  const ImuSample* previous_ptr() const { return previous_ ? &*previous_ : nullptr; }

  PreintegrationParams params_;
  NavState start_;
  ImuBias bias_lin_;
  double odo_scale_lin_ = 0.0;
  GyroErrors gyro_errors_lin_ = GyroErrors::Zero();
  Eigen::Matrix3d gyro_correction_ = Eigen::Matrix3d::Identity();  ///< I − K₀
  std::optional<ImuSample> previous_;
  std::vector<ImuSample> samples_;
  std::vector<double> odometer_speeds_;
  Eigen::Vector3d omega_b_ = Eigen::Vector3d::Zero();  ///< R_iᵀ ω_ie^w at the linearization attitude

  TimeNs t_start_ = 0;
  TimeNs t_end_ = 0;
  double dt_sum_ = 0.0;
  Eigen::Vector3d dp_, dv_, ds_, dP_;                   ///< ΔP = ∫Δp dτ (m s), for the Coriolis position term
  Eigen::Quaterniond dq_;
  Eigen::Vector3d prev_phi_, prev_u_;                   ///< bias-corrected increments of the previous sample
  ErrorMatrix covariance_;
  std::vector<AddedVariance> added_;                    ///< addUncertainty() terms, by place
  Eigen::Matrix<double, kErrorSize, 7> jac_;            ///< d(error state)/d[b_g, b_a, s_odo]
  Eigen::Matrix<double, kErrorSize, 9> jac_k_;          ///< d(error state)/d vec(K) (row-major)
};

}  // namespace gvins
