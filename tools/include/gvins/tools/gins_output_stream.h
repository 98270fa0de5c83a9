#pragma once
/// The output folder of a run (DESIGN §4), written while the run goes (doc/memory.md): every record goes to its
/// file as the estimator produces it, so that a run of hours holds none of them in memory. The files are written
/// under NAME.partial and renamed to their final names by finish(), in the order gvins.nav, trajectory.txt,
/// imu_err.txt, gvins.std, config.yaml, statistics.txt (last: its presence says the run finished writing). A run
/// that throws leaves no output (the destructor removes the partial files); one that is killed leaves only
/// NAME.partial files, which clearGinsOutputs removes when the next run starts.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/nav_sigma_record.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/nav_state.h"
#include "gvins/estimator/gins_window.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/run_config.h"

namespace gvins::tools {

struct GinsRunResult;

/// The TUM header line of trajectory.txt (without '#').
inline constexpr const char* kTrajectoryHeader = "SOW x y z (m, w) qx qy qz qw (R_w_b), gvins gins";

/// The standard deviations of gvins.std from the covariances the window reports for its newest node
/// (OptimizationStats): position and velocity turned from w into the local NED at the node, the body-frame
/// attitude perturbation (right, full angle) mapped into ZYX Euler angle errors by the inverse of the Euler rate
/// matrix (first order: δ[roll pitch yaw] = E⁻¹(roll, pitch) δθ_b, the Euler angle rate equations of Titterton &
/// Weston, Strapdown Inertial Navigation Technology, 2nd ed., ch. 3), biases as they are. The tests check it
/// against a numeric Jacobian.
NavSigmaRecord navSigmaFromCovariance(const NavState& node, const Eigen::Matrix<double, 6, 6>& pose_covariance,
                                      const Eigen::Matrix<double, 9, 9>& speed_bias_covariance,
                                      const LocalFrame& frame);

/// One line of statistics.txt per optimization (with its '\n').
std::string formatStatisticsLine(const OptimizationStats& stats);

/// The output folder of one run, written as the run goes (see the file comment).
class GinsOutputStream {
 public:
  /// Clears the previous run's outputs from `dir` (clearGinsOutputs) and opens the partial files; gvins.std only
  /// when `config.estimator.compute_covariance`. Throws InputError naming the file that cannot be written.
  GinsOutputStream(const std::string& dir, const RunConfig& config);
  ~GinsOutputStream();
  GinsOutputStream(const GinsOutputStream&) = delete;
  GinsOutputStream& operator=(const GinsOutputStream&) = delete;

  /// One INS output: a gvins.nav line and a trajectory.txt line.
  void addPose(const NavRecord& nav, const StampedPose& pose);
  /// One optimization: its statistics.txt line, the newest node's imu_err.txt line and, when given, its
  /// gvins.std line.
  void addOptimization(const OptimizationStats& stats, const ImuErrorRecord& imu_error,
                       const std::optional<NavSigmaRecord>& sigma);
  /// Writes config.yaml and statistics.txt (summary of `result`, the lines added, the counters) and renames every
  /// file to its final name; without a pose the pose files are dropped (as the whole-file writer never wrote them).
  void finish(const GinsRunResult& result);

 private:
  std::string dir_;
  RunConfig config_;
  std::unique_ptr<StreamedOutputFile> nav_, trajectory_, imu_err_, sigma_;
  /// The statistics lines until finish() knows the summary that heads them: an anonymous temporary file (gone with
  /// the process, however it ends).
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> statistics_lines_;
  bool finished_ = false;
};

}  // namespace gvins::tools
