// `gvins montecarlo`: a study over sensor seeds with the local engine (one child process per seed) or submitted
// to Slurm as a job array, resumable, aggregated into summary.json / summary.md with plots (doc/montecarlo.md,
// doc/slurm.md). The parts live in tools/montecarlo/: the study settings, the per-seed worker, the engines, the
// aggregation and the comparison.
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/compare.h"
#include "gvins/tools/montecarlo/local_engine.h"
#include "gvins/tools/montecarlo/seed_worker.h"
#include "gvins/tools/montecarlo/slurm_engine.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/scenario_bounds.h"
#include "gvins/tools/render_cache_option.h"
#include "gvins/tools/report_figures.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/subcommands.h"

namespace gvins::tools {

namespace mc = montecarlo;
namespace fs = std::filesystem;

namespace {

const char* const kUsage =
    "usage: gvins montecarlo SCENARIO (--runs N | --seeds A:B) --out DIR [options]\n"
    "       gvins montecarlo --aggregate DIR\n"
    "       gvins montecarlo --derive-bounds DIR --write FILE [--rule max*1.5] [--commit TEXT]\n"
    "\n"
    "Runs SCENARIO once per sensor seed (the world keeps seeds.scenario), each seed simulated, estimated and\n"
    "scored in a worker process of its own, and aggregates the results: DIR/summary.json, DIR/summary.md,\n"
    "DIR/plots/. Each seed's result is written whole (DIR/seeds/seed_S.json, with its log seed_S.log); an\n"
    "interrupted study resumes with the same command. See doc/montecarlo.md.\n"
    "\n"
    "options:\n"
    "  --runs N              seeds 1..N (with --seeds: must equal B - A + 1)\n"
    "  --seeds A:B           seeds A..B (inclusive)\n"
    "  --out DIR             the study folder (created; an existing study there is resumed)\n"
    "  --jobs J              worker processes at a time (default: the CPUs this process may use); each worker\n"
    "                        gets LP_NUM_THREADS = max(1, CPUs / J) rendering threads\n"
    "  --mode MODE           gvins, vins or gins (default: gvins with a camera in the scenario, else gins)\n"
    "  --config FILE         estimator/front-end YAML (sections estimator, frontend), as gvins scenario --config\n"
    "  --compare FA FB       two studies, DIR/a with --config FA and DIR/b with --config FB, over the same seeds,\n"
    "                        and their paired differences (DIR/compare.md, DIR/compare.json)\n"
    "  --divergence-m X      a seed whose position error exceeds X m diverged (default 10)\n"
    "  --timeout S           per-seed time limit in s (default 60 + 20 x the scenario's duration)\n"
    "  --retry-failed        rerun seeds recorded as crashed, timed out, error or no estimate (default: kept)\n"
    "  --no-plots            do not draw DIR/plots and DIR/report.html (tools/report/, matplotlib)\n"
    "  --render-cache DIR    camera frames cache shared by the seeds (default: $GVINS_RENDER_CACHE, else\n"
    "                        DIR/render_cache of the study): frames do not depend on the sensor seed, so each is\n"
    "                        rendered once (doc/camera_pipeline.md)\n"
    "  --engine local|slurm  local (default): worker processes on this machine; slurm: submit a job array and an\n"
    "                        aggregation job with sbatch instead (doc/slurm.md). Slurm options:\n"
    "  --partition P         sbatch --partition of every job (default: the cluster's default partition)\n"
    "  --time T              sbatch --time of every job, Slurm's format (30, 2:00:00, 1-0; default: the partition's)\n"
    "  --array-chunk K       seeds per array task, run one after the other (default 1)\n"
    "  --cpus-per-task C     sbatch --cpus-per-task; a task runs C of its seeds at once (default 1)\n"
    "  --mem M               sbatch --mem of every job (e.g. 2G; default: the cluster's)\n"
    "  --sbatch-arg OPT      one more sbatch option for every job (--account=x, --qos=y); repeatable\n"
    "  --slurm-bin DIR       folder of sbatch, squeue, sacct, scontrol (default: $GVINS_SLURM_BIN, else PATH)\n"
    "  --dry-run             print the batch scripts and the sbatch commands; write and submit nothing\n"
    "  --wait                block until the aggregation job has ended, then print the summary (exit code as a\n"
    "                        local study: 0 every seed ok, 1 not); 3 when --wait-timeout S passes first\n"
    "  --wait-timeout S      at most S seconds of --wait (default: no limit)\n"
    "ablations (recorded in the study; every seed gets them):\n"
    "  --outages SPEC        GNSS outages replacing the scenario's: none, or START:LENGTH:PERIOD in s (PERIOD 0:\n"
    "                        one outage)\n"
    "  --odometer on|off     the estimator uses the odometer or not\n"
    "  --earth-rotation on|off   Earth rotation in mechanization and preintegration\n"
    "  --ins-aiding on|off   INS prediction of the feature flow in tracking (camera modes)\n"
    "  --noise-scale K       IMU noise x K, simulated and assumed alike\n"
    "  --truth-noise-scale K simulated IMU noise x K over what the estimator assumes (mismatch)\n"
    "  --aggregate DIR       recompute the reports of a study (or comparison) folder from its files alone\n"
    "  --derive-bounds DIR   the accuracy bounds of a finished study (every seed ok, no --config, no ablation):\n"
    "                        --write FILE the stored distribution and its bounds (scenarios/bounds/NAME.MODE.yaml,\n"
    "                        read by gvins scenario and the scenario tests; doc/scenario_library.md);\n"
    "                        --rule STAT*F with STAT max or p95 (default max*1.5); --commit the source commit\n"
    "                        to record (tools/regenerate_bounds.sh passes git's)\n"
    "  --help                this text\n"
    "exit codes: 0 every seed ok; 1 the study finished but some seeds failed or diverged (or, --aggregate, are\n"
    "missing); 2 bad input or usage (sbatch missing or refusing); 3 --wait timed out (the jobs go on); 128 +\n"
    "signal when interrupted (rerun the same command to resume). --engine slurm without --wait: 0 once submitted\n";

struct McArgs {
  std::string scenario;
  std::optional<uint64_t> runs;
  std::optional<std::pair<uint64_t, uint64_t>> seeds;
  std::optional<std::string> out, mode, config, aggregate, worker;
  std::optional<std::string> derive_bounds, write, rule, commit;
  std::optional<std::pair<std::string, std::string>> compare;
  std::optional<uint64_t> worker_seed;
  std::optional<int> jobs;
  double divergence_m = 10.0;
  std::optional<double> timeout_s;
  bool retry_failed = false;
  bool plots = true;
  mc::StudyAblation ablation;
  bool slurm = false;  ///< --engine slurm
  mc::SlurmOptions slurm_options;
  bool dry_run = false, wait = false;
  double wait_timeout_s = 0.0;
  std::optional<std::string> task;  ///< --task DIR: the entry point of an array task
  std::optional<uint64_t> task_index, array_chunk, cpus_per_task;
};

int usageError(const std::string& message) {
  std::fprintf(stderr, "gvins montecarlo: %s\n(gvins montecarlo --help for the options)\n", message.c_str());
  return kExitUsage;
}

std::optional<double> parseNumber(const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<bool> parseOnOff(const std::string& v) {
  if (v == "on") return true;
  if (v == "off") return false;
  return std::nullopt;
}

/// Parses the command line; returns an exit code when it is wrong (message printed) or nullopt.
std::optional<int> parseArgs(const Args& args, McArgs* a, bool* help) {
  auto value = [&](size_t& i) -> std::optional<std::string> {
    if (i + 1 >= args.size()) return std::nullopt;
    return args[++i];
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      *help = true;
      return std::nullopt;
    }
    if (arg == "--retry-failed") {
      a->retry_failed = true;
      continue;
    }
    if (arg == "--no-plots") {
      a->plots = false;
      continue;
    }
    if (arg == "--dry-run" || arg == "--wait") {
      (arg == "--wait" ? a->wait : a->dry_run) = true;
      continue;
    }
    if (arg == "--compare") {
      if (i + 2 >= args.size()) return usageError("--compare needs two configuration files");
      a->compare = {args[i + 1], args[i + 2]};
      i += 2;
      continue;
    }
    if (!arg.empty() && arg[0] == '-') {
      static const std::vector<std::string> kValued = {
          "--runs",        "--seeds",       "--out",          "--mode",         "--config",     "--aggregate",
          "--worker",      "--seed",        "--jobs",         "--divergence-m", "--timeout",    "--engine",
          "--outages",     "--odometer",    "--earth-rotation", "--ins-aiding", "--noise-scale", "--truth-noise-scale",
          "--render-cache", "--partition",  "--time",         "--array-chunk",  "--cpus-per-task", "--mem",
          "--sbatch-arg",  "--slurm-bin",   "--wait-timeout", "--task",         "--task-index", "--derive-bounds",
          "--write",       "--rule",        "--commit"};
      if (std::find(kValued.begin(), kValued.end(), arg) == kValued.end()) {
        return usageError("unknown option '" + arg + "'");
      }
      const std::optional<std::string> v = value(i);
      if (!v) return usageError(arg + " needs a value");
      if (arg == "--runs") {
        a->runs = sim::parseSeed(*v);
        if (!a->runs || *a->runs == 0) return usageError("--runs: expected a positive integer, got '" + *v + "'");
        if (*a->runs > 10000000) return usageError("--runs " + *v + ": more than 10^7 seeds");
      } else if (arg == "--seeds" || arg == "--seed") {
        if (arg == "--seed") {
          a->worker_seed = sim::parseSeed(*v);
          if (!a->worker_seed) return usageError("--seed: expected an unsigned integer, got '" + *v + "'");
          continue;
        }
        const size_t colon = v->find(':');
        const std::optional<uint64_t> lo =
            colon == std::string::npos ? std::nullopt : sim::parseSeed(v->substr(0, colon));
        const std::optional<uint64_t> hi =
            colon == std::string::npos ? std::nullopt : sim::parseSeed(v->substr(colon + 1));
        if (!lo || !hi) return usageError("--seeds: expected A:B with unsigned integers A <= B, got '" + *v + "'");
        if (*hi < *lo) return usageError("--seeds " + *v + ": the last seed is below the first");
        if (*hi - *lo >= 10000000) return usageError("--seeds " + *v + ": more than 10^7 seeds");
        a->seeds = {{*lo, *hi}};
      } else if (arg == "--out") {
        a->out = *v;
      } else if (arg == "--mode") {
        a->mode = *v;
      } else if (arg == "--config") {
        a->config = *v;
      } else if (arg == "--aggregate") {
        a->aggregate = *v;
      } else if (arg == "--derive-bounds") {
        a->derive_bounds = *v;
      } else if (arg == "--write") {
        a->write = *v;
      } else if (arg == "--rule") {
        a->rule = *v;
      } else if (arg == "--commit") {
        a->commit = *v;
      } else if (arg == "--worker") {
        a->worker = *v;
      } else if (arg == "--jobs") {
        const std::optional<uint64_t> j = sim::parseSeed(*v);
        if (!j || *j == 0 || *j > 1024) return usageError("--jobs: expected an integer in 1..1024, got '" + *v + "'");
        a->jobs = static_cast<int>(*j);
      } else if (arg == "--divergence-m") {
        const std::optional<double> x = parseNumber(*v);
        if (!x || *x <= 0.0)
          return usageError("--divergence-m: expected a positive number of metres, got '" + *v + "'");
        a->divergence_m = *x;
      } else if (arg == "--timeout") {
        const std::optional<double> x = parseNumber(*v);
        if (!x || *x <= 0.0) return usageError("--timeout: expected a positive number of seconds, got '" + *v + "'");
        a->timeout_s = *x;
      } else if (arg == "--engine") {
        if (*v != "local" && *v != "slurm") return usageError("--engine: expected local or slurm, got '" + *v + "'");
        a->slurm = *v == "slurm";
      } else if (arg == "--partition") {
        a->slurm_options.partition = *v;
      } else if (arg == "--time") {
        a->slurm_options.time = *v;
      } else if (arg == "--mem") {
        a->slurm_options.mem = *v;
      } else if (arg == "--sbatch-arg") {
        a->slurm_options.sbatch_args.push_back(*v);
      } else if (arg == "--slurm-bin") {
        a->slurm_options.slurm_bin = *v;
      } else if (arg == "--task") {
        a->task = *v;
      } else if (arg == "--array-chunk" || arg == "--cpus-per-task" || arg == "--task-index") {
        const std::optional<uint64_t> n = sim::parseSeed(*v);
        if (!n || (arg != "--task-index" && *n == 0) || (arg == "--cpus-per-task" && *n > 1024)) {
          return usageError(arg + ": expected " +
                            (arg == "--task-index" ? "an unsigned integer" : "a positive integer") + ", got '" + *v +
                            "'");
        }
        (arg == "--array-chunk" ? a->array_chunk : arg == "--cpus-per-task" ? a->cpus_per_task : a->task_index) = *n;
      } else if (arg == "--wait-timeout") {
        const std::optional<double> x = parseNumber(*v);
        if (!x || *x <= 0.0)
          return usageError("--wait-timeout: expected a positive number of seconds, got '" + *v + "'");
        a->wait_timeout_s = *x;
      } else if (arg == "--outages") {
        a->ablation.outages = *v;
      } else if (arg == "--render-cache") {
        // The workers read it from the environment; the frames are the same with or without it, so it is not
        // a setting of the study.
        if (v->empty()) return usageError("--render-cache: expected a folder");
        setenv(kRenderCacheEnv, v->c_str(), 1);
      } else if (arg == "--noise-scale" || arg == "--truth-noise-scale") {
        const std::optional<double> x = parseNumber(*v);
        if (!x) return usageError(arg + ": expected a number, got '" + *v + "'");
        (arg == "--noise-scale" ? a->ablation.noise_scale : a->ablation.truth_noise_scale) = *x;
      } else {
        const std::optional<bool> b = parseOnOff(*v);
        if (!b) return usageError(arg + ": expected on or off, got '" + *v + "'");
        (arg == "--odometer"         ? a->ablation.odometer
         : arg == "--earth-rotation" ? a->ablation.earth_rotation
                                     : a->ablation.ins_aiding) = *b;
      }
      continue;
    }
    if (!a->scenario.empty()) return usageError("more than one scenario given ('" + a->scenario + "', '" + arg + "')");
    a->scenario = arg;
  }
  return std::nullopt;
}

/// CPUs this process may run on (its affinity mask; the whole machine when unknown).
int availableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

std::string absolutePath(const std::string& p) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).string() : abs.string();
}

