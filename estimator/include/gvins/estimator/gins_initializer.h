#pragma once
/// GNSS/INS initialization (IC-GVINS paper §III-B): zero-velocity detection over each GNSS second gives roll,
/// pitch and gyro bias while static; once the GNSS antenna moves faster than a threshold, heading comes from
/// the GNSS displacement. A moving start is allowed: velocity is taken from GNSS (never forced to zero, unlike
/// the public IC-GVINS). The result seeds the first node; the window's GNSS/INS optimization then refines
/// attitude and biases.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/nav_state.h"
#include "gvins/estimator/gins_config.h"
#include "gvins/estimator/gins_window.h"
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
  NavState state;        ///< at the GNSS epoch time, IMU centre, w frame
  ImuBias bias;
  InitialPrior prior;
  bool had_static = false;
};

/// Initialization state machine, fed once per valid GNSS epoch.
class GinsInitializer {
 public:
  explicit GinsInitializer(const GinsConfig& config) : config_(config) {}

  /// One valid GNSS epoch: antenna position in w (m) and σ, the frame, the IMU buffer covering the last
  /// epoch interval. Returns the initial state when all conditions hold.
  std::optional<GinsInitialState> addEpoch(TimeNs t, const Eigen::Vector3d& p_ant_w,
                                           const std::optional<Eigen::Vector3d>& v_ant_w, const LocalFrame& frame,
                                           const ImuBuffer& imu);
  GinsStatus status() const { return status_; }

 private:
  GinsConfig config_;
  GinsStatus status_ = GinsStatus::kWaitingForGnss;
  std::optional<std::pair<TimeNs, Eigen::Vector3d>> last_;
  double static_time_ = 0.0;
  bool had_static_ = false;
  double roll_ = 0.0, pitch_ = 0.0;
  Eigen::Vector3d static_mean_gyro_ = Eigen::Vector3d::Zero();
  std::optional<ZeroVelocityResult> candidate_;  ///< the newest static window (used once a newer one exists)
};

}  // namespace gvins
