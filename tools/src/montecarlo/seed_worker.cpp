#include "gvins/tools/montecarlo/seed_worker.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "gvins/common/error.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/render_cache_option.h"

namespace gvins::tools::montecarlo {

namespace {

/// The test hook (kFaultEnv): abort or hang when it names this seed.
void testFault(uint64_t seed) {
  const char* fault = std::getenv(kFaultEnv);
  if (!fault) return;
  const std::string f = fault;
  const std::string s = std::to_string(seed);
  if (f == std::string("abort:").append(s)) {
    std::fprintf(stderr, "gvins montecarlo: test fault: aborting seed %llu\n", static_cast<unsigned long long>(seed));
    std::fflush(stderr);
    std::abort();
  }
  if (f == std::string("hang:").append(s)) {
    std::fprintf(stderr, "gvins montecarlo: test fault: seed %llu hangs\n", static_cast<unsigned long long>(seed));
    std::fflush(stderr);
    for (;;) pause();
  }
}

void checkHash(const std::string& path, const std::string& expected, const std::string& what) {
  const std::string now = fileContentHash(path);
  if (now != expected) {
    throw InputError(path, 0, "",
                     what + " changed since the study started (" + expected + ", now " + now +
                         "): start a new study folder, or restore the file");
  }
}

}  // namespace

SeedResult runSeed(const StudySettings& study, uint64_t seed, const std::string& render_cache) {
  const auto t0 = std::chrono::steady_clock::now();
  sim::Scenario sc = sim::loadScenario(study.scenario);
  sc.seed = seed;
  sc.render_cache = render_cache;
  applyAblation(study.ablation, &sc);
  const auto adjust = [&study](RunConfig& rc) {
    rc.estimator.compute_covariance = true;  // the NEES needs the newest node's covariance
    applyAblation(study.ablation, &rc);
  };
  const std::optional<std::string> config =
      study.config.empty() ? std::nullopt : std::optional<std::string>(study.config);
  // Scored as the run goes: a worker's memory does not grow with the run's outputs (doc/memory.md).
  const GinsSeedFigures f = runGinsScenarioStreaming(sc, adjust, 0.0, study.mode, config);

  SeedResult r;
  r.seed = seed;
  r.render_cache_hits = f.render_cache.hits;
  r.render_cache_misses = f.render_cache.misses;
  if (!render_cache.empty() && f.render_cache.hits + f.render_cache.misses > 0) {
    std::printf("%s\n", formatRenderCacheStats(render_cache, f.render_cache).c_str());
  }
  std::printf("estimator: %s, %zu poses, %zu optimizations, %.1f s of data in %.2f s\n", toString(f.run.status).c_str(),
              static_cast<size_t>(f.run.totals.poses), static_cast<size_t>(f.run.totals.optimizations),
              f.run.data_seconds, f.run.wall_seconds);
  std::printf("ATE %.4f m, ARE %.4f deg, max position error %.4f m\n", f.ate_m, f.are_deg, f.max_position_error_m);
  if (!f.run.failure.empty()) {
    r.status = SeedStatus::kNoEstimate;
    r.reason = f.run.failure;
  } else {
    r.metrics = scenarioMetrics(f);
    bool finite_metrics = true;
    for (const auto& [name, value] : r.metrics) finite_metrics = finite_metrics && std::isfinite(value);
    char why[160];
    if (!f.finite || !finite_metrics) {
      r.status = SeedStatus::kDiverged;
      r.reason = "non-finite state or error";
    } else if (f.max_position_error_m > study.divergence_bound_m) {
      r.status = SeedStatus::kDiverged;
      std::snprintf(why, sizeof why, "position error %.3f m above the divergence bound %g m", f.max_position_error_m,
                    study.divergence_bound_m);
      r.reason = why;
    }
    r.nees_position = {f.nees_time_s, f.nees_pos};
    r.nees_attitude = {f.nees_time_s, f.nees_att};
    r.nees_heading = {f.nees_time_s, f.nees_yaw};
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

int runWorker(const std::string& dir, uint64_t seed) {
  std::optional<StudySettings> study;
  try {
    study = readStudy(dir);
    if (seed < study->first_seed || seed > study->last_seed) {
      throw InputError(studyFile(dir), 0, "",
                       "seed " + std::to_string(seed) + " is not one of the study's seeds " +
                           std::to_string(study->first_seed) + ":" + std::to_string(study->last_seed));
    }
    checkHash(study->scenario, study->scenario_hash, "the scenario");
    if (!study->config.empty()) checkHash(study->config, study->config_hash, "the --config file");
    std::printf("gvins montecarlo worker: seed %llu of %s (mode %s)\n", static_cast<unsigned long long>(seed),
                study->scenario.c_str(), study->mode.c_str());
    std::fflush(stdout);
    testFault(seed);
    // $GVINS_RENDER_CACHE (the engine's --render-cache), else the study's own cache folder.
    std::string cache = renderCacheFolder(std::nullopt);
    if (cache.empty()) cache = (std::filesystem::path(dir) / "render_cache").string();
    const SeedResult r = runSeed(*study, seed, cache);
    std::printf("seed %llu: %s%s%s (%.2f s)\n", static_cast<unsigned long long>(seed), toString(r.status),
                r.reason.empty() ? "" : ": ", r.reason.c_str(), r.wall_s);
    std::fflush(stdout);
    writeSeedResult(dir, r);
    // The worker's own peak (doc/memory.md: flat in the data length for a GNSS/INS scenario).
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) == 0) {
      std::printf("worker peak resident memory: %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
      std::fflush(stdout);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins montecarlo: seed %llu: %s\n", static_cast<unsigned long long>(seed), e.what());
    std::fflush(stderr);
    if (!study) return 2;
    try {
      SeedResult r;
      r.seed = seed;
      r.status = SeedStatus::kError;
      r.reason = e.what();
      writeSeedResult(dir, r);
    } catch (const InputError& e2) {
      std::fprintf(stderr, "gvins montecarlo: seed %llu: cannot record the error: %s\n",
                   static_cast<unsigned long long>(seed), e2.what());
    }
    return 2;
  }
}

}  // namespace gvins::tools::montecarlo
