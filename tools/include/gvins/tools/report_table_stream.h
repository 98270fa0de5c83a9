#pragma once
/// The tables of a run report (trajectory.csv, nodes.csv, gnss.csv: doc/reports.md) written row by row as the run
/// goes (doc/memory.md, "gvins scenario --out"), so that a report of hours holds none of its rows: each row as
/// writeReportData writes it (the row functions of report_data.h), under NAME.partial until commit() renames it. For
/// an estimate evaluated without alignment against the truth at each of its poses (every pose is associated, the
/// alignment is the identity): `gvins scenario --out` in modes gins and gvins.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/tools/output_files.h"
#include "gvins/tools/report_data.h"

namespace gvins::tools {

class ReportTableStream {
 public:
  /// Clears an earlier report from `dir` (clearReport: a run killed later leaves none looking current) and opens
  /// the partial tables. Times of the rows are relative to `t0`. Throws InputError naming a file.
  ReportTableStream(const std::string& dir, TimeNs t0);

  /// The next pose of the estimate (increasing times) and the truth at its time. Its trajectory.csv row is written
  /// when the next pose comes or at commit(): only then is it known whether it is the last, whose in_outage column
  /// uses the outages of the whole estimate (outagesInside depends on its last pose). `outages_after_first`: the
  /// scenario's outages inside the data after the first pose (given with the first pose; outagesInside of the first
  /// pose and the end of the data), which say the same as the final ones for every pose but the last.
  void addPose(const StampedPose& truth, const StampedPose& est,
               const std::vector<OutageInterval>& outages_after_first);
  void addNode(const ReportNode& node);
  void addGnssEpoch(const ReportGnssEpoch& epoch);

  /// Writes the last pose's row with `outages` (those of the whole estimate: EvalOptions::outages) and renames the
  /// tables with rows to their final names (a table without rows is not written, as writeReportData writes none).
  /// Returns which there are, for ReportInput::streamed_tables.
  ReportTables commit(const std::vector<OutageInterval>& outages);

 private:
  TimeNs t0_;
  std::unique_ptr<StreamedOutputFile> trajectory_, nodes_, gnss_;
  std::vector<OutageInterval> outages_after_first_;
  std::optional<std::pair<StampedPose, StampedPose>> pending_;  // the newest pose (truth, estimate)
  ReportTables tables_;
};

}  // namespace gvins::tools
