// `gvins montecarlo`: a study over sensor seeds with the local engine (one child process per seed), resumable,
// aggregated into summary.json / summary.md with plots (doc/montecarlo.md). The parts live in tools/montecarlo/:
// the study settings, the per-seed worker, the engine, the aggregation and the comparison.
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
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/compare.h"
#include "gvins/tools/montecarlo/local_engine.h"
#include "gvins/tools/montecarlo/seed_worker.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/scenario_bounds.h"
#include "gvins/tools/render_cache_option.h"
#include "gvins/tools/report_figures.h"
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
    "  --engine local        the engine (only local so far)\n"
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
    "missing); 2 bad input or usage; 128 + signal when interrupted (rerun the same command to resume)\n";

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
    if (arg == "--compare") {
      if (i + 2 >= args.size()) return usageError("--compare needs two configuration files");
      a->compare = {args[i + 1], args[i + 2]};
      i += 2;
      continue;
    }
    if (!arg.empty() && arg[0] == '-') {
      static const std::vector<std::string> kValued = {"--runs",         "--seeds",       "--out",
                                                       "--mode",         "--config",      "--aggregate",
                                                       "--worker",       "--seed",        "--jobs",
                                                       "--divergence-m", "--timeout",     "--engine",
                                                       "--outages",      "--odometer",    "--earth-rotation",
                                                       "--ins-aiding",   "--noise-scale", "--truth-noise-scale",
                                                       "--render-cache", "--derive-bounds", "--write",
                                                       "--rule",         "--commit"};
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
        if (*v == "slurm") return usageError("--engine slurm is not available yet (issue #15); use --engine local");
        if (*v != "local") return usageError("--engine: expected local, got '" + *v + "'");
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
  const sim::Simulator simulator(sc);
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

/// Starts or resumes one study in `dir` and aggregates it. Returns the exit code.
int runStudy(const McArgs& a, const std::string& dir, const std::optional<std::string>& config, bool plots) {
  const mc::StudySettings req = requestedSettings(a, config);
  std::error_code ec;
  if (fs::exists(mc::studyFile(dir), ec)) {
    const mc::StudySettings stored = mc::readStudy(dir);
    const std::string diff = mc::studyDifference(stored, req);
    if (!diff.empty()) {
      throw InputError(mc::studyFile(dir), 0, "",
                       "this study was started with other settings (" + diff +
                           "); resume it with its own settings, or choose a new --out folder");
    }
  } else if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError(dir, 0, "", "exists and is not a Monte Carlo study folder (no study.json): choose a new --out");
  }
  fs::create_directories(mc::seedsDir(dir), ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the study folder: " + ec.message());
  const mc::StudyLock lock(dir);
  mc::writeStudy(dir, req);
  mc::removePartialFiles(dir);

  const std::map<uint64_t, mc::SeedResult> done = mc::readSeedResults(dir);
  std::vector<uint64_t> todo;
  std::size_t kept = 0;
  for (uint64_t seed = req.first_seed;; ++seed) {
    const auto it = done.find(seed);
    if (it == done.end() || (a.retry_failed && mc::isFailure(it->second.status)))
      todo.push_back(seed);
    else
      ++kept;
    if (seed == req.last_seed) break;
  }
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

int runAggregate(const std::string& dir, bool plots) {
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
  if ((a.write || a.rule || a.commit) && !a.derive_bounds)
    return usageError("--write, --rule and --commit belong to --derive-bounds DIR");
  try {
    if (a.derive_bounds) {
      if (!a.scenario.empty() || a.out || a.aggregate) return usageError("--derive-bounds DIR takes no scenario, --out or --aggregate");
      if (!a.write) return usageError("--derive-bounds DIR needs --write FILE");
      return runDeriveBounds(a);
    }
    if (a.aggregate) {
      if (!a.scenario.empty() || a.out) return usageError("--aggregate DIR takes no scenario and no --out");
      return runAggregate(*a.aggregate, a.plots);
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
