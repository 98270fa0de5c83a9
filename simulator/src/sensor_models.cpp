#include "gvins/simulator/sensor_models.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/rotation.h"

namespace gvins::sim {

namespace {
// 4-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 7.
constexpr double kGlNodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kGlWeights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
}  // namespace

void exactImuIncrement(const TruthTrajectory& truth, double t0, double t1, Eigen::Vector3d* dtheta,
                       Eigen::Vector3d* dvel, int subintervals) {
  Eigen::Vector3d th = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  // Gauss-Legendre is exact only where the integrand is smooth: split where the truth's derivatives jump.
  std::vector<double> edges = truth.breakpoints(t0, t1);
  edges.insert(edges.begin(), t0);
  edges.push_back(t1);
  for (size_t p = 0; p + 1 < edges.size(); ++p) {
    const double piece = (edges[p + 1] - edges[p]) / subintervals;
    for (int k = 0; k < subintervals; ++k) {
      const double a = edges[p] + k * piece;
      const double half = piece / 2.0, mid = a + half;
      for (int i = 0; i < 4; ++i) {
        const TruthState s = truth.at(mid + half * kGlNodes[i]);
        th += kGlWeights[i] * half * s.omega_ib_b;
        dv += kGlWeights[i] * half * s.dvel_integrand;
      }
    }
  }
  dv += truth.at(t1).v_b - truth.at(t0).v_b;
  *dtheta = th;
  *dvel = dv;
}

ImuErrorModel::ImuErrorModel(const ImuErrorProfile& profile, double dt, uint64_t seed)
    : p_(profile), dt_(dt), noise_(seed, "imu.noise") {
  RandomStream c(seed, "imu.constants");
  // Fixed draw order so every constant keeps its value when another one changes.
  for (int i = 0; i < 3; ++i) gyro_turn_on_[i] = p_.gyro_turn_on * c.normal();
  for (int i = 0; i < 3; ++i) accel_turn_on_[i] = p_.accel_turn_on * c.normal();
  for (int i = 0; i < 3; ++i) gyro_matrix_(i, i) += p_.noise.gyro_scale_std * c.normal();
  for (int i = 0; i < 3; ++i) accel_matrix_(i, i) += p_.accel_scale * c.normal();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      gyro_matrix_(i, j) = p_.noise.gyro_misalignment_std * c.normal();
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      accel_matrix_(i, j) = p_.accel_misalignment * c.normal();
    }
  }
  for (int i = 0; i < 3; ++i) gyro_g_sens_[i] = p_.gyro_g_sensitivity * c.normal();
  // Gauss-Markov states start in their stationary distribution.
  for (int i = 0; i < 3; ++i) gyro_gm_[i] = p_.noise.gyro_bias_std * c.normal();
  for (int i = 0; i < 3; ++i) accel_gm_[i] = p_.noise.accel_bias_std * c.normal();
  updateTotals();
}

void ImuErrorModel::updateTotals() {
  gyro_bias_total_ = gyro_turn_on_ + gyro_gm_ + gyro_rw_;
  accel_bias_total_ = accel_turn_on_ + accel_gm_ + accel_rw_;
}

