#include "gvins/tools/report_table_stream.h"

#include <filesystem>

#include "gvins/common/error.h"

namespace gvins::tools {

ReportTableStream::ReportTableStream(const std::string& dir, TimeNs t0) : t0_(t0) {
  clearReport(dir);
  const std::filesystem::path d(dir);
  trajectory_ = std::make_unique<StreamedOutputFile>((d / "trajectory.csv").string());
  nodes_ = std::make_unique<StreamedOutputFile>((d / "nodes.csv").string());
  gnss_ = std::make_unique<StreamedOutputFile>((d / "gnss.csv").string());
  trajectory_->write(trajectoryCsvHeader());
  nodes_->write(nodesCsvHeader());
  gnss_->write(gnssCsvHeader());
}

void ReportTableStream::addPose(const StampedPose& truth, const StampedPose& est,
                                const std::vector<OutageInterval>& outages_after_first) {
  if (pending_) {
    trajectory_->write(trajectoryCsvRow(t0_, outages_after_first_, pending_->first, pending_->second));
  } else {
    outages_after_first_ = outages_after_first;
  }
  pending_.emplace(truth, Sim3Transform{}.apply(est));  // aligned as writeReportData aligns: the identity
}

void ReportTableStream::addNode(const ReportNode& node) {
  // Without alignment: the identity transform, through the same row function as an aligned report.
  nodes_->write(nodesCsvRow(t0_, Sim3Transform{}, node));
  tables_.nodes = true;
  tables_.covariance = tables_.covariance || node.covariance.has_value();
}

void ReportTableStream::addGnssEpoch(const ReportGnssEpoch& epoch) {
  gnss_->write(gnssCsvRow(t0_, epoch));
  tables_.gnss = true;
}

ReportTables ReportTableStream::commit(const std::vector<OutageInterval>& outages) {
  if (pending_) trajectory_->write(trajectoryCsvRow(t0_, outages, pending_->first, pending_->second));
  pending_.reset();
  trajectory_->commit();  // written whatever its rows, as writeReportData writes it
  if (tables_.nodes) {
    nodes_->commit();
  } else {
    nodes_->discard();
  }
  if (tables_.gnss) {
    gnss_->commit();
  } else {
    gnss_->discard();
  }
  return tables_;
}

}  // namespace gvins::tools
