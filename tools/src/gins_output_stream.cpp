#include "gvins/tools/gins_output_stream.h"

#include <cerrno>
#include <cmath>
#include <cstring>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/gins_runner.h"

namespace gvins::tools {

NavSigmaRecord navSigmaFromCovariance(const NavState& node, const Eigen::Matrix<double, 6, 6>& pose_covariance,
                                      const Eigen::Matrix<double, 9, 9>& speed_bias_covariance,
                                      const LocalFrame& frame) {
  NavSigmaRecord r;
  r.t = node.t;
  const Eigen::Matrix3d R_n_w = frame.rotationWFromNed(node.p_w_b).transpose();
  auto sigmaNed = [&](const Eigen::Matrix3d& C_w) -> Eigen::Vector3d {
    const Eigen::Matrix3d C_n = R_n_w * C_w * R_n_w.transpose();
    return C_n.diagonal().cwiseSqrt();
  };
  r.position_ned = sigmaNed(pose_covariance.topLeftCorner<3, 3>());
  r.velocity_ned = sigmaNed(speed_bias_covariance.topLeftCorner<3, 3>());
  // R_n_b ⊗ Exp(δθ) = R_n_w (R_w_b ⊗ Exp(δθ)): the body perturbation of R_w_b is that of R_n_b. Euler angle
  // errors from it: the inverse of the matrix that maps ZYX Euler rates to body rates.
  const Eigen::Vector3d rpy = eulerFromRotation(R_n_w * node.q_w_b.toRotationMatrix());
  const double sr = std::sin(rpy.x()), cr = std::cos(rpy.x());
  const double tp = std::tan(rpy.y()), cp = std::cos(rpy.y());
  Eigen::Matrix3d J;
  J << 1.0, sr * tp, cr * tp,  //
      0.0, cr, -sr,            //
      0.0, sr / cp, cr / cp;
  const Eigen::Matrix3d C_euler = J * pose_covariance.bottomRightCorner<3, 3>() * J.transpose();
  r.roll_pitch_yaw = C_euler.diagonal().cwiseSqrt();
  r.gyro_bias = speed_bias_covariance.block<3, 3>(3, 3).diagonal().cwiseSqrt();
  r.accel_bias = speed_bias_covariance.block<3, 3>(6, 6).diagonal().cwiseSqrt();
  return r;
}

std::string formatStatisticsLine(const OptimizationStats& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.3f %d %d %d %d %d %.3f %.3f %.3f %.6e %d %d %.3f %d %d %d %d %d %zu %.3f\n",
                toWeekSow(s.t).sow, s.nodes, s.gnss_factors, s.gnss_downweighted, s.iterations_first,
                s.iterations_second, s.ms_first, s.ms_second, s.ms_marginalization, s.final_cost, s.reintegrations,
                s.converged ? 1 : 0, s.cpu_ms_total, s.keyframes, s.landmarks, s.visual_factors, s.visual_rejected_chi2,
                s.observations_culled, s.landmarks_removed.size(), s.reprojection_rms_px);
  return buf;
}

