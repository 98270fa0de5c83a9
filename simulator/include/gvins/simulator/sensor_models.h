#pragma once
/// Sensor models: exact Earth-aware IMU increments from the truth, the IMU error model, GNSS-RTK and the wheel
/// odometer. Each model owns its own seeded random stream(s), so one sensor's settings never shift another's noise.

#include <vector>

#include <Eigen/Core>

#include "gvins/common/measurements.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim {

/// Exact increments over (t0, t1] (s since start): dtheta = ∫ ω_ib^b dt (the integrated gyro rate, as a real
/// delta-angle output; the mechanization applies the coning correction) and dvel = ∫ f^b dt, both by 4-point
/// Gauss-Legendre quadrature on `subintervals` equal pieces of every stretch between the truth's breakpoints
/// (TruthTrajectory::breakpoints: where a derivative jumps, so every panel integrates a smooth function); dvel uses ∫
/// f^b = [v^b] + ∫ (ω_eb^b×v^b + R_b_n (2ω_ie^n×v^n − g^n)) dt, so no acceleration is differentiated.
void exactImuIncrement(const TruthTrajectory& truth, double t0, double t1, Eigen::Vector3d* dtheta,
                       Eigen::Vector3d* dvel, int subintervals = 1);

/// The IMU error model of one unit (per axis): white noise, Gauss-Markov bias instability (exact
/// discretization), bias random walk, turn-on bias, scale factor, misalignment, g-sensitivity, saturation and
/// quantization with carried residual. Constant terms are drawn at construction from stream "imu.constants",
/// the per-sample terms from "imu.noise" (18 normals per sample, always, so changing one term keeps the others).
class ImuErrorModel {
 public:
  ImuErrorModel(const ImuErrorProfile& profile, double dt, uint64_t seed);
  /// Corrupts one sample's true increments (rad, m/s) and advances the bias processes by dt.
  void apply(const Eigen::Vector3d& dtheta_true, const Eigen::Vector3d& dvel_true, Eigen::Vector3d* dtheta,
             Eigen::Vector3d* dvel);
  /// Total bias in use for the next sample: gyro (rad/s), accel (m/s^2).
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_total_; }
  const Eigen::Vector3d& accelBias() const { return accel_bias_total_; }
  /// Scale factor errors (unitless) of gyro and accel.
  Eigen::Vector3d gyroScale() const { return gyro_matrix_.diagonal().array() - 1.0; }
  Eigen::Vector3d accelScale() const { return accel_matrix_.diagonal().array() - 1.0; }
  /// The full sensor matrices (I + scale + misalignment), measured = M * true.
  const Eigen::Matrix3d& gyroMatrix() const { return gyro_matrix_; }
  const Eigen::Matrix3d& accelMatrix() const { return accel_matrix_; }

 private:
  void updateTotals();

  ImuErrorProfile p_;
  double dt_;
  RandomStream noise_;
  Eigen::Matrix3d gyro_matrix_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d accel_matrix_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gyro_g_sens_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_turn_on_ = Eigen::Vector3d::Zero(), accel_turn_on_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_gm_ = Eigen::Vector3d::Zero(), accel_gm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_rw_ = Eigen::Vector3d::Zero(), accel_rw_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_total_ = Eigen::Vector3d::Zero(), accel_bias_total_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_residual_ = Eigen::Vector3d::Zero(), accel_residual_ = Eigen::Vector3d::Zero();
};

/// The true IMU error at one time (for truth_imu_err.txt and bias scoring).
struct ImuErrorTruth {
  TimeNs t = 0;
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   ///< rad/s
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< m/s^2
  Eigen::Vector3d gyro_scale = Eigen::Vector3d::Zero();  ///< unitless
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Zero();
};

/// GNSS truth per epoch, including epochs not output (state none).
struct GnssEpochTruth {
  TimeNs t = 0;
  GnssFixState state = GnssFixState::kFixed;
  Eigen::Vector3d error_ned = Eigen::Vector3d::Zero();  ///< m, reported minus true antenna position
  bool jump = false;                                    ///< a wrong fix (jump) with small reported σ
};

/// The GNSS error process alone (no truth needed): fix state from the schedule, Gauss-Markov + white error per
/// fix state (all three GM processes always advance, 12 normals per epoch), the reported σ and the faults.
class GnssErrorModel {
 public:
  GnssErrorModel(const GnssConfig& config, uint64_t seed);
  /// The next epoch at `rel_time` (s since the scenario start; epochs 1/rate apart). Returns the truth record
  /// (state, error) and the reported σ (NED, m).
  GnssEpochTruth next(double rel_time, Eigen::Vector3d* reported_std);

 private:
  GnssConfig g_;
  RandomStream rng_;
  Eigen::Vector3d gm_[3];
};

/// The fix of a GNSS epoch whose state is not none: the antenna position from the truth at the epoch plus the
/// epoch's error, the reported σ. simulateGnss makes every fix so; the streamed simulation asks the truth only when
/// the fix is read, so that it does not run ahead through an outage.
GnssFix gnssFix(const Scenario& sc, const TruthState& truth, const GnssEpochTruth& epoch,
                const Eigen::Vector3d& reported_std);

/// The time (s since the start) of the truth state at GPS time t: TruthTrajectory::atTime's, clamped to the data.
double truthTimeOf(const TruthTrajectory& truth, TimeNs t);

/// The GPS time of the first GNSS epoch (at or after the start; after the first IMU sample) and the epoch step.
TimeNs firstGnssEpoch(const Scenario& sc, TimeNs start, TimeNs* step);

/// GNSS-RTK epochs at integer GPS seconds over the truth, with fix states, correlated errors and faults.
/// Stream "gnss". Returns the output fixes (state none omitted) and the per-epoch truth.
void simulateGnss(const Scenario& sc, const TruthTrajectory& truth, std::vector<GnssFix>* fixes,
                  std::vector<GnssEpochTruth>* epochs);

/// The odometer's true speed: forward component of the velocity of the odometer point, (v^b + ω_eb^b × lever)_x.
double trueOdometerSpeed(const TruthState& s, const Eigen::Vector3d& lever_b);

/// The wheel odometer's error process (stream "odometer": the scale error and its drift drawn first, then two
/// normals per sample), one sample at a time at the true instants; simulateOdometer is this at every time.
class OdometerModel {
 public:
  /// `dt`: the sampling interval (the IMU's when the odometer rides in imu.txt, else its own).
  OdometerModel(const Scenario& sc, double dt);
  /// The reading at the truth `s`.
  double next(const TruthState& s);

 private:
  const OdometerConfig& o_;
  Eigen::Vector3d lever_;
  RandomStream rng_;
  double scale0_, drift_, phi_, q_;
};

/// Wheel odometer at its rate (or at the given IMU times when in_imu). Stream "odometer".
std::vector<OdometerSample> simulateOdometer(const Scenario& sc, const TruthTrajectory& truth,
                                             const std::vector<TimeNs>& imu_times);

}  // namespace gvins::sim