/// The settings the command asks for; validates the scenario (simulated once: its duration sets the default
/// timeout), the configuration, the mode and the ablation, so that bad input stops here with exit code 2.
mc::StudySettings requestedSettings(const McArgs& a, const std::optional<std::string>& config) {
  if (!fs::is_regular_file(a.scenario)) throw InputError(a.scenario, 0, "", "cannot read the scenario file");
  mc::StudySettings s;
  s.scenario = absolutePath(a.scenario);
  s.scenario_hash = mc::fileContentHash(s.scenario);
  if (config) {
    if (!fs::is_regular_file(*config)) throw InputError(*config, 0, "", "cannot read the configuration file");
    s.config = absolutePath(*config);
    s.config_hash = mc::fileContentHash(s.config);
  }
  if (a.seeds) {
    s.first_seed = a.seeds->first;
    s.last_seed = a.seeds->second;
  } else {
    s.first_seed = 1;
    s.last_seed = *a.runs;
  }
  s.divergence_bound_m = a.divergence_m;
  s.ablation = a.ablation;
  mc::validateAblation(s.ablation, "command line");
  sim::Scenario sc = sim::loadScenario(s.scenario);
  mc::applyAblation(s.ablation, &sc);
  // Only the truth's duration and the sensors are needed: the records are not generated (streamed storage integrates
  // the route and holds nothing; doc/memory.md).
  const sim::Simulator simulator(sc, {}, sim::SimulatorStorage::kStreamed);
  RunConfig rc = runConfigForDataset(simulator.sensors(), config);
  applyMode(&rc, a.mode, rc.camera.has_value());
  mc::applyAblation(s.ablation, &rc);
  rc.estimator.validate("command line");
  s.mode = rc.estimator.mode == EstimatorMode::kGins   ? "gins"
           : rc.estimator.mode == EstimatorMode::kVins ? "vins"
                                                       : "gvins";
  s.timeout_s = a.timeout_s.value_or(60.0 + 20.0 * simulator.truth().duration());
  return s;
}

