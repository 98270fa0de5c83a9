#pragma once
/// GNSS/INS initialization (IC-GVINS paper §III-B): zero-velocity detection over each GNSS second gives roll,
/// pitch and gyro bias while static; once the GNSS antenna moves faster than a threshold, heading comes from
/// the GNSS displacement. A moving start is allowed: velocity is taken from GNSS (never forced to zero, unlike
/// the public IC-GVINS). The result seeds the first node; the window's GNSS/INS optimization then refines
/// attitude and biases.
///
/// Start from rest (init.at_last_static): the first node is placed at the last GNSS epoch known to be at rest
/// (the end of the older of two consecutive static seconds), with zero velocity, so that the window holds the
/// whole start-up acceleration, which is what makes heading observable on a slow vehicle. Its heading is the
/// displacement heading of the first fast-enough epoch carried back to the static epoch with the gyro.
///
/// GNSS checks (doc/gins_estimator.md, "Initialization"): every fix must agree with the constant-velocity
/// extrapolation of the two accepted fixes before it (consecutiveFixChi2); one that does not is refused and
/// counted. Two refusals in a row mean the accepted history itself holds the outlier: it is dropped and the
/// state machine starts again from the newest fix. Heading is taken only after init.min_moving_epochs
/// consecutive fast-enough intervals, each ending in an accepted fix; the initial state is then computed from
/// the first of them (at its end, or at the static epoch before it), so the wait costs no accuracy.

#include <deque>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/nav_state.h"
#include "gvins/estimator/gins_config.h"
#include "gvins/estimator/gnss_consistency.h"
#include "gvins/estimator/initial_prior.h"
#include "gvins/estimator/imu_interpolation.h"
#include "gvins/estimator/zero_velocity_detector.h"

namespace gvins {

/// What the estimator is doing, and before initialization which condition it waits for.
enum class GinsStatus {
  kWaitingForGnss,    ///< no valid GNSS fix yet (or only one)
  kWaitingForStatic,  ///< init.min_static_s of static IMU data not yet seen
  kWaitingForMotion,  ///< GNSS displacement below init.min_speed_m_per_s
  kRunning,           ///< initialized: INS output available
};

/// Human-readable status ("waiting: no GNSS", ...).
std::string toString(GinsStatus s);

/// The initial node found by the initializer.
struct GinsInitialState {
  NavState state;        ///< at state.t (the decision epoch, or the last static epoch), IMU centre, w frame
  ImuBias bias;
  InitialPrior prior;
  bool had_static = false;
  bool at_static_epoch = false;  ///< state.t is the last static epoch (zero velocity), before `decision_t`
  TimeNs decision_t = 0;         ///< the GNSS epoch at which the initializer decided (>= state.t)
};

/// Initialization state machine, fed once per valid GNSS epoch.
class GinsInitializer {
 public:
  explicit GinsInitializer(const GinsConfig& config) : config_(config) {}

  /// One valid GNSS epoch: antenna position in w (m) and its σ (m), the frame, the IMU buffer covering the last
  /// epoch interval (and, for a start from rest, everything since the last static epoch, at most
  /// init.max_backtrack_s). Returns the initial state when all conditions hold; its time is either `t` or,
  /// when at_static_epoch, an earlier GNSS epoch the caller has seen. See lastFixRejected / restarted.
  std::optional<GinsInitialState> addEpoch(TimeNs t, const Eigen::Vector3d& p_ant_w, const Eigen::Vector3d& std_w,
                                           const std::optional<Eigen::Vector3d>& v_ant_w, const LocalFrame& frame,
                                           const ImuBuffer& imu);
  GinsStatus status() const { return status_; }
  /// The fix of the latest addEpoch was refused as inconsistent with its predecessors.
  bool lastFixRejected() const { return last_rejected_; }
  /// The latest addEpoch dropped the accepted history (fixes before `t` are no longer trusted).
  bool restarted() const { return last_restarted_; }
  /// Fixes refused so far.
  int rejectedFixes() const { return rejected_; }

