// `gvins run` on long logs (doc/memory.md) and its covariance output (gvins.std): the files streamed during a run
// are byte for byte the files the whole-file writers make from the kept records of the same run; a streaming run
// keeps no record in memory; an unfinished run leaves no file; the σ of gvins.std are the estimator's covariances
// turned into NED and Euler angles, and they bound the real errors of the ci_gins run against the truth.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/scratch_dir.h"
#include "ci_gins_simulation.h"
#include "cli_capture.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/nav_sigma_record.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/gins_output_stream.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"
#include "../common/file_contents.h"

namespace gvins {
namespace {

using tools::GinsOutputStream;
using tools::GinsRunOptions;
using tools::GinsRunResult;
using tools::RunConfig;

/// One ci_gins run (the whole 96 s, σ on) from its dataset folder streamed as `gvins run` does, the records also
/// kept; the streamed folder and the whole-file folder written from the kept records.
struct StreamedRun {
  std::string dataset, streamed, whole;
  RunConfig config;
  GinsRunResult result;
};

const StreamedRun& streamedRun() {
  static const StreamedRun r = [] {
    StreamedRun x;
    x.dataset = test::writeCiGinsDataset("streaming", 200.0);
    x.streamed = x.dataset + "/streamed";
    x.whole = x.dataset + "/whole";
    DatasetReaderOptions ro;
    ro.keep_samples = false;
    DatasetReader reader(x.dataset, ro);
    x.config = tools::runConfigForDataset(reader, std::nullopt);
    tools::applyMode(&x.config, std::string("gins"), false);
    x.config.estimator.compute_covariance = true;
    GinsOutputStream out(x.streamed, x.config);
    GinsRunOptions options;
    options.output = &out;  // records kept as well, for the comparisons
    x.result = tools::runGins(reader, x.config, options);
    x.result.inputs = tools::describeDataset(reader, std::nullopt);
    out.finish(x.result);
    tools::writeGinsOutputs(x.whole, x.result, x.config);
    return x;
  }();
  return r;
}

TEST(RunStreaming, StreamedFilesAreTheWholeFileOutputsByteForByte) {
  const StreamedRun& r = streamedRun();
  ASSERT_GT(r.result.nav.size(), 1000u);
  for (const char* f : {"gvins.nav", "trajectory.txt", "imu_err.txt", "gvins.std", "config.yaml", "statistics.txt"}) {
    const std::string a = test::fileBytes(r.streamed + "/" + f), b = test::fileBytes(r.whole + "/" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between the streamed and the whole-file writer";
    EXPECT_FALSE(std::filesystem::exists(r.streamed + "/" + f + ".partial")) << f;
  }
  // The record files are also what the common/io whole-file writers make of the kept vectors.
  const std::string dir = test::freshScratchDir("streaming_vectors");
  writeNavFile(dir + "/gvins.nav", r.result.nav);
  writeTumTrajectory(dir + "/trajectory.txt", r.result.trajectory, tools::kTrajectoryHeader);
  writeImuErrorFile(dir + "/imu_err.txt", r.result.imu_errors);
  for (const char* f : {"gvins.nav", "trajectory.txt", "imu_err.txt"})
    EXPECT_TRUE(test::fileBytes(r.streamed + "/" + f) == test::fileBytes(dir + "/" + f)) << f;
  // The streamed statistics count the kept records.
  EXPECT_EQ(r.result.totals.poses, static_cast<long long>(r.result.nav.size()));
  EXPECT_NE(test::fileBytes(r.streamed + "/statistics.txt").find("result: " + std::to_string(r.result.nav.size()) + " poses"),
            std::string::npos);
}

TEST(RunStreaming, StreamingRunKeepsNoRecordAndGivesTheSameTotals) {
  const StreamedRun& kept = streamedRun();
  DatasetReaderOptions ro;
  ro.keep_samples = false;
  DatasetReader reader(kept.dataset, ro);
  RunConfig config = kept.config;
  config.estimator.compute_covariance = false;
  GinsRunOptions options;
  options.keep_records = false;
  const GinsRunResult r = tools::runGins(reader, config, options);
  EXPECT_TRUE(r.nav.empty() && r.trajectory.empty() && r.imu_errors.empty() && r.stats.empty() &&
              r.node_states.empty() && r.frames.empty());
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.totals.poses, static_cast<long long>(kept.result.nav.size()));
  EXPECT_EQ(r.totals.first_pose_t, kept.result.nav.front().t);
  EXPECT_EQ(r.totals.last_pose_t, kept.result.nav.back().t);
  EXPECT_EQ(r.counters.optimizations, kept.result.counters.optimizations);
  EXPECT_EQ(r.totals.sigma_records, 0);
  EXPECT_EQ(r.gnss_in_imu_span, kept.result.gnss_in_imu_span);
  EXPECT_GT(r.gnss_in_imu_span, 90);
}

TEST(RunStreaming, UnfinishedRunLeavesNoFileAndTheNextRunClearsPartialFiles) {
  const std::string dir = test::freshScratchDir("streaming_unfinished");
  RunConfig config;
  config.estimator.compute_covariance = true;
  {
    GinsOutputStream out(dir, config);
    NavRecord nav;
    nav.t = secondsToNs(100.0);
    out.addPose(nav, StampedPose{nav.t, Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond::Identity()});
    // An exception in the run: the stream is destroyed without finish().
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "an unfinished run left files in " << dir;
  // A killed run leaves its NAME.partial files: the next run's start removes them.
  for (const std::string& f : tools::ginsOutputNames()) std::ofstream(dir + "/" + f + ".partial") << "half\n";
  tools::clearGinsOutputs(dir);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

/// d(roll, pitch, yaw) / dδθ_b at R_n_b by central differences through R ⊗ Exp(δθ) (step 1e-6 rad).
Eigen::Matrix3d numericEulerJacobian(const Eigen::Matrix3d& R_n_b) {
  Eigen::Matrix3d J;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
    J.col(k) = (eulerFromRotation(R_n_b * so3Exp(d)) - eulerFromRotation(R_n_b * so3Exp(-d))) / (2.0 * h);
  }
  return J;
}

TEST(RunStreaming, SigmaFileHoldsTheEstimatorsCovariance) {
  const StreamedRun& r = streamedRun();
  // The file carries SOW only (as KF-GINS' NavSTD.txt): the week comes from the run.
  const ReadResult<NavSigmaRecord> file =
      readNavSigmaFile(r.streamed + "/gvins.std", TimeReadOptions{toWeekSow(r.result.stats.front().t).week});
  ASSERT_EQ(file.records.size(), r.result.stats.size()) << "one line per optimization";
  ASSERT_EQ(static_cast<long long>(file.records.size()), r.result.totals.sigma_records);
  const LocalFrame& frame = *r.result.frame;
  for (std::size_t i = 0; i < file.records.size(); ++i) {
    const NavSigmaRecord& s = file.records[i];
    const OptimizationStats& st = r.result.stats[i];
    ASSERT_TRUE(st.newest_pose_covariance && st.newest_speed_bias_covariance);
    const Eigen::Matrix<double, 6, 6>& P = *st.newest_pose_covariance;
    const Eigen::Matrix<double, 9, 9>& S = *st.newest_speed_bias_covariance;
    EXPECT_EQ(s.t, st.t);
    // Turning w into NED keeps the trace: the three variances add up to the estimator's.
    const double trace_p = P.topLeftCorner<3, 3>().trace(), trace_v = S.topLeftCorner<3, 3>().trace();
    EXPECT_NEAR(s.position_ned.squaredNorm(), trace_p, 1e-12 * trace_p) << i;
    EXPECT_NEAR(s.velocity_ned.squaredNorm(), trace_v, 1e-12 * trace_v) << i;
    // w and NED at the point differ by less than 0.01° over the run: each axis nearly as in w.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.position_ned[k], std::sqrt(P(k, k)), 1e-3 * std::sqrt(P(k, k)));
    // Biases as they are (17 significant digits, deg/h and mGal and back).
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.gyro_bias[k], std::sqrt(S(3 + k, 3 + k)), 1e-15 * std::sqrt(S(3 + k, 3 + k)));
      EXPECT_NEAR(s.accel_bias[k], std::sqrt(S(6 + k, 6 + k)), 1e-15 * std::sqrt(S(6 + k, 6 + k)));
    }
    // Euler angle σ: the body covariance through the numeric Jacobian of the Euler angles.
    const NavState& n = r.result.node_states[i];
    const Eigen::Matrix3d R_n_b = frame.rotationWFromNed(n.p_w_b).transpose() * n.q_w_b.toRotationMatrix();
    const Eigen::Matrix3d J = numericEulerJacobian(R_n_b);
    const Eigen::Vector3d expected = (J * P.bottomRightCorner<3, 3>() * J.transpose()).diagonal().cwiseSqrt();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.roll_pitch_yaw[k], expected[k], 1e-6 * expected[k]) << i << " " << k;
  }
}

