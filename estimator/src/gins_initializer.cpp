#include "gvins/estimator/gins_initializer.h"

#include <cmath>

#include "gvins/common/earth.h"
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
  if (!last_ || t <= last_->t) {
    last_ = GnssPoint{t, p_ant_w, std_w};
    status_ = GinsStatus::kWaitingForGnss;
    return std::nullopt;
  }
  const TimeNs t_prev = last_->t;
  const Eigen::Vector3d p_prev = last_->p_w;
  const Eigen::Vector3d std_prev = last_->std_w;
  last_ = GnssPoint{t, p_ant_w, std_w};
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
    // attitude is taken from the windows before it (lagged by one, averaged over the run), or from the only one
    // there is. A candidate left from an earlier run is not taken: it ended that run, so it may hold the onset.
    if (static_run_ == 1) {
      static_average_ = StaticAverage{};
    } else if (candidate_) {
      static_average_.add(*candidate_, candidate_samples_);
      takeStaticAverage();
    }
    candidate_ = zv;
    candidate_samples_ = static_cast<int>(interval->samples.size());
    if (!had_static_) takeStatic(zv, candidate_samples_);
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
  if (++moving_run_ == 1) first_moving_ = MovingInterval{t_prev, t, p_prev, p_ant_w, std_prev, std_w, v_ant_w};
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
    std::optional<GinsInitialState> init = initializeAtStaticEpoch(t, yaw_mid, headingStd(m), t_mid, frame, imu);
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
  const double att_level = (had_static_ ? 0.5 : 2.0) * kDegToRad;
  const double heading_std = headingStd(m);
  init.prior.att_std = Eigen::Vector3d(att_level, att_level, heading_std);
  init.prior.pos_std = Eigen::Vector3d::Constant(0.5);
  init.prior.vel_std = Eigen::Vector3d::Constant(v_ant_w ? 0.1 : 0.5);
  init.prior.gyro_bias_std = Eigen::Vector3d::Constant(
      had_static_ ? staticGyroBiasStd(lat, heading_std) : config_.bias_bound_gyro_rad_per_s);
  init.prior.accel_bias_std = Eigen::Vector3d::Constant(config_.init_accel_bias_std_m_per_s2);
  status_ = GinsStatus::kRunning;
  return init;
}

void GinsInitializer::StaticAverage::add(const ZeroVelocityResult& w, int n) {
  gyro_sum += w.mean_gyro * n;
  accel_sum += w.mean_accel * n;
  gyro_var_sum += w.gyro_std.cwiseAbs2() * n;
  samples += n;
}

void GinsInitializer::takeStatic(const ZeroVelocityResult& w, int n) {
  had_static_ = true;
  roll_ = w.roll;
  pitch_ = w.pitch;
  static_mean_gyro_ = w.mean_gyro;
  static_mean_gyro_std_ = w.gyro_std / std::sqrt(static_cast<double>(std::max(n, 1)));
}

void GinsInitializer::takeStaticAverage() {
  // At rest the accelerometer reads f = -R_n_b^T g^n: roll and pitch as in detectZeroVelocity, from the mean.
  const Eigen::Vector3d f = static_average_.meanAccel();
  had_static_ = true;
  roll_ = std::atan2(-f.y(), -f.z());
  pitch_ = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  static_mean_gyro_ = static_average_.meanGyro();
  static_mean_gyro_std_ = static_average_.meanGyroStd();
}

double GinsInitializer::staticGyroBiasStd(double latitude, double heading_std) const {
  return std::hypot(static_mean_gyro_std_.maxCoeff(), wgs84::kOmegaIe * std::cos(latitude) * heading_std);
}

double GinsInitializer::headingStd(const MovingInterval& m) const {
  // The heading error is the displacement's error across its direction over its length. The two fixes' errors
  // are taken as independent (their correlated part cancels in the difference, so this errs on the safe side).
  const Eigen::Vector2d d = (m.p_ant_w - m.p_prev).head<2>();
  const Eigen::Vector2d across(-d.y(), d.x());
  const Eigen::Vector2d u = across / across.norm();
  const Eigen::Vector2d var = m.std_prev.head<2>().cwiseAbs2() + m.std_w.head<2>().cwiseAbs2();
  const double across_std = std::sqrt(u.cwiseAbs2().dot(var));
  return std::hypot(across_std / d.norm(), config_.init_heading_std_rad);
}

std::optional<GinsInitialState> GinsInitializer::initializeAtStaticEpoch(TimeNs t, double yaw_mid, double yaw_std,
                                                                         TimeNs t_mid,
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
  init.prior.att_std = Eigen::Vector3d(att_level, att_level, yaw_std);
  init.prior.pos_std = Eigen::Vector3d::Constant(0.5);
  init.prior.vel_std = Eigen::Vector3d::Constant(kStaticVelocityStd);
  init.prior.gyro_bias_std = Eigen::Vector3d::Constant(staticGyroBiasStd(lat, yaw_std));
  init.prior.accel_bias_std = Eigen::Vector3d::Constant(config_.init_accel_bias_std_m_per_s2);
  return init;
}

}  // namespace gvins