void ImuErrorModel::apply(const Eigen::Vector3d& dtheta_true, const Eigen::Vector3d& dvel_true, Eigen::Vector3d* dtheta,
                          Eigen::Vector3d* dvel) {
  double n[18];
  for (double& x : n) x = noise_.normal();
  Eigen::Vector3d w = dtheta_true / dt_;
  Eigen::Vector3d f = dvel_true / dt_;
  for (int i = 0; i < 3; ++i) {
    if (p_.gyro_saturation > 0) w[i] = std::clamp(w[i], -p_.gyro_saturation, p_.gyro_saturation);
    if (p_.accel_saturation > 0) f[i] = std::clamp(f[i], -p_.accel_saturation, p_.accel_saturation);
  }
  const double sq = std::sqrt(dt_);
  Eigen::Vector3d th = gyro_matrix_ * w * dt_ + (gyro_bias_total_ + gyro_g_sens_.cwiseProduct(f)) * dt_;
  Eigen::Vector3d dv = accel_matrix_ * f * dt_ + accel_bias_total_ * dt_;
  for (int i = 0; i < 3; ++i) {
    // White rate noise of density σ integrates to σ·√dt per increment.
    th[i] += p_.noise.gyro_arw * sq * n[i];
    dv[i] += p_.noise.accel_vrw * sq * n[3 + i];
  }
  if (p_.gyro_quantum > 0) {
    gyro_residual_ += th;
    th = (gyro_residual_ / p_.gyro_quantum).array().round() * p_.gyro_quantum;
    gyro_residual_ -= th;
  }
  if (p_.accel_quantum > 0) {
    accel_residual_ += dv;
    dv = (accel_residual_ / p_.accel_quantum).array().round() * p_.accel_quantum;
    accel_residual_ -= dv;
  }
  *dtheta = th;
  *dvel = dv;
  // Exact discretization of the first-order Gauss-Markov process; random walk b += q·√dt·N.
  const double pg = p_.noise.gyro_bias_std > 0 ? std::exp(-dt_ / p_.gyro_bias_gm_tau) : 0.0;
  const double pa = p_.noise.accel_bias_std > 0 ? std::exp(-dt_ / p_.accel_bias_gm_tau) : 0.0;
  const double qg = p_.noise.gyro_bias_std * std::sqrt(1.0 - pg * pg);
  const double qa = p_.noise.accel_bias_std * std::sqrt(1.0 - pa * pa);
  for (int i = 0; i < 3; ++i) {
    gyro_gm_[i] = pg * gyro_gm_[i] + qg * n[6 + i];
    accel_gm_[i] = pa * accel_gm_[i] + qa * n[9 + i];
    gyro_rw_[i] += p_.gyro_bias_rw * sq * n[12 + i];
    accel_rw_[i] += p_.accel_bias_rw * sq * n[15 + i];
  }
  updateTotals();
}

namespace {
bool inWindow(const std::vector<TimeWindow>& w, double t) {
  for (const TimeWindow& x : w) {
    if (t >= x.start && t < x.start + x.length) return true;
  }
  return false;
}
}  // namespace

GnssErrorModel::GnssErrorModel(const GnssConfig& config, uint64_t seed) : g_(config), rng_(seed, "gnss") {
  const GnssStateError* errs[3] = {&g_.fixed, &g_.floating, &g_.single};
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i) gm_[k][i] = (i < 2 ? errs[k]->gm_h : errs[k]->gm_v) * rng_.normal();
  }
}

GnssEpochTruth GnssErrorModel::next(double rel, Eigen::Vector3d* reported_std) {
  const double dt = 1.0 / g_.rate;
  const GnssStateError* errs[3] = {&g_.fixed, &g_.floating, &g_.single};
  double n[12];
  for (double& x : n) x = rng_.normal();
  for (int k = 0; k < 3; ++k) {
    // Exact discretization of the first-order Gauss-Markov error.
    const double phi = std::exp(-dt / errs[k]->gm_tau);
    const double q = std::sqrt(1.0 - phi * phi);
    for (int i = 0; i < 3; ++i) {
      gm_[k][i] = phi * gm_[k][i] + q * (i < 2 ? errs[k]->gm_h : errs[k]->gm_v) * n[3 * k + i];
    }
  }
  GnssFixState state = GnssFixState::kFixed;
  for (const GnssDegraded& d : g_.degraded) {
    if (rel >= d.start && rel < d.start + d.length) state = d.state;
  }
  if (inWindow(g_.outages, rel) || (g_.no_gnss_after >= 0 && rel >= g_.no_gnss_after)) state = GnssFixState::kNone;
  GnssEpochTruth et;
  et.state = state;
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  if (state != GnssFixState::kNone) {
    const int k = state == GnssFixState::kFixed ? 0 : (state == GnssFixState::kFloat ? 1 : 2);
    const GnssStateError& e = *errs[k];
    for (int i = 0; i < 3; ++i) {
      const double white = i < 2 ? e.white_h : e.white_v;
      const double gms = i < 2 ? e.gm_h : e.gm_v;
      et.error_ned[i] = gm_[k][i] + white * n[9 + i];
      sigma[i] = std::hypot(white, gms);
    }
    if (g_.reported == GnssConfig::Reported::kOptimistic) sigma /= g_.reported_factor;
    if (g_.reported == GnssConfig::Reported::kPessimistic) sigma *= g_.reported_factor;
    for (const GnssJump& j : g_.jumps) {
      if (rel >= j.start && rel < j.start + j.length) {
        et.error_ned += j.offset_ned;
        sigma.setConstant(j.reported_std);
        et.jump = true;
      }
    }
  }
  *reported_std = sigma;
  return et;
}

