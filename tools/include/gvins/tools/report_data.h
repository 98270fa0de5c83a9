#pragma once
/// The data of a run report (doc/reports.md), written once, in one place, for `gvins scenario --out` and
/// `gvins eval --report`: report.json (the metrics, as `gvins eval --json`, plus what the figures need), CSV time
/// series and report.md. The figures and report.html are drawn from these files by tools/report/ (report_figures.h).
/// A run of hours writes the tables row by row as it goes instead (report_table_stream.h, through the row functions
/// below) and the rest at its end (writeReportSummary): the same bytes.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/measurements.h"
#include "gvins/estimator/frontend/keyframe_selector.h"
#include "gvins/tools/frame_record.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

/// One estimator time node (the newest node after an optimization) with the truth at its time and, when the run
/// computed it, the covariance of its pose tangent [δp (w, m), δθ (body, rad)] (OptimizationStats).
struct ReportNode {
  TimeNs t = 0;
  StampedPose est;
  StampedPose truth;
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
};

/// One GNSS epoch and its fix state (kNone during an outage).
struct ReportGnssEpoch {
  TimeNs t = 0;
  GnssFixState state = GnssFixState::kFixed;
};

/// One camera frame as the front-end saw it.
using ReportFrame = FrameRecord;

/// An accuracy bound checked against the run (a scenario's `expect:`).
struct ReportCheck {
  std::string name;
  double measured = 0.0;
  double bound = 0.0;
  bool ok() const { return measured <= bound; }
};

/// Which tables of a report have rows (what its figures, report.json and report.md list besides trajectory.csv).
struct ReportTables {
  bool nodes = false;
  bool covariance = false;  ///< some node carries a covariance (the ±3σ bands and the NEES)
  bool gnss = false;
  bool frames = false;
};

/// Everything a report shows. `truth` and `est` are the trajectories given to evaluateTrajectories with `options`,
/// and `result` is what it returned (the caller prints the same numbers).
struct ReportInput {
  std::string title;                                       ///< first line of report.md
  std::vector<std::pair<std::string, std::string>> facts;  ///< "what: value" lines under the title
  std::vector<StampedPose> truth;
  std::vector<StampedPose> est;
  std::optional<TimeNs> t0;  ///< time zero of the plots and tables (default: the first truth pose)
  EvalOptions options;
  EvalResult result;
  std::vector<ReportCheck> checks;    ///< may be empty
  std::vector<ReportNode> nodes;      ///< may be empty (no estimator at hand, e.g. gvins eval)
  std::vector<ReportGnssEpoch> gnss;  ///< may be empty
  std::vector<ReportFrame> frames;    ///< empty without a camera
  /// Set when the tables were written as the run went (ReportTableStream, report_table_stream.h): then truth, est,
  /// nodes, gnss and frames are empty and this says which tables there are; writeReportSummary writes the rest.
  std::optional<ReportTables> streamed_tables;
};

/// The tables `in` has: its streamed_tables, else what its vectors hold.
ReportTables reportTables(const ReportInput& in);

/// A figure of the report: its PNG file name and its caption.
struct ReportFigure {
  std::string file;
  std::string caption;
};

/// The figures the data of `in` supports, in report order: top view, position and attitude errors (with ±3σ bands
/// when the nodes carry covariances), NEES, GNSS fix state, landmarks and features per frame (with a camera).
std::vector<ReportFigure> reportFigures(const ReportInput& in);

/// Writes into `dir` (created): report.json, trajectory.csv (every associated pose), nodes.csv (when there are
/// nodes), gnss.csv (when there are epochs), frames.csv (when there are frames) and report.md, each whole or not at
/// all (writeFileAtomically). Column layouts: doc/reports.md. `figures_note`, when set, replaces the figures in
/// report.md by that text (the figures could not be drawn). Throws InputError on I/O failure.
void writeReportData(const std::string& dir, const ReportInput& in,
                     const std::optional<std::string>& figures_note = std::nullopt);

/// report.json and report.md of a report whose tables were written as the run went (in.streamed_tables set), into
/// `dir`, each whole or not at all: the same files writeReportData writes from the same data.
void writeReportSummary(const std::string& dir, const ReportInput& in,
                        const std::optional<std::string>& figures_note = std::nullopt);

/// The table rows of a report, as writeReportData writes them (with their '\n'), for writers that stream them:
/// the headers, one trajectory.csv row of an associated pose (truth and the estimate aligned as the absolute
/// errors use it) whose in_outage column says whether t lies in one of `outages`, one nodes.csv row of a node
/// aligned by `transform`, one gnss.csv row. Times relative to `t0`.
std::string trajectoryCsvHeader();
std::string trajectoryCsvRow(TimeNs t0, const std::vector<OutageInterval>& outages, const StampedPose& truth,
                             const StampedPose& aligned);
std::string nodesCsvHeader();
std::string nodesCsvRow(TimeNs t0, const Sim3Transform& transform, const ReportNode& node);
std::string gnssCsvHeader();
std::string gnssCsvRow(TimeNs t0, const ReportGnssEpoch& epoch);

/// Removes every file a report writes from `dir` (created if absent): a run that ends without a report leaves no
/// earlier one looking current.
void clearReport(const std::string& dir);

/// Only report.md (as writeReportData writes it): to replace the figures by a note when they could not be drawn.
void writeReportMarkdown(const std::string& dir, const ReportInput& in, const std::optional<std::string>& figures_note);

}  // namespace gvins::tools