TEST(RunStreaming, SigmaBoundsTheErrorsAgainstTheTruth) {
  // ci_gins: the node positions lie within 3σ of the truth in > 95 % of the epochs on each NED axis (a Gaussian
  // error would in 99.7 %), and so do the velocities and the attitude.
  const StreamedRun& r = streamedRun();
  const ReadResult<NavSigmaRecord> file = readNavSigmaFile(r.streamed + "/gvins.std");
  const sim::Simulator& sim = *test::ciGinsSimulation().sim;
  const LocalFrame& frame = *r.result.frame;
  Eigen::Vector3i inside_p = Eigen::Vector3i::Zero(), inside_v = inside_p, inside_a = inside_p;
  Eigen::Vector3i inside_p_1sigma = inside_p, inside_a_1sigma = inside_p;
  Eigen::Vector3d worst_p = Eigen::Vector3d::Zero();
  const int n = static_cast<int>(file.records.size());
  ASSERT_GT(n, 50);
  for (int i = 0; i < n; ++i) {
    const NavSigmaRecord& s = file.records[i];
    const NavState& node = r.result.node_states[i];
    const sim::TruthState truth = sim.truth().atTime(node.t);
    // Errors in the NED of the true point.
    const LocalFrame at_truth(truth.geo);
    const Eigen::Vector3d dp = at_truth.toLocal(frame.toGeodetic(node.p_w_b));
    const Eigen::Matrix3d R_n_w = frame.rotationWFromNed(node.p_w_b).transpose();
    const Eigen::Vector3d dv = R_n_w * node.v_w_b - truth.v_n;
    Eigen::Vector3d da = eulerFromRotation(R_n_w * node.q_w_b.toRotationMatrix()) - truth.rpy;
    da.z() = std::remainder(da.z(), 2.0 * kPi);
    for (int k = 0; k < 3; ++k) {
      inside_p[k] += std::abs(dp[k]) <= 3.0 * s.position_ned[k];
      inside_v[k] += std::abs(dv[k]) <= 3.0 * s.velocity_ned[k];
      inside_a[k] += std::abs(da[k]) <= 3.0 * s.roll_pitch_yaw[k];
      inside_p_1sigma[k] += std::abs(dp[k]) <= s.position_ned[k];
      inside_a_1sigma[k] += std::abs(da[k]) <= s.roll_pitch_yaw[k];
      worst_p[k] = std::max(worst_p[k], std::abs(dp[k]) / s.position_ned[k]);
    }
  }
  std::printf("ci_gins, %d epochs within 3 sigma: position NED %d %d %d, velocity %d %d %d, attitude %d %d %d\n", n,
              inside_p[0], inside_p[1], inside_p[2], inside_v[0], inside_v[1], inside_v[2], inside_a[0], inside_a[1],
              inside_a[2]);
  std::printf("within 1 sigma: position %d %d %d, attitude %d %d %d\n", inside_p_1sigma[0], inside_p_1sigma[1],
              inside_p_1sigma[2], inside_a_1sigma[0], inside_a_1sigma[1], inside_a_1sigma[2]);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(inside_p[k], 0.95 * n) << "position axis " << k << ": " << inside_p[k] << " of " << n
                                     << " within 3 sigma; worst " << worst_p[k] << " sigma";
    EXPECT_GT(inside_v[k], 0.95 * n) << "velocity axis " << k << ": " << inside_v[k] << " of " << n;
    EXPECT_GT(inside_a[k], 0.95 * n) << "attitude axis " << k << ": " << inside_a[k] << " of " << n;
  }
  // Not vacuous: σ far too large would put every error within 1σ (measured: 59 % of the position components, 68 %
  // expected for a Gaussian), and RTK-fixed σ are centimetres.
  EXPECT_LT(inside_p_1sigma.sum(), 0.9 * 3 * n);
  for (const NavSigmaRecord& s : file.records) EXPECT_LT(s.position_ned.maxCoeff(), 0.2);
}

TEST(RunStreaming, RunCommandWritesSigmaOnlyWhenAsked) {
  const std::string dir = test::writeCiGinsDataset("streaming_cli", 60.0);
  const test::CliResult with = test::runSubcommand("run", {"--dataset", dir, "--out", dir + "/with", "--sigma"});
  ASSERT_EQ(with.code, 0) << with.err;
  const ReadResult<NavSigmaRecord> s = readNavSigmaFile(dir + "/with/gvins.std");
  EXPECT_GT(s.records.size(), 20u);
  const test::CliResult without = test::runSubcommand("run", {"--dataset", dir, "--out", dir + "/without"});
  ASSERT_EQ(without.code, 0) << without.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/without/gvins.std")) << "σ is off by default";
  // The estimate does not depend on σ.
  const std::string nav = test::fileBytes(dir + "/with/gvins.nav");
  EXPECT_GT(nav.size(), 1000u);
  EXPECT_TRUE(nav == test::fileBytes(dir + "/without/gvins.nav"));
  // A run without σ into a folder that has one leaves no stale gvins.std.
  const test::CliResult again = test::runSubcommand("run", {"--dataset", dir, "--out", dir + "/with", "--no-sigma"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/with/gvins.std"));
}

}  // namespace
}  // namespace gvins