/// Draws DIR/plots with tools/report/plot_montecarlo.py and turns summary.md and its plots into one
/// self-contained DIR/report.html (tools/report/make_html.py), both through runReportScript, as the run reports are.
/// A missing interpreter or library leaves them out with a one-line note; it never fails the study.
void drawPlots(const std::string& dir) {
  std::fflush(stdout);
  std::fflush(stderr);
  const std::string log = (fs::path(dir) / "plots.log").string();
  FiguresOutcome plots = runReportScript("plot_montecarlo.py", {dir}, log);
  if (plots.ok) {
    plots = runReportScript("make_html.py", {dir, "--markdown", "summary.md", "--html", "report.html"}, log);
  }
  if (!plots.ok) std::fprintf(stderr, "gvins montecarlo: plots not drawn: %s\n", plots.message.c_str());
}

void printSummary(const mc::StudySummary& s, const std::string& dir) {
  std::printf("%zu of %llu seeds finished: ", s.results.size(), static_cast<unsigned long long>(s.study.seedCount()));
  bool first = true;
  for (const auto& [status, n] : s.counts) {
    if (n == 0 && status != mc::SeedStatus::kOk) continue;
    std::printf("%s%s %d", first ? "" : ", ", mc::toString(status), n);
    first = false;
  }
  std::printf("\n%-22s %4s %11s %11s %11s %11s\n", "metric", "n", "mean", "median", "p95", "max");
  for (const mc::MetricSummary& m : s.metrics) {
    if (m.n == 0) continue;
    std::printf("%-22s %4zu %11.5g %11.5g %11.5g %11.5g\n", m.name.c_str(), m.n, m.mean, m.median, m.p95, m.max);
  }
  const std::pair<const char*, const std::optional<AneesReport>*> rows[] = {
      {"position", &s.anees_position}, {"attitude", &s.anees_attitude}, {"heading", &s.anees_heading}};
  for (const auto& [name, r] : rows) {
    if (!*r) continue;
    std::printf("ANEES %-9s mean %.3f (dof %d), 95%% bounds [%.3f, %.3f] for %d runs: %d of %zu epochs inside\n", name,
                (*r)->mean, (*r)->dof, (*r)->lower, (*r)->upper, (*r)->runs, (*r)->inside, (*r)->anees.size());
  }
  std::printf("report: %s/summary.md\n", dir.c_str());
}

