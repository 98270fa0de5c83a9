#include "gvins/tools/gins_scenario.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/rotation.h"
#include "gvins/simulator/simulator.h"

namespace gvins::tools {

namespace {
double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}
}  // namespace

GinsConfig ginsConfigForScenario(const sim::Scenario& sc) {
  GinsConfig cfg;
  cfg.origin = sc.origin;
  const sim::ImuErrorProfile& as = sc.imu.assumed;
  cfg.imu_noise.gyro_arw = as.gyro_white;
  cfg.imu_noise.accel_vrw = as.accel_white;
  cfg.imu_noise.gyro_bias_std = as.gyro_bias_gm_std;
  cfg.imu_noise.accel_bias_std = as.accel_bias_gm_std;
  cfg.imu_noise.corr_time = as.bias_corr_time;
  cfg.gyro_scale_std = as.gyro_scale;
  cfg.gyro_misalignment_std = as.gyro_misalignment;
  cfg.imu_rate_hz = sc.imu.rate;
  cfg.gnss_lever_b = sc.vehicle.antenna_lever_b;
  cfg.odometer.lever_b = sc.vehicle.odometer_lever_b;
  // The simulator's vehicle path is that of the IMU centre (zero sideslip there, truth_trajectory.cpp), so the
  // non-holonomic point is the IMU, not the odometer point.
  cfg.odometer.nhc_lever_b = Eigen::Vector3d::Zero();
  return cfg;
}

GinsSeedFigures runGinsScenario(const sim::Scenario& sc, const GinsConfig& cfg, double skip_s) {
  sim::Simulator sim(sc);
  auto stream = sim.stream();
  GinsSeedFigures f;
  f.run = runGins(*stream, cfg);
  const LocalFrame frame(sc.origin);
  std::vector<double> eh, er, ep, ey;
  // Outage schedules are expanded far beyond the data: keep the windows inside the run.
  const double duration = nsToSeconds(sim.truth().endTime() - sc.start_time);
  std::vector<sim::TimeWindow> outages;
  for (const sim::TimeWindow& w : sc.gnss.outages)
    if (w.start < duration) outages.push_back(w);
  std::vector<double> drift_max(outages.size(), 0.0);
  for (const StampedPose& p : f.run.trajectory) {
    const sim::TruthState tr = sim.truth().atTime(p.t);
    const double horiz = (p.p - tr.p_w).head<2>().norm();
    bool in_outage = false;
    for (size_t k = 0; k < outages.size(); ++k) {
      const sim::TimeWindow& w = outages[k];
      if (tr.time >= w.start && tr.time <= w.start + w.length) {
        in_outage = true;
        drift_max[k] = std::max(drift_max[k], horiz);
      }
    }
    if (in_outage || tr.time < skip_s) continue;
    eh.push_back(horiz);
    const Eigen::Matrix3d R_w_n = frame.rotationWFromNed(p.p);
    const Eigen::Vector3d rpy = eulerFromRotation(R_w_n.transpose() * p.q.toRotationMatrix());
    er.push_back(wrapToPi(rpy[0] - tr.rpy[0]) * kRadToDeg);
    ep.push_back(wrapToPi(rpy[1] - tr.rpy[1]) * kRadToDeg);
    ey.push_back(wrapToPi(rpy[2] - tr.rpy[2]) * kRadToDeg);
  }
  std::vector<double> drifts;
  for (double d : drift_max)
    if (d > 0.0) drifts.push_back(d);
  f.horiz_rms_m = rms(eh);
  f.roll_rms_deg = rms(er);
  f.pitch_rms_deg = rms(ep);
  f.yaw_rms_deg = rms(ey);
  f.outage_drift_rms_m = rms(drifts);
  f.outages = static_cast<int>(drifts.size());
  for (size_t i = 0; i < f.run.stats.size(); ++i) {
    const auto& cov = f.run.stats[i].newest_pose_covariance;
    if (!cov) continue;
    const NavState& est = f.run.node_states[i];
    const sim::TruthState tr = sim.truth().atTime(est.t);
    const Eigen::Vector3d ep = est.p_w_b - tr.p_w;
    const Eigen::Vector3d et = so3Log(tr.R_w_b.transpose() * est.q_w_b.toRotationMatrix());
    f.nees_time_s.push_back(tr.time);
    f.nees_pos.push_back(ep.dot(cov->topLeftCorner<3, 3>().ldlt().solve(ep)));
    const Eigen::Matrix3d C = cov->bottomRightCorner<3, 3>();
    f.nees_att.push_back(et.dot(C.ldlt().solve(et)));
    // Right perturbation in body: the w-frame rotation error is R_est δθ; its vertical part is the heading.
    const Eigen::Vector3d up_b = est.q_w_b.toRotationMatrix().transpose().col(2);
    const double e_yaw = up_b.dot(et);
    f.nees_yaw.push_back(e_yaw * e_yaw / up_b.dot(C * up_b));
  }
  f.real_time_factor = f.run.wall_seconds > 0 ? f.run.data_seconds / f.run.wall_seconds : 0.0;
  return f;
}

}  // namespace gvins::tools
