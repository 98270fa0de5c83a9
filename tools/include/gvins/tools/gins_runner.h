#pragma once
/// Running the GNSS/INS estimator over a measurement stream and writing its output folder (DESIGN §4):
/// shared by `gvins run --mode gins`, the scenario tests and the benchmarks. The configuration comes from
/// runConfigForDataset (run_config.h).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/estimator/gins_estimator.h"
#include "gvins/tools/frame_record.h"
#include "gvins/tools/gins_output_stream.h"
#include "gvins/tools/run_config.h"

namespace gvins::tools {

/// What a run read, for its summary (filled by the caller that knows the source; see describeDataset).
struct GinsRunInputs {
  std::string source;         ///< "dataset DIR", or what fed the stream
  std::string config_source;  ///< the estimator YAML, or how the configuration was derived
  /// Per input file: name and a description ("24001 samples, SOW ... – ..."), absent files included.
  std::vector<std::pair<std::string, std::string>> files;
  std::map<std::string, ReadReport> reports;  ///< reader warnings per file (records dropped at reading)
};

/// What the run summary needs of the records, added up as they come (kept whether or not the records are).
struct GinsRunTotals {
  long long poses = 0;           ///< INS outputs (nav records)
  TimeNs first_pose_t = 0;       ///< time of the first one (when poses > 0)
  TimeNs last_pose_t = 0;        ///< time of the last one
  long long gnss_tests = 0;      ///< GNSS chi-square tests over all optimizations
  long long gnss_failed = 0;     ///< of which failed (fix down-weighted)
  int landmarks_max = 0;         ///< most landmarks in the window after an optimization
  int visual_factors = 0;        ///< reprojection factors over all optimizations
  int visual_rejected_chi2 = 0;  ///< of which failed the chi-square test
  int observations_culled = 0;
  int landmarks_removed = 0;
  long long sigma_records = 0;   ///< optimizations with both covariances (lines of gvins.std)
  long long optimizations = 0;   ///< optimizations (lines of statistics.txt)

  /// Adds one optimization.
  void add(const OptimizationStats& stats);
};

/// Sees every record of a run as it is produced (GinsRunOptions::observer): for evaluations that must not keep the
/// records (the streaming scorer, gins_run_scorer.h).
class GinsRunObserver {
 public:
  virtual ~GinsRunObserver() = default;
  /// One INS output (the trajectory.txt record).
  virtual void addPose(const StampedPose& pose) = 0;
  /// One optimization and the newest node after it.
  virtual void addOptimization(const OptimizationStats& stats, const NavState& node) = 0;
};

/// How runGins delivers its records.
struct GinsRunOptions {
  /// Keep the records in GinsRunResult (nav, trajectory, imu_errors, stats, node_states, frames): for callers that
  /// evaluate the run in memory (scenario, Monte Carlo, tests). False: the vectors stay empty and memory does not
  /// grow with the data (`gvins run`, which streams to `output`).
  bool keep_records = true;
  /// When set, every record is written to it as it is produced (GinsOutputStream::addPose, addOptimization); the
  /// caller calls finish() after runGins.
  GinsOutputStream* output = nullptr;
  /// When set, sees every record as it is produced (alongside `output` and the kept records).
  GinsRunObserver* observer = nullptr;
  /// When set (and a camera is fused), the front-end tracks perfectly: the ablation of track_oracle.h.
  TrackOracle* track_oracle = nullptr;
};

/// Everything one run produced.
struct GinsRunResult {
  GinsRunInputs inputs;                     ///< set by the caller (empty: a stream of unknown origin)
  /// Why the run produced no pose (empty when it did): it never initialized, with the condition it waited for.
  std::string failure;
  GinsStatus status = GinsStatus::kWaitingForGnss;
  long long imu_samples = 0;                ///< IMU samples in the stream
  long long imu_samples_with_speed = 0;     ///< of which carry an odometer speed (imu.txt column 8)
  long long gnss_in_imu_span = 0;           ///< GNSS fixes stamped within the IMU data span
  long long images = 0;                     ///< camera frames in the stream (not used by mode gins)
  long long images_unreadable = 0;          ///< frames whose image file could not be read (skipped)
  GinsRunTotals totals;                     ///< always filled
  std::optional<LocalFrame> frame;          ///< the estimator's w frame (set once initialized)
  // The records: filled only with GinsRunOptions::keep_records (else empty; they went to the output stream).
  std::vector<NavRecord> nav;               ///< INS output (decimated), geodetic
  std::vector<StampedPose> trajectory;      ///< same states in w (TUM)
  std::vector<ImuErrorRecord> imu_errors;   ///< newest-node biases after each optimization
  std::vector<OptimizationStats> stats;     ///< per optimization
  std::vector<NavState> node_states;        ///< newest node after each optimization (same order as stats)
  std::vector<FrameRecord> frames;          ///< every frame the front-end processed (empty in mode gins)
  GinsCounters counters;
  std::vector<ImuGap> imu_gaps;
  double wall_seconds = 0.0;                ///< processing time (s)
  double data_seconds = 0.0;                ///< span of the IMU data (s)
};

/// Runs the estimator over the whole stream. Throws InputError for bad input (time going backwards, ...).
/// In modes vins and gvins the configuration's camera is fused (frames read from their files when the stream
/// gives only paths); without a camera those modes are an error.
/// `options` says where the records go (kept in the result by default).
GinsRunResult runGins(MeasurementStream& stream, const RunConfig& config, const GinsRunOptions& options = {});
/// The same without a camera (mode gins).
GinsRunResult runGins(MeasurementStream& stream, const GinsConfig& config, const GinsRunOptions& options = {});

/// The inputs of a run on a dataset folder, for GinsRunResult::inputs.
GinsRunInputs describeDataset(const DatasetReader& reader, const std::optional<std::string>& config_file);

/// The run summary: status (or why nothing was produced), outputs, inputs (files, counts, reader warnings), the
/// sensors used and not used, and the settings. Lines end in '\n'; `prefix` starts every line.
std::string formatRunSummary(const GinsRunResult& result, const GinsConfig& config, const std::string& prefix);

/// The output files of a run (removed from a reused folder by writeGinsOutputs and clearGinsOutputs).
const std::vector<std::string>& ginsOutputNames();

/// Creates `dir` and removes the previous run's outputs (and partial files) from it: call when a run starts, so
/// that a run killed later leaves no earlier output looking current.
void clearGinsOutputs(const std::string& dir);

/// Writes the output folder of a run whose records were kept (GinsRunOptions::keep_records): gvins.nav,
/// trajectory.txt, imu_err.txt, gvins.std (only when the run produced poses; gvins.std only with
/// compute_covariance), config.yaml and statistics.txt (always; last) into `dir` (config.yaml holds both sections
/// of `config`), each whole or not at all, after removing the previous run's outputs. The same files, byte for
/// byte, as a GinsOutputStream given to runGins (it replays the records through one).
void writeGinsOutputs(const std::string& dir, const GinsRunResult& result, const RunConfig& config);

}  // namespace gvins::tools