/// Prints the Slurm listing's sections about trouble (tasks that did not complete, seeds not ok or missing).
void printSlurmTrouble(const std::string& status, const std::string& dir) {
  const size_t tasks = status.find("## Tasks that did not complete");
  if (tasks == std::string::npos) return;
  std::printf("%s", status.substr(tasks).c_str());
  std::printf("Slurm listing: %s/slurm/status.md\n", dir.c_str());
}

/// `--engine slurm`: writes the scripts, submits the seeds still to run, waits when asked. Returns the exit code.
int submitToSlurm(const McArgs& a, const std::string& dir_arg, const mc::StudySettings& req, bool plots) {
  const std::string dir = absolutePath(dir_arg);
  if (dir.find_first_of(" \t\r\n'\"\\") != std::string::npos) {
    throw InputError(dir, 0, "",
                     "--engine slurm needs a study folder path without white space or quotes (it goes "
                     "on #SBATCH lines)");
  }
  mc::SlurmOptions o = a.slurm_options;
  o.array_chunk = a.array_chunk.value_or(1);
  o.cpus_per_task = static_cast<int>(a.cpus_per_task.value_or(1));
  o.retry_failed = a.retry_failed;
  o.plots = plots;
  std::error_code ec;
  o.program = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw InputError("/proc/self/exe", 0, "", "cannot find the gvins program's own path: " + ec.message());
  if (const std::string cache = renderCacheFolder(std::nullopt); !cache.empty()) o.render_cache = absolutePath(cache);
  if (!o.slurm_bin.empty()) o.slurm_bin = absolutePath(o.slurm_bin);
  o.validate();
  const mc::SlurmClient client(o.slurm_bin);
  if (!a.dry_run && client.find("sbatch").empty()) {
    throw InputError("sbatch", 0, "", "not found " + client.searchedWhere() + ": --engine slurm submits with sbatch");
  }
  std::size_t kept = 0;
  if (a.dry_run) {
    const std::vector<uint64_t> todo = mc::seedsToRun(dir, req, a.retry_failed, &kept);
    if (todo.empty()) std::printf("every seed has a result: nothing would be submitted\n");
    mc::submitStudy(dir, req, todo, o, client, true);
    return kExitOk;
  }
  mc::SlurmSubmitOutcome outcome;
  {
    const std::unique_ptr<mc::StudyLock> lock = mc::openStudy(dir, req);
    mc::checkNoQueuedJobs(dir, client);
    const std::vector<uint64_t> todo = mc::seedsToRun(dir, req, a.retry_failed, &kept);
    std::fprintf(stderr, "gvins montecarlo: %s, mode %s, seeds %llu:%llu: %zu to run, %zu finished before\n",
                 req.scenario.c_str(), req.mode.c_str(), static_cast<unsigned long long>(req.first_seed),
                 static_cast<unsigned long long>(req.last_seed), todo.size(), kept);
    if (!todo.empty()) outcome = mc::submitStudy(dir, req, todo, o, client, false);
  }
  if (!outcome.submitted) {
    std::printf("every seed has a result: nothing to submit\n");
  } else if (!a.wait) {
    return kExitOk;
  } else {
    std::printf("waiting for the aggregation job %s%s\n", outcome.submission.aggregate_job.c_str(),
                a.wait_timeout_s > 0.0 ? (" (at most " + jsonNumber(a.wait_timeout_s, "%g") + " s)").c_str() : "");
    std::fflush(stdout);
    if (!mc::waitForSubmission(outcome.submission, client, a.wait_timeout_s)) {
      std::fprintf(stderr,
                   "gvins montecarlo: jobs %s and %s still queued or running after %g s; they go on: see squeue, "
                   "and %s/summary.md when they end\n",
                   outcome.submission.array_job.c_str(), outcome.submission.aggregate_job.c_str(), a.wait_timeout_s,
                   dir.c_str());
      return 3;
    }
  }
  // The aggregation job wrote the reports; reading them back here is the same pure function of the folder. If it
  // did not get to run (cancelled, its node failed; exit code 1 only says some seeds are not ok), they are written
  // here.
  const mc::StudySummary summary = mc::aggregateStudy(dir);
  bool write_reports = !outcome.submitted;
  if (outcome.submitted) {
    const std::optional<mc::SlurmJobState> st = client.jobState(outcome.submission.aggregate_job);
    const bool aggregated = st && (st->state == "COMPLETED" || (st->state == "FAILED" && st->exit_code == "1:0"));
    if (!aggregated) {
      std::fprintf(stderr, "gvins montecarlo: the aggregation job %s ended %s: the reports are written here\n",
                   outcome.submission.aggregate_job.c_str(),
                   st ? (st->state + " " + st->exit_code).c_str() : "(Slurm no longer knows it)");
      write_reports = true;
    }
  }
  if (write_reports) {
    mc::writeStudyReport(dir, summary);
    if (plots) drawPlots(dir);
  }
  printSlurmTrouble(mc::writeSlurmStatus(dir, summary, client), dir);
  printSummary(summary, dir);
  return summary.allOk() ? kExitOk : kExitAccuracy;
}

