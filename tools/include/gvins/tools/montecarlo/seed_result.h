#pragma once
/// The result of one seed of a Monte Carlo study: one file per seed, DIR/seeds/seed_S.json, written atomically
/// (temporary file, then rename) by whichever process finished the seed, beside its log DIR/seeds/seed_S.log.
/// A seed has finished exactly when its result file exists: that is what a resume and the aggregation look at.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gvins/tools/nees_consistency.h"

namespace gvins::tools::montecarlo {

/// How a seed ended.
enum class SeedStatus {
  kOk,          ///< an estimate, within the divergence bound, all finite
  kDiverged,    ///< an estimate, but a position error beyond the bound or a non-finite state
  kNoEstimate,  ///< the estimator never initialized (the reason is recorded)
  kError,       ///< the worker refused its input (InputError; the message is recorded)
  kCrashed,     ///< the worker died (signal or unexpected exit code) without a result
  kTimeout,     ///< the worker ran past the time limit and was killed
};

/// "ok", "diverged", "no_estimate", "error", "crashed", "timeout".
const char* toString(SeedStatus s);

/// Failed seeds (no estimate, error, crash, timeout) are retried by a resume only with --retry-failed; diverged
/// seeds are results (the estimator diverged) and never retried.
bool isFailure(SeedStatus s);

/// One per-seed metric: its name in the files and its unit.
struct SeedMetric {
  const char* name;
  const char* unit;
  const char* description;
  /// The smallest bound a stored distribution gives the metric (in its unit; 0: none): below it a bound would test
  /// rounding noise, not the estimator (scenario_bounds.h, derivedBound).
  double resolution = 0.0;
};

/// The metrics of a seed, in report order (absent from a seed where they do not apply, e.g. no outage).
const std::vector<SeedMetric>& seedMetrics();

/// Everything recorded about one seed.
struct SeedResult {
  uint64_t seed = 0;
  SeedStatus status = SeedStatus::kOk;
  std::string reason;                     ///< why the status is not ok (empty when ok)
  std::map<std::string, double> metrics;  ///< by seedMetrics() name; NaN when not finite
  NeesSeries nees_position;               ///< NEES of the newest node's position (3 DoF) after each optimization
  NeesSeries nees_attitude;               ///< attitude (3 DoF)
  NeesSeries nees_heading;                ///< heading alone (1 DoF)
  double wall_s = 0.0;                    ///< seconds the seed took (timings only; never in the summary)
  /// Camera frames the seed read from the render cache and rendered (misses); both 0 without a camera. Like
  /// wall_s they depend on how the study ran (which seeds went first, what the cache held): never in summary.json.
  uint64_t render_cache_hits = 0;
  uint64_t render_cache_misses = 0;
};

/// dir/seeds, dir/seeds/seed_S.json and dir/seeds/seed_S.log.
std::string seedsDir(const std::string& dir);
std::string seedResultPath(const std::string& dir, uint64_t seed);
std::string seedLogPath(const std::string& dir, uint64_t seed);

/// JSON text of a result (fixed key order; numbers with 17 significant digits: read back exactly).
std::string seedResultJson(const SeedResult& r);

/// Parses a result file's text (InputError "file:line: key: message").
SeedResult parseSeedResult(const std::string& text, const std::string& file);

/// Writes the result atomically to seedResultPath (creating dir/seeds).
void writeSeedResult(const std::string& dir, const SeedResult& r);

/// Whether a reader keeps a result's NEES series. kSkip still reads and checks every number (a file is valid or
/// not the same way) but keeps none: the series grow with the data (48 bytes per optimization), and what only
/// wants a seed's status (a resume, the engine) need not hold them.
enum class NeesReading { kKeep, kSkip };

/// The result of `seed` when its file exists (InputError when it does not parse). The file is read in one
/// streaming pass (seed_file_scan.h), its NEES lists as numbers, never as a YAML tree of them.
std::optional<SeedResult> readSeedResult(const std::string& dir, uint64_t seed,
                                         NeesReading nees = NeesReading::kKeep);

/// Every result in dir/seeds (files seed_S.json; other files are ignored), by seed, read in seed order.
/// `visit`, when given, sees each result as it is read, before it is stored: it may take the NEES series out
/// (the aggregation adds them up and drops them, so that one seed's series are held at a time). InputError for
/// a file that does not parse or whose seed differs from its name.
std::map<uint64_t, SeedResult> readSeedResults(const std::string& dir, NeesReading nees = NeesReading::kKeep,
                                               const std::function<void(SeedResult&)>& visit = {});

/// Removes the temporary files a killed process may have left in dir and dir/seeds (NAME.partial).
void removePartialFiles(const std::string& dir);

}  // namespace gvins::tools::montecarlo
