// The report tables written as a run goes (ScenarioReportRecorder, ReportTableStream: doc/memory.md) against the
// tables writeReportData writes from the same run's kept records (scenarioReportInput on the scenario simulated
// whole): trajectory.csv, nodes.csv (σ and NEES included), gnss.csv, report.json and report.md, byte for byte. One
// run on a streamed simulation (a 20 s truth window) feeds both, so that the covariances are the same bits; the
// scenario has GNSS outages, whose in_outage column depends on the estimate's last pose (ci_outage).
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/report_data.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/scenario_report.h"
#include "gvins/tools/trajectory_metrics.h"
#include "../common/file_contents.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

// Hands the simulation's GNSS epochs to the report, as `gvins scenario --out` does beside its dataset writer.
class EpochsToReport final : public sim::GeneratedRecordSink {
 public:
  explicit EpochsToReport(ScenarioReportRecorder& report) : report_(report) {}
  void imuRecord(const ImuSample&) override {}
  void imuSampleTaken(const sim::ImuErrorTruth&) override {}
  void imuLogEnded(const sim::ClockLogCounts&) override {}
  void odometer(const OdometerSample&) override {}
  void gnssEpoch(const sim::GnssEpochTruth& g) override { report_.gnssEpoch(g); }
  void gnssFix(const GnssFix&) override {}

 private:
  ScenarioReportRecorder& report_;
};

TEST(ScenarioReportStream, TablesAreTheWholeReportsByteForByte) {
  const std::string file = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_outage.yaml";
  const sim::Simulator whole(sim::loadScenario(file, GVINS_SOURCE_DIR));
  const sim::Simulator streamed(sim::loadScenario(file, GVINS_SOURCE_DIR), {}, sim::SimulatorStorage::kStreamed, 20.0);
  const fs::path whole_dir = test::clearedScratchPath("report_stream_whole");
  const fs::path streamed_dir = test::clearedScratchPath("report_stream_streamed");

  RunConfig cfg = runConfigForDataset(streamed.sensors(), std::nullopt);
  applyMode(&cfg, std::string("gins"), false);
  cfg.estimator.compute_covariance = true;  // nodes.csv's σ and NEES columns
  ScenarioReportRecorder recorder(streamed, streamed_dir.string(), nullptr);
  EpochsToReport sink(recorder);
  const std::unique_ptr<MeasurementStream> stream = streamed.stream(&sink);
  GinsRunOptions options;
  options.observer = &recorder;  // and the records kept, for the whole report
  const GinsRunResult run = runGins(*stream, cfg, options);
  while (stream->next()) {  // the epochs after the estimator's last record
  }
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  ASSERT_GT(run.trajectory.size(), 100u);

  const EvalOptions eval_options = scenarioEvalOptions(whole, run.trajectory);
  ASSERT_FALSE(eval_options.outages.empty());  // the in_outage column is exercised
  const EvalResult result = evaluateTrajectories(truthAt(whole, run.trajectory), run.trajectory, eval_options);
  ReportInput whole_in = scenarioReportInput(whole, run, eval_options, result);
  whole_in.title = "t";
  writeReportData(whole_dir.string(), whole_in);

  const EvalOptions streamed_options = scenarioEvalOptions(streamed, recorder.estimateEnds());
  ASSERT_EQ(streamed_options.outages.size(), eval_options.outages.size());
  ReportInput streamed_in = recorder.finish(streamed_options, result);
  ASSERT_TRUE(streamed_in.streamed_tables.has_value());
  EXPECT_TRUE(streamed_in.truth.empty() && streamed_in.est.empty() && streamed_in.nodes.empty());
  EXPECT_TRUE(streamed_in.streamed_tables->covariance);
  streamed_in.title = "t";
  writeReportSummary(streamed_dir.string(), streamed_in);

  const std::set<std::string> names = test::fileNamesIn(whole_dir);
  EXPECT_EQ(names, (std::set<std::string>{"gnss.csv", "nodes.csv", "report.json", "report.md", "trajectory.csv"}));
  ASSERT_EQ(names, test::fileNamesIn(streamed_dir));
  for (const std::string& f : names) {
    const std::string a = test::fileBytes(whole_dir / f), b = test::fileBytes(streamed_dir / f);
    EXPECT_TRUE(a == b) << f << " differs (" << a.size() << " and " << b.size() << " bytes)";
  }
  fs::remove_all(whole_dir);
  fs::remove_all(streamed_dir);
}

}  // namespace
}  // namespace gvins::tools