 private:
  GinsConfig config_;
  GinsStatus status_ = GinsStatus::kWaitingForGnss;
  std::optional<GnssPoint> last_;  ///< the previous accepted epoch
  double static_time_ = 0.0;
  bool had_static_ = false;
  double roll_ = 0.0, pitch_ = 0.0;
  Eigen::Vector3d static_mean_gyro_ = Eigen::Vector3d::Zero();
  std::optional<ZeroVelocityResult> candidate_;  ///< the newest static window (used once a newer one exists)
  int candidate_samples_ = 0;
  /// The windows of the current static run taken so far (all but the newest), averaged: roll, pitch and the gyro
  /// bias come from the whole run, not from one window, and the spread of the rates gives the σ of the bias.
  struct StaticAverage {
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();   ///< Σ mean rate × samples
    Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();  ///< Σ mean specific force × samples
    Eigen::Vector3d gyro_var_sum = Eigen::Vector3d::Zero();  ///< Σ per-sample rate variance × samples
    long samples = 0;
    void add(const ZeroVelocityResult& w, int n);
    Eigen::Vector3d meanGyro() const { return gyro_sum / static_cast<double>(samples); }
    Eigen::Vector3d meanAccel() const { return accel_sum / static_cast<double>(samples); }
    /// σ of meanGyro per axis (rad/s), from the per-sample spread (white noise and vibration).
    Eigen::Vector3d meanGyroStd() const {
      return (gyro_var_sum / static_cast<double>(samples)).cwiseSqrt() / std::sqrt(static_cast<double>(samples));
    }
  };
  StaticAverage static_average_;
  Eigen::Vector3d static_mean_gyro_std_ = Eigen::Vector3d::Zero();  ///< σ of static_mean_gyro_ (rad/s)
  int static_run_ = 0;                           ///< consecutive static epoch intervals up to the newest epoch
  std::optional<std::pair<TimeNs, Eigen::Vector3d>> static_epoch_;  ///< last epoch at rest and its antenna position
  /// The first fast interval of the current moving run: what the initial state is computed from.
  struct MovingInterval {
    TimeNs t_prev = 0, t = 0;
    Eigen::Vector3d p_prev = Eigen::Vector3d::Zero(), p_ant_w = Eigen::Vector3d::Zero();
    Eigen::Vector3d std_prev = Eigen::Vector3d::Zero(), std_w = Eigen::Vector3d::Zero();  ///< the fixes' σ (m)
    std::optional<Eigen::Vector3d> v_ant_w;
  };
  std::optional<MovingInterval> first_moving_;
  std::deque<GnssPoint> accepted_;  ///< the newest accepted fixes (for the consecutive-fix test)
  int moving_run_ = 0;              ///< consecutive fast-enough intervals up to the newest epoch
  int consecutive_rejections_ = 0;
  int rejected_ = 0;
  bool last_rejected_ = false;
  bool last_restarted_ = false;

  /// Applies the consecutive-fix test; false when the fix is refused (may restart the state machine).
  bool acceptFix(const GnssPoint& fix);
  void restart();

  /// The initial state from the moving interval `m` (at m.t, or at the last static epoch before it).
  std::optional<GinsInitialState> initializeFromMotion(const MovingInterval& m, TimeNs decision_t,
                                                       const LocalFrame& frame, const ImuBuffer& imu);
  /// σ of the displacement heading of `m` (rad): the fixes' σ across the displacement over its length, and
  /// init.heading_std_deg for what they do not explain.
  double headingStd(const MovingInterval& m) const;
  /// Prior σ of the gyro bias after a static period (rad/s): the averaging's σ and the Earth rate's horizontal
  /// part, removed with a heading of σ `heading_std`.
  double staticGyroBiasStd(double latitude, double heading_std) const;
  /// roll_, pitch_, static_mean_gyro_ and its σ from one static window of `n` samples or from static_average_.
  void takeStatic(const ZeroVelocityResult& w, int n);
  void takeStaticAverage();
  std::optional<GinsInitialState> initializeAtStaticEpoch(TimeNs t, double yaw_mid, double yaw_std, TimeNs t_mid,
                                                          const LocalFrame& frame, const ImuBuffer& imu) const;
};

}  // namespace gvins