TimeNs firstGnssEpoch(const Scenario& sc, TimeNs start, TimeNs* step) {
  *step = static_cast<TimeNs>(std::llround(kNsPerSecond / sc.gnss.rate));
  TimeNs t = ((start + *step - 1) / *step) * *step;  // first epoch at or after the start
  if (t == start) t += *step;                         // the first epoch follows the first IMU sample
  return t;
}

double truthTimeOf(const TruthTrajectory& truth, TimeNs t) {
  return std::clamp(nsToSeconds(t - truth.startTime()), 0.0, truth.duration());
}

GnssFix gnssFix(const Scenario& sc, const TruthState& s, const GnssEpochTruth& et, const Eigen::Vector3d& sigma) {
  const Eigen::Vector3d r_ant = s.r_e + rotationEcefFromNed(s.geo.lat, s.geo.lon) * s.R_n_b * sc.vehicle.antenna_lever_b;
  Geodetic geo = ecefToGeodetic(r_ant);
  geo.lat += et.error_ned.x() / (meridianRadius(geo.lat) + geo.h);
  geo.lon += et.error_ned.y() / ((primeVerticalRadius(geo.lat) + geo.h) * std::cos(geo.lat));
  geo.h -= et.error_ned.z();
  GnssFix fix;
  fix.t = et.t;
  fix.position = geo;
  fix.std_ned = sigma;
  fix.state = et.state;
  return fix;
}

void simulateGnss(const Scenario& sc, const TruthTrajectory& truth, std::vector<GnssFix>* fixes,
                  std::vector<GnssEpochTruth>* epochs) {
  fixes->clear();
  epochs->clear();
  const GnssConfig& g = sc.gnss;
  if (!g.enabled) return;
  GnssErrorModel model(g, sc.seed);
  TimeNs step = 0;
  for (TimeNs t = firstGnssEpoch(sc, truth.startTime(), &step); t <= truth.endTime(); t += step) {
    Eigen::Vector3d sigma;
    GnssEpochTruth et = model.next(truthTimeOf(truth, t), &sigma);
    et.t = t;
    epochs->push_back(et);
    if (et.state != GnssFixState::kNone) fixes->push_back(gnssFix(sc, truth.atTime(t), et, sigma));
  }
}

double trueOdometerSpeed(const TruthState& s, const Eigen::Vector3d& lever_b) {
  return (s.v_b + s.omega_eb_b.cross(lever_b)).x();
}

OdometerModel::OdometerModel(const Scenario& sc, double dt)
    : o_(sc.odometer), lever_(sc.vehicle.odometer_lever_b), rng_(sc.seed, "odometer") {
  scale0_ = o_.scale_std * rng_.normal();
  drift_ = o_.scale_drift_std * rng_.normal();
  phi_ = std::exp(-dt / o_.scale_drift_tau);
  q_ = o_.scale_drift_std * std::sqrt(1.0 - phi_ * phi_);
}

double OdometerModel::next(const TruthState& s) {
  const double n1 = rng_.normal(), n2 = rng_.normal();
  double v = trueOdometerSpeed(s, lever_) * (1.0 + scale0_ + drift_);
  if (inWindow(o_.slips, s.time)) v *= 1.0 + o_.slip_factor;
  if (std::abs(s.speed) > 1e-9) v += o_.white * n1;  // a wheel at rest reads exactly zero
  if (o_.quantum > 0) v = std::round(v / o_.quantum) * o_.quantum;
  drift_ = phi_ * drift_ + q_ * n2;
  return v;
}

std::vector<OdometerSample> simulateOdometer(const Scenario& sc, const TruthTrajectory& truth,
                                             const std::vector<TimeNs>& imu_times) {
  std::vector<OdometerSample> out;
  const OdometerConfig& o = sc.odometer;
  if (!o.enabled) return out;
  std::vector<TimeNs> times = imu_times;
  double dt = 1.0 / sc.imu.rate;
  if (!o.in_imu) {
    times.clear();
    const TimeNs step = static_cast<TimeNs>(std::llround(kNsPerSecond / o.rate));
    dt = 1.0 / o.rate;
    for (TimeNs t = truth.startTime() + step; t <= truth.endTime(); t += step) times.push_back(t);
  }
  OdometerModel model(sc, dt);
  out.reserve(times.size());
  for (TimeNs t : times) {
    OdometerSample os;
    os.t = t;
    os.speed = model.next(truth.atTime(t));
    out.push_back(os);
  }
  return out;
}

}  // namespace gvins::sim
