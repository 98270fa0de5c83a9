#include "gvins/estimator/gins_initializer.h"

#include <cmath>

#include "gvins/common/rotation.h"
#include "gvins/estimator/zero_velocity_detector.h"

namespace gvins {

namespace {
/// Velocity σ (m/s) of the first node when it is placed at a static epoch: the vehicle is at rest there up to
/// the vibration of a parked vehicle and the motion onset the static test lets through (a few mm/s).
constexpr double kStaticVelocityStd = 0.02;
}  // namespace

std::string toString(GinsStatus s) {
  switch (s) {
    case GinsStatus::kWaitingForGnss: return "waiting: no GNSS";
    case GinsStatus::kWaitingForStatic: return "waiting: not static long enough";
    case GinsStatus::kWaitingForMotion: return "waiting: not moving";
    case GinsStatus::kRunning: return "running";
  }
  return "unknown";
}

void GinsInitializer::restart() {
  last_.reset();
  static_time_ = 0.0;
  had_static_ = false;
  candidate_.reset();
  static_run_ = 0;
  static_epoch_.reset();
  accepted_.clear();
  moving_run_ = 0;
  consecutive_rejections_ = 0;
  status_ = GinsStatus::kWaitingForGnss;
}

bool GinsInitializer::acceptFix(const GnssPoint& fix) {
  const std::optional<double> chi2 = consecutiveFixChi2(accepted_, fix, config_.gnss_outlier_max_accel_m_per_s2);
  if (config_.gnss_outlier_rejection && chi2 && *chi2 > config_.gnss_outlier_chi2) {
    ++rejected_;
    moving_run_ = 0;
    if (++consecutive_rejections_ < 2) {
      last_rejected_ = true;
      return false;
    }
    // Two refusals in a row against the same history: the history holds the outlier (a wrong first fix, or a
    // real jump of the antenna). Start again from the newest fix, which is kept.
    restart();
    last_restarted_ = true;
  }
  consecutive_rejections_ = 0;
  accepted_.push_back(fix);
  while (accepted_.size() > 2) accepted_.pop_front();
  return true;
}

std::optional<GinsInitialState> GinsInitializer::addEpoch(TimeNs t, const Eigen::Vector3d& p_ant_w,
                                                          const Eigen::Vector3d& std_w,
                                                          const std::optional<Eigen::Vector3d>& v_ant_w,
                                                          const LocalFrame& frame, const ImuBuffer& imu) {
  last_rejected_ = false;
  last_restarted_ = false;
  if (!acceptFix(GnssPoint{t, p_ant_w, std_w})) return std::nullopt;
  if (!last_ || t <= last_->first) {
    last_ = {t, p_ant_w};
    status_ = GinsStatus::kWaitingForGnss;
    return std::nullopt;
  }
  const TimeNs t_prev = last_->first;
  const Eigen::Vector3d p_prev = last_->second;
  last_ = {t, p_ant_w};
  const std::optional<ImuInterval> interval = imu.extract(t_prev, t);
  if (!interval) {
    status_ = GinsStatus::kWaitingForGnss;  // the IMU does not cover the epoch interval yet
    return std::nullopt;
  }
  const double dt = nsToSeconds(t - t_prev);
  ZeroVelocityOptions zopt;
  zopt.gyro_std_threshold = config_.zero_velocity_gyro_std;
  zopt.accel_std_threshold = config_.zero_velocity_accel_std;
  const double lat = frame.origin().lat;
  const ZeroVelocityResult zv = detectZeroVelocity(interval->samples, zopt, lat);
  const Eigen::Vector3d dp = p_ant_w - p_prev;
  const double horizontal = dp.head<2>().norm();
  // A smooth acceleration passes the IMU-only static test (low variance); the GNSS displacement vetoes it,
  // otherwise the forward acceleration would be taken for a tilt.
  const bool gnss_still = horizontal / dt < std::min(0.05, 0.1 * config_.init_min_speed_m_per_s);
  if (zv.is_static && gnss_still) {
    moving_run_ = 0;
    static_time_ += dt;
    // Two consecutive static seconds: the epoch between them is at rest (only the newer one may hold the onset
    // of a smooth acceleration, see below).
    if (++static_run_ >= 2) static_epoch_ = {t_prev, p_prev};
    // The last static-looking window before motion may contain the onset of a smooth acceleration: the
    // attitude is taken from the window before it (lagged by one), or from the only one there is.
    if (candidate_) {
      had_static_ = true;
      roll_ = candidate_->roll;
      pitch_ = candidate_->pitch;
      static_mean_gyro_ = candidate_->mean_gyro;
    }
    candidate_ = zv;
    if (!had_static_) {
      had_static_ = true;
      roll_ = zv.roll;
      pitch_ = zv.pitch;
      static_mean_gyro_ = zv.mean_gyro;
    }
    status_ = static_time_ >= config_.init_min_static_s ? GinsStatus::kWaitingForMotion : GinsStatus::kWaitingForStatic;
    return std::nullopt;
  }
  static_run_ = 0;
  if (static_time_ < config_.init_min_static_s) {
    static_time_ = 0.0;  // the static period must be contiguous
    moving_run_ = 0;
    status_ = GinsStatus::kWaitingForStatic;
    return std::nullopt;
  }
  if (horizontal / dt < config_.init_min_speed_m_per_s) {
    moving_run_ = 0;
    status_ = GinsStatus::kWaitingForMotion;
    return std::nullopt;
  }
  // One fast interval may be a wrong fix the consecutive test could not catch yet (it needs two accepted
  // predecessors): the decision waits for init.min_moving_epochs consistent fast intervals in a row, and then
  // initializes from the first of them, as if it had been decided there.
  if (++moving_run_ == 1) first_moving_ = MovingInterval{t_prev, t, p_prev, p_ant_w, v_ant_w};
  if (moving_run_ < config_.init_min_moving_epochs) {
    status_ = GinsStatus::kWaitingForMotion;
    return std::nullopt;
  }
  return initializeFromMotion(*first_moving_, t, frame, imu);
}

std::optional<GinsInitialState> GinsInitializer::initializeFromMotion(const MovingInterval& m, TimeNs decision_t,
                                                                      const LocalFrame& frame, const ImuBuffer& imu) {
  const TimeNs t_prev = m.t_prev;
  const TimeNs t = m.t;
  const Eigen::Vector3d& p_ant_w = m.p_ant_w;
  const std::optional<Eigen::Vector3d>& v_ant_w = m.v_ant_w;
  const Eigen::Vector3d dp = m.p_ant_w - m.p_prev;
  const double horizontal = dp.head<2>().norm();
  const double dt = nsToSeconds(t - t_prev);
  const double lat = frame.origin().lat;
  const std::optional<ImuInterval> interval = imu.extract(t_prev, t);
  if (!interval) {
    moving_run_ = 0;  // the buffer no longer holds the interval: wait for a new run
    status_ = GinsStatus::kWaitingForMotion;
    return std::nullopt;
  }
  // Heading of the displacement: valid at mid-interval. Roll and pitch from the static period; without one,
  // level roll and the slope of the displacement as pitch.
  const double yaw_mid = std::atan2(dp.y(), dp.x());
  const TimeNs t_mid = t_prev + (t - t_prev) / 2;
  if (config_.init_at_last_static && had_static_ && static_epoch_ &&
      nsToSeconds(t - static_epoch_->first) <= config_.init_max_backtrack_s) {
    std::optional<GinsInitialState> init = initializeAtStaticEpoch(t, yaw_mid, t_mid, frame, imu);
    if (init) {
      init->decision_t = decision_t;
      status_ = GinsStatus::kRunning;
      return init;
    }
  }
  const double roll = had_static_ ? roll_ : 0.0;
  const double pitch = had_static_ ? pitch_ : std::atan2(-dp.z(), horizontal);
  const Eigen::Matrix3d R_mid = rotationFromEuler(Eigen::Vector3d(roll, pitch, yaw_mid));
  // Carry the attitude and velocity from mid-interval to t with the IMU of the second half (bias-free guess).
  Eigen::Matrix3d R = R_mid;
  Eigen::Vector3d v = dp / dt;
  const Eigen::Vector3d g = frame.gravityW(p_ant_w);
  Eigen::Vector3d bias_g = Eigen::Vector3d::Zero();
  if (had_static_) bias_g = static_mean_gyro_ - earthRateInBody(lat, roll, pitch, yaw_mid);
  for (const ImuSample& s : interval->samples) {
    if (s.t <= t_mid) continue;
    v += R * s.dvel + g * s.dt;
    R = R * so3Exp(s.dtheta - bias_g * s.dt);
  }
  if (v_ant_w) v = *v_ant_w;  // a GNSS velocity, when the receiver gives one, is better than the difference

  GinsInitialState init;
  init.had_static = had_static_;
  init.decision_t = decision_t;
  init.state.t = t;
  init.state.q_w_b = Eigen::Quaterniond(R).normalized();
  init.state.p_w_b = p_ant_w - R * config_.gnss_lever_b;
  init.state.v_w_b = v;
  init.bias.gyro = bias_g;
  const double gbstd = config_.imu_noise.gyro_bias_std;
  const double att_level = (had_static_ ? 0.5 : 2.0) * kDegToRad;
  init.prior.att_std = Eigen::Vector3d(att_level, att_level, config_.init_heading_std_rad);
  init.prior.pos_std = Eigen::Vector3d::Constant(0.5);
  init.prior.vel_std = Eigen::Vector3d::Constant(v_ant_w ? 0.1 : 0.5);
  init.prior.gyro_bias_std = Eigen::Vector3d::Constant(
      had_static_ ? 3.0 * gbstd : config_.bias_bound_gyro_rad_per_s);
  init.prior.accel_bias_std = Eigen::Vector3d::Constant(config_.init_accel_bias_std_m_per_s2);
  status_ = GinsStatus::kRunning;
  return init;
}

std::optional<GinsInitialState> GinsInitializer::initializeAtStaticEpoch(TimeNs t, double yaw_mid, TimeNs t_mid,
                                                                         const LocalFrame& frame,
                                                                         const ImuBuffer& imu) const {
  const TimeNs t_s = static_epoch_->first;
  const std::optional<ImuInterval> iv = imu.extract(t_s, t_mid);
  if (!iv) return std::nullopt;  // the buffer no longer reaches back to the static epoch
  const double lat = frame.origin().lat;
  // R(t_mid) = Rz(ψ) R_rp ΔR with R_rp the static roll/pitch and ΔR the gyro rotation from t_s to t_mid.
  // Left-multiplying by Rz(ψ) adds ψ to the ZYX yaw exactly, so ψ follows from the displacement heading at
  // t_mid. The gyro bias (Earth rate removed with the heading) and ψ are iterated once.
  const Eigen::Matrix3d R_rp = rotationFromEuler(Eigen::Vector3d(roll_, pitch_, 0.0));
  double psi = yaw_mid;
  Eigen::Vector3d bias_g = static_mean_gyro_ - earthRateInBody(lat, roll_, pitch_, psi);
  for (int iter = 0; iter < 2; ++iter) {
    Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
    for (const ImuSample& s : iv->samples) dR = dR * so3Exp(s.dtheta - bias_g * s.dt);
    const Eigen::Matrix3d M = R_rp * dR;
    psi = wrapToPi(yaw_mid - std::atan2(M(1, 0), M(0, 0)));
    bias_g = static_mean_gyro_ - earthRateInBody(lat, roll_, pitch_, psi);
  }
  const Eigen::Matrix3d R = rotationFromEuler(Eigen::Vector3d(roll_, pitch_, psi));

  GinsInitialState init;
  init.had_static = true;
  init.at_static_epoch = true;
  init.decision_t = t;
  init.state.t = t_s;
  init.state.q_w_b = Eigen::Quaterniond(R).normalized();
  init.state.p_w_b = static_epoch_->second - R * config_.gnss_lever_b;
  init.state.v_w_b = Eigen::Vector3d::Zero();
  init.bias.gyro = bias_g;
  const double att_level = 0.5 * kDegToRad;
  init.prior.att_std = Eigen::Vector3d(att_level, att_level, config_.init_heading_std_rad);
  init.prior.pos_std = Eigen::Vector3d::Constant(0.5);
  init.prior.vel_std = Eigen::Vector3d::Constant(kStaticVelocityStd);
  init.prior.gyro_bias_std = Eigen::Vector3d::Constant(3.0 * config_.imu_noise.gyro_bias_std);
  init.prior.accel_bias_std = Eigen::Vector3d::Constant(config_.init_accel_bias_std_m_per_s2);
  return init;
}

}  // namespace gvins