namespace {

/// statistics.txt: the run summary, the per-optimization lines (copied from `lines`), the counters.
void writeStatistics(StreamedOutputFile& f, std::FILE* lines, const GinsRunResult& r, const GinsConfig& config) {
  f.write(formatRunSummary(r, config, "# "));
  f.write(
      "# per optimization: SOW nodes gnss_factors gnss_downweighted iterations_1 iterations_2 ms_1 ms_2 "
      "ms_marginalization final_cost reintegrations converged cpu_ms keyframes landmarks visual_factors "
      "visual_rejected_chi2 observations_culled landmarks_removed reprojection_rms_px\n");
  if (std::fflush(lines) != 0 || std::fseek(lines, 0, SEEK_SET) != 0)
    throw InputError(f.path(), 0, "", std::string("cannot read back the statistics lines: ") + std::strerror(errno));
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, lines)) > 0) f.write(std::string(buf, n));
  if (std::ferror(lines)) throw InputError(f.path(), 0, "", "cannot read back the statistics lines");
  const GinsCounters& c = r.counters;
  char line[1024];
  auto put = [&](int len) {
    GVINS_ASSERT(len >= 0 && static_cast<std::size_t>(len) < sizeof line, "statistics line too long");
    f.write(std::string(line, static_cast<std::size_t>(len)));
  };
  put(std::snprintf(line, sizeof line, "# status: %s\n", toString(r.status).c_str()));
  const auto it = r.inputs.reports.find("gnss.pos");
  const std::size_t sigma_zero_read = it == r.inputs.reports.end() ? 0 : it->second.count(read_warning::kGnssSigmaZero);
  put(std::snprintf(line, sizeof line,
                    "# gnss: received %d used %d rejected_sigma_zero %d rejected_not_finite %d rejected_std %d "
                    "rejected_off_grid %d rejected_late %d rejected_outlier %d sigma_floored %d downweighted %d "
                    "dropped_at_reading_sigma_zero %zu\n",
                    c.gnss_received, c.gnss_used, c.gnss_rejected_sigma_zero, c.gnss_rejected_not_finite,
                    c.gnss_rejected_std, c.gnss_rejected_off_grid, c.gnss_rejected_late, c.gnss_rejected_outlier,
                    c.gnss_sigma_floored, c.gnss_downweighted, sigma_zero_read));
  put(std::snprintf(line, sizeof line,
                    "# nodes %d nodes_without_gnss %d optimizations %d odometer_samples %d odometer_rejected %d\n",
                    c.nodes, c.nodes_without_gnss, c.optimizations, c.odometer_received, c.odometer_rejected));
  put(std::snprintf(line, sizeof line, "# imu_gaps %d\n", c.imu_gaps));
  if (config.mode != EstimatorMode::kGins)
    put(std::snprintf(line, sizeof line,
                      "# camera: frames_received %d processed %d before_init %d keyframes %d keyframes_dropped %d "
                      "observation_frames %d observation_nodes %d observation_nodes_removed %d "
                      "second_nodes_skipped %d gnss_attached %d\n",
                      c.frames_received, c.frames_processed, c.frames_before_init, c.keyframes, c.keyframes_dropped,
                      c.observation_frames, c.observation_nodes, c.observation_nodes_removed, c.second_nodes_skipped,
                      c.gnss_attached));
  put(std::snprintf(line, sizeof line,
                    "# imu: rejected_implausible %d duplicates_skipped %d lost_samples %d lost_s %.3f "
                    "gaps_not_bridged %d reinitializations %d reinit_gnss_disagreement %d\n",
                    c.imu_samples_rejected, c.imu_duplicates_skipped, c.imu_lost_samples, c.imu_lost_s,
                    c.imu_gaps_not_bridged, c.reinitializations, c.reinit_gnss_disagreement));
  for (const ImuGap& g : r.imu_gaps)
    put(std::snprintf(line, sizeof line,
                      "# imu_gap %.6f %.6f bridged_samples %d increments_lost %d lost_s %.3f bridged %d\n",
                      toWeekSow(g.t_begin).sow, toWeekSow(g.t_end).sow, g.bridged_samples, g.increments_lost ? 1 : 0,
                      g.lost_s, g.bridged ? 1 : 0));
  put(std::snprintf(line, sizeof line, "# wall_s %.3f data_s %.3f real_time_factor %.1f\n", r.wall_seconds,
                    r.data_seconds, r.wall_seconds > 0 ? r.data_seconds / r.wall_seconds : 0.0));
}

}  // namespace

GinsOutputStream::GinsOutputStream(const std::string& dir, const RunConfig& config)
    : dir_(dir), config_(config), statistics_lines_(nullptr, &std::fclose) {
  clearGinsOutputs(dir_);
  nav_ = std::make_unique<StreamedOutputFile>(dir_ + "/gvins.nav");
  nav_->write(navFileHeader());
  trajectory_ = std::make_unique<StreamedOutputFile>(dir_ + "/trajectory.txt");
  trajectory_->write(std::string("# ") + kTrajectoryHeader + "\n");
  imu_err_ = std::make_unique<StreamedOutputFile>(dir_ + "/imu_err.txt");
  imu_err_->write(imuErrorFileHeader(ImuErrorLayout::kBiases));
  if (config_.estimator.compute_covariance) {
    sigma_ = std::make_unique<StreamedOutputFile>(dir_ + "/gvins.std");
    sigma_->write(navSigmaFileHeader());
  }
  statistics_lines_.reset(std::tmpfile());
  if (!statistics_lines_)
    throw InputError(dir_ + "/statistics.txt", 0, "",
                     std::string("cannot create a temporary file for its lines: ") + std::strerror(errno));
}

GinsOutputStream::~GinsOutputStream() = default;  // unfinished: the StreamedOutputFiles remove their partial files

void GinsOutputStream::addPose(const NavRecord& nav, const StampedPose& pose) {
  nav_->write(formatNavLine(nav));
  trajectory_->write(formatTumLine(pose) + "\n");
}

void GinsOutputStream::addOptimization(const OptimizationStats& stats, const ImuErrorRecord& imu_error,
                                       const std::optional<NavSigmaRecord>& sigma) {
  const std::string line = formatStatisticsLine(stats);
  if (std::fwrite(line.data(), 1, line.size(), statistics_lines_.get()) != line.size())
    throw InputError(dir_ + "/statistics.txt", 0, "", std::string("write error: ") + std::strerror(errno));
  imu_err_->write(formatImuErrorLine(imu_error, ImuErrorLayout::kBiases));
  if (sigma_ && sigma) sigma_->write(formatNavSigmaLine(*sigma));
}

void GinsOutputStream::finish(const GinsRunResult& result) {
  GVINS_ASSERT(!finished_, "GinsOutputStream::finish called twice");
  finished_ = true;
  for (auto* f : {&nav_, &trajectory_, &imu_err_, &sigma_}) {
    if (!*f) continue;
    if (result.totals.poses > 0)
      (*f)->commit();
    else
      (*f)->discard();
  }
  writeTextFileAtomically(dir_ + "/config.yaml", runConfigToYaml(config_));
  // statistics.txt last: its presence says the run finished writing.
  StreamedOutputFile statistics(dir_ + "/statistics.txt");
  writeStatistics(statistics, statistics_lines_.get(), result, config_.estimator);
  statistics.commit();
}

}  // namespace gvins::tools