/// Starts or resumes one study in `dir` and aggregates it. Returns the exit code.
int runStudy(const McArgs& a, const std::string& dir, const std::optional<std::string>& config, bool plots) {
  const mc::StudySettings req = requestedSettings(a, config);
  mc::checkResumable(dir, req);
  if (a.slurm) return submitToSlurm(a, dir, req, plots);
  const std::unique_ptr<mc::StudyLock> lock = mc::openStudy(dir, req);
  std::size_t kept = 0;
  const std::vector<uint64_t> todo = mc::seedsToRun(dir, req, a.retry_failed, &kept);
  mc::LocalEngineOptions o;
  const int cpus = availableCpus();
  o.jobs = a.jobs.value_or(cpus);
  o.threads_per_job = std::max(1, cpus / o.jobs);
  o.timeout_s = req.timeout_s;
  o.terminal = isatty(STDERR_FILENO) == 1;
  o.total_seeds = req.seedCount();
  o.done_before = kept;
  std::fprintf(stderr,
               "gvins montecarlo: %s, mode %s, seeds %llu:%llu: %zu to run, %zu finished before; %d jobs x %d "
               "threads, timeout %g s\n",
               req.scenario.c_str(), req.mode.c_str(), static_cast<unsigned long long>(req.first_seed),
               static_cast<unsigned long long>(req.last_seed), todo.size(), kept, o.jobs, o.threads_per_job,
               o.timeout_s);
  const auto t0 = std::chrono::steady_clock::now();
  const mc::LocalEngineOutcome outcome = mc::runLocalEngine(dir, todo, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "gvins montecarlo: %zu seeds run in %.1f s (%zu failed)\n", outcome.finished, wall,
               outcome.failed);

  const mc::StudySummary summary = mc::aggregateStudy(dir);
  mc::writeStudyReport(dir, summary);
  if (outcome.interrupted) {
    std::fprintf(stderr,
                 "gvins montecarlo: interrupted (signal %d): %zu of %llu seeds finished; rerun the same command to "
                 "resume\n",
                 outcome.signal, summary.results.size(), static_cast<unsigned long long>(req.seedCount()));
    return 128 + outcome.signal;
  }
  if (plots) drawPlots(dir);
  printSummary(summary, dir);
  return summary.allOk() ? kExitOk : kExitAccuracy;
}

