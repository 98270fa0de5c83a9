// `gvins scenario`: simulate a scenario in-process, run the estimator, evaluate against the truth and check the
// scenario's `expect:` bounds (DESIGN §6). Exit code 0 only if every bound holds.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/dataset_writer.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/eval_report.h"
#include "gvins/tools/gins_run_scorer.h"
#include "gvins/tools/gins_output_stream.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/render_cache_option.h"
#include "gvins/tools/run_anomalies.h"
#include "gvins/tools/report_data.h"
#include "gvins/tools/report_figures.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/scenario_bounds.h"
#include "gvins/tools/run_truth_recorder.h"
#include "gvins/tools/scenario_report.h"
#include "gvins/tools/streamed_evaluation.h"
#include "gvins/tools/subcommands.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

namespace {
const char* const kUsage =
    "usage: gvins scenario SCENARIO [--seed N] [--mode gvins|vins|gins] [--config FILE] [--out DIR] [--json]\n"
    "                      [--no-report] [--no-sigma] [--render-cache DIR]\n"
    "\n"
    "Simulates SCENARIO in-process (no disk), runs the estimator on it, evaluates the estimate against the\n"
    "truth without alignment and checks the scenario's accuracy bounds: the stored distribution\n"
    "scenarios/bounds/NAME.MODE.yaml beside the scenario when it exists (doc/scenario_library.md), else the\n"
    "scenario's expect: block.\n"
    "\n"
    "options:\n"
    "  --seed N        sensor seed (default: the scenario's seeds.sensors, else seeds.scenario); the\n"
    "                  world (truth) keeps seeds.scenario\n"
    "  --mode MODE     gvins, vins or gins (default: gvins for a scenario with a camera, rendered in-process\n"
    "                  (needs OSMesa or EGL); else gins)\n"
    "  --config FILE   YAML (sections estimator, frontend) over what the scenario's dataset implies\n"
    "  --out DIR       also write the dataset (DIR/dataset), the estimator output (DIR/estimate) and the\n"
    "                  report (DIR/report: report.html with the figures, report.md, report.json, CSVs)\n"
    "  --no-report     with --out: no DIR/report\n"
    "  --no-sigma      no covariances (no ±3σ bands or NEES in the report; the estimate is the same)\n"
    "  --json          print the evaluation as JSON instead of the table\n"
    "  --render-cache DIR  read rendered camera frames from DIR and store new ones there (default:\n"
    "                  $GVINS_RENDER_CACHE, else off); frames depend on the scene, truth, camera and\n"
    "                  seeds.camera, not on --seed, so a study over --seed renders each frame once\n"
    "  --help          this text\n"
    "exit codes: 0 all bounds hold, 1 an accuracy bound missed, 2 bad input or usage, or no estimate\n"
    "(the estimator never initialized: the reason is printed)\n";

struct ScenarioArgs {
  std::string scenario;
  std::optional<uint64_t> seed;
  std::optional<std::string> config;
  std::optional<std::string> out;
  std::optional<std::string> mode;
  std::optional<std::string> render_cache;
  bool json = false;
  bool report = true;  ///< with --out: write DIR/report
  bool sigma = true;   ///< the report's σ bands: the window computes the newest pose's covariance
};

/// Each `expect:` bound and the measured value it is checked against.
std::vector<ReportCheck> checkBounds(const sim::ExpectConfig& expect, const EvalResult& r) {
  std::vector<ReportCheck> checks;
  if (expect.ate_position >= 0.0) checks.push_back({"ATE position RMSE (m)", r.ate_m.rmse, expect.ate_position});
  if (expect.ate_attitude >= 0.0) {
    checks.push_back({"ARE RMSE (deg)", r.are_deg.rmse, expect.ate_attitude * kRadToDeg});
  }
  if (expect.max_outage_drift >= 0.0 && !r.outages.outages.empty()) {
    double worst = 0.0;
    for (const OutageDrift& d : r.outages.outages) worst = std::max(worst, d.max_horizontal_m);
    checks.push_back({"max outage drift (m)", worst, expect.max_outage_drift});
  }
  if (expect.rte_percent >= 0.0) {
    for (const RelativeErrorAtDistance& rel : r.relative) {
      if (rel.rte_percent.n == 0) continue;  // no pair at this distance
      char name[64];
      std::snprintf(name, sizeof name, "RTE %.0f m mean (%%)", rel.distance_m);
      checks.push_back({name, rel.rte_percent.mean, expect.rte_percent});
    }
  }
  return checks;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// The lines under the report's title: what was run, on what, how fast, and what the estimator met.
std::vector<std::pair<std::string, std::string>> scenarioFacts(const ScenarioArgs& a, const sim::Scenario& sc,
                                                               const sim::Simulator& sim, const GinsRunResult& run,
                                                               const RunConfig& cfg) {
  std::vector<std::pair<std::string, std::string>> f;
  f.push_back({"scenario", a.scenario + " (" + sc.name + "), sensor seed " + std::to_string(sc.seed)});
  f.push_back({"run", fmt("%.1f s of data", run.data_seconds) + fmt(", %.1f m travelled", sim.truth().totalDistance()) +
                          fmt("; processed in %.2f s", run.wall_seconds) +
                          fmt(" (%.0fx real time)", run.wall_seconds > 0 ? run.data_seconds / run.wall_seconds : 0.0)});
  f.push_back({"estimator", "mode " + toString(cfg.estimator.mode) + ", " + toString(run.status) + "; " +
                                (a.config ? "--config " + *a.config : std::string("the scenario's settings"))});
  std::string anomalies = formatAnomalies(runAnomalies(run, cfg.estimator));
  const std::string prefix = "anomalies: ";
  if (anomalies.rfind(prefix, 0) == 0) anomalies.erase(0, prefix.size());
  f.push_back({"anomalies", anomalies});
  f.push_back({"σ", cfg.estimator.compute_covariance
                        ? std::string("the sliding window's covariance of the newest pose after each optimization")
                        : std::string("not computed (--no-sigma)")});
  if (cfg.estimator.mode == EstimatorMode::kVins)
    f.push_back({"alignment", "position + yaw (posyaw), as the paper scores IC-VINS"});
  return f;
}

/// The dataset's records of a streamed `--out` run (doc/memory.md): each goes to its line of DIR/dataset as the
/// simulation makes it, and each GNSS epoch's fix state to the report too (when there is one).
class DatasetAndReportSink final : public sim::GeneratedRecordSink {
 public:
  DatasetAndReportSink(sim::DatasetWriter& dataset, GnssEpochObserver* report) : dataset_(dataset), report_(report) {}
  void imuRecord(const ImuSample& r) override { dataset_.imuRecord(r); }
  void imuSampleTaken(const sim::ImuErrorTruth& e) override { dataset_.imuSampleTaken(e); }
  void imuLogEnded(const sim::ClockLogCounts& c) override { dataset_.imuLogEnded(c); }
  void odometer(const OdometerSample& s) override { dataset_.odometer(s); }
  void gnssEpoch(const sim::GnssEpochTruth& g) override {
    dataset_.gnssEpoch(g);
    if (report_ != nullptr) report_->gnssEpoch(g);
  }
  void gnssFix(const GnssFix& f) override { dataset_.gnssFix(f); }

 private:
  sim::DatasetWriter& dataset_;
  GnssEpochObserver* report_;
};

/// Writes the report folder and draws its figures; a figure failure is said in one line, never an error.
/// With --json the line goes to stderr, so that stdout stays one JSON object.
void writeReport(const std::string& dir, const ReportInput& in, bool json) {
  if (in.streamed_tables) {
    writeReportSummary(dir, in);  // the tables were written as the run went
  } else {
    writeReportData(dir, in);
  }
  const FiguresOutcome fig = drawReportFigures(dir);
  if (!fig.ok) writeReportMarkdown(dir, in, "The figures were not drawn: " + fig.message + ".");
  const std::string line = fig.ok ? fig.message : "report: " + dir + "/report.md (" + fig.message + ")";
  std::fprintf(json ? stderr : stdout, "%s%s\n", json ? "" : "\n", line.c_str());
}

int runScenario(const ScenarioArgs& a) {
  sim::Scenario sc = sim::loadScenario(a.scenario);
  if (a.seed) sc.seed = *a.seed;
  sc.render_cache = renderCacheFolder(a.render_cache);
  // Every scenario is simulated as the estimator reads it (a camera's frames rendered as the stream reaches them, a
  // generated world made from truths of its own) and scored as the run goes, as a Monte Carlo worker does
  // (doc/memory.md, "Studies of long logs"): no simulated record is held, nor the run's records, only the errors of
  // every pose and relative pair, taken as they pass, for the table (its medians are over all of them). With --out,
  // the dataset's records and frames go to DIR/dataset as they are made, the outputs to DIR/estimate as `gvins run`
  // writes them, and the report's tables are written row by row. Mode vins is aligned over the whole trajectory
  // after the run: it keeps the run's records and the truth at each pose and node, taken as the run goes
  // (RunTruthRecorder), and is scored, tabled and reported from them at the end.
  sim::Simulator simulator(sc, {}, sim::SimulatorStorage::kStreamed);

  // The configuration a run on the written dataset would get (the same sensors.yaml, the same route).
  RunConfig cfg = runConfigForDataset(simulator.sensors(), a.config);
  applyMode(&cfg, a.mode, cfg.camera.has_value());
  // One source of bounds: a scenario with a stored distribution must not carry expect: numbers besides it.
  const std::optional<StoredBounds> bounds = findBounds(a.scenario, toString(cfg.estimator.mode));
  const sim::ExpectConfig& e = sc.expect;
  if (bounds && (e.ate_position >= 0 || e.ate_attitude >= 0 || e.max_outage_drift >= 0 || e.rte_percent >= 0)) {
    throw InputError(a.scenario, 0, "expect",
                     "the scenario has an expect: block and stored bounds (" + bounds->source +
                         "); bounds come from one place: remove the expect: block");
  }
  // The report's ±3σ bands need the window's covariance; computing it leaves the estimate bit for bit unchanged
  // (tests/scenario/report_sigma_test.cpp) and costs time (doc/reports.md).
  const bool aligned = cfg.estimator.mode == EstimatorMode::kVins;
  const bool report = a.out && a.report;
  if (report && a.sigma) cfg.estimator.compute_covariance = true;

  // With --out: the dataset, the report's tables and the estimate (but mode vins's) are written as the run goes.
  std::optional<sim::DatasetWriter> dataset;
  std::optional<ScenarioReportRecorder> report_recorder;
  std::optional<DatasetAndReportSink> sink;
  std::optional<GinsOutputStream> estimate;
  std::optional<GinsRunScorer> scorer;
  std::optional<RunTruthRecorder> kept_truth;  // mode vins: the truth the kept records are scored on
  if (aligned) {
    kept_truth.emplace(simulator);
  } else {
    scorer.emplace(simulator);
  }
  if (a.out) {
    const std::filesystem::path dir(*a.out);
    dataset.emplace(simulator, (dir / "dataset").string());
    if (report && scorer) report_recorder.emplace(simulator, (dir / "report").string(), &*scorer);
    GnssEpochObserver* epochs = nullptr;
    if (report_recorder) epochs = &*report_recorder;
    if (kept_truth) epochs = &*kept_truth;
    sink.emplace(*dataset, epochs);
    if (scorer) estimate.emplace((dir / "estimate").string(), cfg);
  }
  std::unique_ptr<MeasurementStream> stream;
  const sim::CameraMeasurementStream* camera_stream = nullptr;
  if (a.out && sim::scenarioHasCamera(sc)) {
    // The dataset's frames are rendered once, as the stream reaches them, for the dataset and (in a camera mode)
    // the estimator alike.
    auto s = std::make_unique<sim::CameraMeasurementStream>(simulator, &*sink, &*dataset);
    camera_stream = s.get();
    stream = std::move(s);
  } else if (a.out) {
    stream = simulator.stream(&*sink);
  } else if (cfg.estimator.mode != EstimatorMode::kGins && cfg.camera) {
    // With a camera fused, the frames are rendered in-process and streamed with the other measurements.
    auto s = std::make_unique<sim::CameraMeasurementStream>(simulator);
    camera_stream = s.get();
    stream = std::move(s);
  } else {
    stream = simulator.stream();
  }
  std::optional<StreamedEvaluation> table;  // but in mode vins: the table's evaluation, made as the run goes
  GinsRunOptions run_options;
  if (kept_truth) run_options.observer = &*kept_truth;
  if (scorer) {
    table.emplace();
    scorer->recordTableInto(&*table);
    run_options.observer = report_recorder ? static_cast<GinsRunObserver*>(&*report_recorder) : &*scorer;
    run_options.keep_records = false;
    if (estimate) run_options.output = &*estimate;
  }
  GinsRunResult ran = runGins(*stream, cfg, run_options);
  if (dataset) {
    // The processing time is the estimator's and the simulation's, not the dataset's.
    ran.wall_seconds = std::max(0.0, ran.wall_seconds - dataset->busySeconds());
    while (stream->next()) {  // the dataset holds every record, also those after the estimator's last
    }
    dataset->finish();
  }
  if (camera_stream != nullptr && !sc.render_cache.empty()) {
    std::printf("%s\n", formatRenderCacheStats(sc.render_cache, camera_stream->camera().cacheStats()).c_str());
  }
  ran.inputs.source = "scenario " + sc.name + " seed " + std::to_string(sc.seed) + ", simulated in-process";
  ran.inputs.config_source = a.config ? "estimator YAML " + *a.config + " over the scenario's settings"
                                      : "the settings the scenario implies (no --config)";
  if (!ran.failure.empty()) {
    const GinsRunResult& run = ran;
    // Nothing to evaluate: not a missed bound but no estimate at all.
    if (a.out) {
      const std::filesystem::path dir(*a.out);
      if (estimate) {
        estimate->finish(run);
      } else {
        writeGinsOutputs((dir / "estimate").string(), run, cfg);
      }
      if (a.report) clearReport((dir / "report").string());  // no estimate, no report: none of an earlier run
    }
    std::printf("scenario %s (seed %llu): no estimate\n%s", sc.name.c_str(),
                static_cast<unsigned long long>(sc.seed), formatRunSummary(run, cfg.estimator, "  ").c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "gvins scenario: no output: %s\n", run.failure.c_str());
    return kExitUsage;
  }

  // The scores (the same figures either way: tests/tools/gins_run_scorer_test.cpp); the run moves into them.
  const GinsSeedFigures figures =
      scorer ? scorer->finish(std::move(ran)) : kept_truth->score(std::move(ran), cfg.estimator.mode, 0.0);
  const GinsRunResult& run = figures.run;
  // The table: evaluateTrajectories of every pose against the truth at it, made as the run went (the same numbers:
  // tests/tools/streamed_evaluation_test.cpp) or from the kept trajectory.
  EvalOptions eval_options;
  EvalResult result;
  if (table) {
    result = table->finish();
    if (report_recorder) eval_options = scenarioEvalOptions(simulator, report_recorder->estimateEnds());
  } else {
    eval_options = scenarioEvalOptions(simulator, run.trajectory, AlignmentMode::kPosYaw);
    result = evaluateTrajectories(kept_truth->truth(), run.trajectory, eval_options);
  }

  if (estimate) {
    estimate->finish(run);
  } else if (a.out) {
    writeGinsOutputs((std::filesystem::path(*a.out) / "estimate").string(), run, cfg);
  }

  std::printf("scenario %s (seed %llu): %.1f s of data, %.1f m, processed in %.2f s (%.0fx real time)\n",
              sc.name.c_str(), static_cast<unsigned long long>(sc.seed), run.data_seconds,
              simulator.truth().totalDistance(), run.wall_seconds,
              run.wall_seconds > 0.0 ? run.data_seconds / run.wall_seconds : 0.0);
  std::printf("estimator: %s; %s\n\n", toString(run.status).c_str(),
              formatAnomalies(runAnomalies(run, cfg.estimator)).c_str());
  std::fputs(a.json ? formatEvalJson(result).c_str() : formatEvalTable(result).c_str(), stdout);
  if (!a.json && !figures.calibration_time_s.empty()) {
    // What sensors.yaml stated (the first solve holds it) and where the online estimation ended, against the truth.
    std::printf("\ncamera calibration minus truth   t_b_c (m)  R_b_c (deg)  td (ms)\n");
    std::printf("  stated in sensors.yaml      %10.4f %12.3f %8.2f\n", figures.extrinsic_translation_error_m.front(),
                figures.extrinsic_rotation_error_deg.front(), figures.td_error_ms.front());
    std::printf("  estimated at the end        %10.4f %12.3f %8.2f%s\n", figures.extrinsic_translation_error_m.back(),
                figures.extrinsic_rotation_error_deg.back(), figures.td_error_ms.back(),
                figures.calibration_estimated.back() ? "" : " (never released: held at sensors.yaml)");
  }

  // The bounds: the stored distribution of the scenario in this mode (scenarios/bounds/), else its expect: block.
  std::vector<ReportCheck> checks;
  if (bounds) {
    checks = checkStoredBounds(*bounds, scenarioMetrics(figures));
    std::printf("\nbounds: %s (%s over seeds %llu..%llu, commit %s, %s)\n", bounds->source.c_str(),
                bounds->rule.text().c_str(), static_cast<unsigned long long>(bounds->seeds.front()),
                static_cast<unsigned long long>(bounds->seeds.back()), bounds->commit.c_str(), bounds->date.c_str());
    if (bounds->scenario_hash != montecarlo::fileContentHash(a.scenario)) {
      std::printf("  note: %s changed since these bounds were derived: regenerate them (tools/regenerate_bounds.sh)\n",
                  a.scenario.c_str());
    }
  } else {
    checks = checkBounds(sc.expect, result);
    if (!checks.empty()) std::printf("\nexpect:\n");
  }
  bool all_ok = true;
  for (const ReportCheck& c : checks) {
    std::printf("  %-28s %10.4f <= %-10.4f %s\n", c.name.c_str(), c.measured, c.bound, c.ok() ? "ok" : "MISSED");
    all_ok = all_ok && c.ok();
  }
  if (report) {
    ReportInput in = report_recorder ? report_recorder->finish(eval_options, result)
                                     : kept_truth->reportInput(run, eval_options, result);
    in.title = "gvins scenario " + sc.name + ", seed " + std::to_string(sc.seed) + ", mode " +
               toString(cfg.estimator.mode);
    in.facts = scenarioFacts(a, sc, simulator, run, cfg);
    in.checks = checks;
    if (bounds) {
      in.facts.push_back({"bounds", bounds->source + ": " + bounds->rule.text() + " of the stored distribution over " +
                                        std::to_string(bounds->seeds.size()) + " seeds (commit " + bounds->commit +
                                        ", " + bounds->date + ")"});
    }
    writeReport((std::filesystem::path(*a.out) / "report").string(), in, a.json);
  } else if (a.out && std::filesystem::exists(std::filesystem::path(*a.out) / "report")) {
    clearReport((std::filesystem::path(*a.out) / "report").string());  // --no-report: none of an earlier run either
  }
  return all_ok ? kExitOk : kExitAccuracy;
}
}  // namespace

int runScenarioCommand(const Args& args) {
  ScenarioArgs a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (arg == "--json") {
      a.json = true;
      continue;
    }
    if (arg == "--no-report" || arg == "--no-sigma") {
      (arg == "--no-report" ? a.report : a.sigma) = false;
      continue;
    }
    if (arg == "--seed" || arg == "--config" || arg == "--out" || arg == "--mode" || arg == "--render-cache") {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "gvins scenario: %s needs a value\n%s", arg.c_str(), kUsage);
        return kExitUsage;
      }
      const std::string& v = args[++i];
      if (arg == "--seed") {
        a.seed = sim::parseSeed(v);  // no sign, no overflow: never wrapped or capped
        if (!a.seed) {
          std::fprintf(stderr, "gvins scenario: --seed: expected an integer in [0, 18446744073709551615], got '%s'\n",
                       v.c_str());
          return kExitUsage;
        }
      } else if (arg == "--config") {
        a.config = v;
      } else if (arg == "--mode") {
        a.mode = v;
      } else if (arg == "--render-cache") {
        a.render_cache = v;
      } else {
        a.out = v;
      }
      continue;
    }
    if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "gvins scenario: unknown option '%s'\n%s", arg.c_str(), kUsage);
      return kExitUsage;
    }
    if (!a.scenario.empty()) {
      std::fprintf(stderr, "gvins scenario: more than one scenario given\n%s", kUsage);
      return kExitUsage;
    }
    a.scenario = arg;
  }
  if (a.scenario.empty()) {
    std::fprintf(stderr, "gvins scenario: no scenario file given\n%s", kUsage);
    return kExitUsage;
  }
  try {
    return runScenario(a);
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins scenario: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace gvins::tools