int runAggregate(const std::string& dir, bool plots, const std::string& slurm_bin) {
  std::error_code ec;
  if (!fs::exists(mc::studyFile(dir), ec) && fs::exists(mc::studyFile(mc::compareDirA(dir)), ec)) {
    const mc::StudyComparison c = mc::compareStudies(dir);
    mc::writeComparisonReport(dir, c);
    if (plots) {
      drawPlots(mc::compareDirA(dir));
      drawPlots(mc::compareDirB(dir));
    }
    std::fputs(mc::comparisonMarkdown(c).c_str(), stdout);
    return c.a.allOk() && c.b.allOk() ? kExitOk : kExitAccuracy;
  }
  const mc::StudySummary s = mc::aggregateStudy(dir);
  mc::writeStudyReport(dir, s);
  // A study run by Slurm: what Slurm says of its tasks, beside the summary (never in it: summary.json stays the
  // same bytes as a local run's).
  printSlurmTrouble(mc::writeSlurmStatus(dir, s, mc::SlurmClient(slurm_bin)), dir);
  if (plots) drawPlots(dir);
  printSummary(s, dir);
  return s.allOk() ? kExitOk : kExitAccuracy;
}

/// --derive-bounds DIR --write FILE: the study's distribution and the bounds of its rule, written atomically.
int runDeriveBounds(const McArgs& a) {
  const std::optional<BoundsRule> rule = parseBoundsRule(a.rule.value_or("max*1.5"));
  if (!rule) return usageError("--rule: expected max*F or p95*F with a factor F > 1, got '" + *a.rule + "'");
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[16];
  std::strftime(date, sizeof date, "%Y-%m-%d", &utc);
  const mc::StudySummary s = mc::aggregateStudy(*a.derive_bounds);
  const StoredBounds b = deriveBounds(*a.derive_bounds, s, *rule, a.commit.value_or("unrecorded"), date);
  std::error_code ec;
  const fs::path parent = fs::path(*a.write).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  writeTextFileAtomically(*a.write, boundsYaml(b));
  std::printf("%s: %s in mode %s, seeds %llu..%llu, rule %s:\n", a.write->c_str(), b.scenario.c_str(),
              b.mode.c_str(), static_cast<unsigned long long>(b.seeds.front()),
              static_cast<unsigned long long>(b.seeds.back()), b.rule.text().c_str());
  for (const auto& [name, bound] : b.bounds) std::printf("  %-22s %.6g\n", name.c_str(), bound);
  return kExitOk;
}

}  // namespace

int runMontecarloCommand(const Args& args) {
  McArgs a;
  bool help = false;
  if (const std::optional<int> code = parseArgs(args, &a, &help)) return *code;
  if (help) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (a.worker) {
    if (!a.worker_seed) return usageError("--worker DIR needs --seed S");
    return mc::runWorker(*a.worker, *a.worker_seed);
  }
  if (a.worker_seed) return usageError("--seed belongs to --worker (a study takes --runs N or --seeds A:B)");
  if (!a.slurm && !a.aggregate && !a.task) {
    const bool slurm_option = a.dry_run || a.wait || a.wait_timeout_s > 0.0 || a.array_chunk || a.cpus_per_task ||
                              !a.slurm_options.partition.empty() || !a.slurm_options.time.empty() ||
                              !a.slurm_options.mem.empty() || !a.slurm_options.sbatch_args.empty() ||
                              !a.slurm_options.slurm_bin.empty() || a.task_index;
    if (slurm_option)
      return usageError("the Slurm options (--partition, --time, --dry-run, --wait, ...) need --engine slurm");
  }
  if (a.slurm && a.jobs) {
    return usageError("--jobs is the local engine's; with --engine slurm a task runs --cpus-per-task seeds at once");
  }
  if ((a.write || a.rule || a.commit) && !a.derive_bounds)
    return usageError("--write, --rule and --commit belong to --derive-bounds DIR");
  try {
    if (a.derive_bounds) {
      if (!a.scenario.empty() || a.out || a.aggregate) return usageError("--derive-bounds DIR takes no scenario, --out or --aggregate");
      if (!a.write) return usageError("--derive-bounds DIR needs --write FILE");
      return runDeriveBounds(a);
    }
    if (a.task) {
      if (!a.task_index || !a.array_chunk) return usageError("--task DIR needs --array-chunk K and --task-index I");
      return mc::runSlurmTask(*a.task, *a.array_chunk, *a.task_index, a.jobs.value_or(1), a.retry_failed);
    }
    if (a.aggregate) {
      if (!a.scenario.empty() || a.out) return usageError("--aggregate DIR takes no scenario and no --out");
      return runAggregate(*a.aggregate, a.plots, a.slurm_options.slurm_bin);
    }
    if (a.scenario.empty()) return usageError("no scenario file given");
    if (!a.out) return usageError("--out DIR is required");
    if (!a.runs && !a.seeds) return usageError("give the seeds: --runs N or --seeds A:B");
    if (a.runs && a.seeds && *a.runs != a.seeds->second - a.seeds->first + 1) {
      return usageError("--runs " + std::to_string(*a.runs) + " disagrees with --seeds " +
                        std::to_string(a.seeds->first) + ":" + std::to_string(a.seeds->second));
    }
    if (a.compare) {
      if (a.config) return usageError("--compare FA FB replaces --config");
      if (a.slurm) return usageError("--compare with --engine slurm: submit the two studies as two --out folders");
      const int ca = runStudy(a, mc::compareDirA(*a.out), a.compare->first, a.plots);
      if (ca >= 128) return ca;
      const int cb = runStudy(a, mc::compareDirB(*a.out), a.compare->second, a.plots);
      if (cb >= 128) return cb;
      const mc::StudyComparison c = mc::compareStudies(*a.out);
      mc::writeComparisonReport(*a.out, c);
      std::fputs(mc::comparisonMarkdown(c).c_str(), stdout);
      return ca == kExitOk && cb == kExitOk ? kExitOk : kExitAccuracy;
    }
    return runStudy(a, *a.out, a.config, a.plots);
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins montecarlo: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace gvins::tools
