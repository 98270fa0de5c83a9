#pragma once
/// The settings of a Monte Carlo study, stored in DIR/study.json when it starts. Every engine's workers read
/// them from there (`gvins montecarlo --worker DIR --seed S`), a resume compares the command's settings with
/// them, and the aggregation reports them. Layout of DIR: doc/montecarlo.md.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gvins/tools/montecarlo/ablation.h"

namespace gvins::tools::montecarlo {

/// What determines the results of a study. Two studies with equal settings give the same per-seed results.
struct StudySettings {
  std::string scenario;       ///< absolute path of the scenario file
  std::string scenario_hash;  ///< fileContentHash of the scenario file
  std::string mode;           ///< gins, vins or gvins (resolved: never empty)
  std::string config;         ///< absolute path of the estimator/front-end YAML (`--config`), empty: none
  std::string config_hash;    ///< fileContentHash of it, empty without one
  uint64_t first_seed = 1;    ///< sensor seeds first_seed..last_seed (inclusive)
  uint64_t last_seed = 1;
  double divergence_bound_m = 10.0;  ///< a seed whose position error exceeds this (m) diverged
  StudyAblation ablation;
  /// Per-seed time limit (s). Not a result setting: a resume may change it (with --retry-failed, to rerun the
  /// seeds that timed out); the value in study.json is the one of the last start.
  double timeout_s = 0.0;

  uint64_t seedCount() const { return last_seed - first_seed + 1; }
};

/// The study file of `dir`: dir/study.json.
std::string studyFile(const std::string& dir);

/// "fnv1a64:" and the 16 hex digits of the 64-bit FNV-1a hash of the file's bytes (Fowler, Noll, Vo; the
/// IETF draft-eastlake-fnv): detects an edited scenario or configuration, not an adversary. InputError if the
/// file cannot be read.
std::string fileContentHash(const std::string& path);

/// JSON text of the settings (fixed key order and number format).
std::string studyJson(const StudySettings& s);

/// Parses study.json text (InputError "file:line: key: message").
StudySettings parseStudy(const std::string& text, const std::string& file);

/// Reads dir/study.json (InputError if absent or bad).
StudySettings readStudy(const std::string& dir);

/// Writes dir/study.json atomically.
void writeStudy(const std::string& dir, const StudySettings& s);

/// An exclusive lock on a study folder (flock of dir/lock) for the lifetime of the object, so that two engines
/// never run the same study at once (both would run the same seeds). The kernel releases it when the process
/// ends, however it ends. Throws InputError when another process holds it.
class StudyLock {
 public:
  explicit StudyLock(const std::string& dir);
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;

 private:
  int fd_ = -1;
};

/// Empty when `requested` may resume the study `stored`, else which setting differs, with both values
/// ("mode: the study has gins, the command gvins"). timeout_s is not compared.
std::string studyDifference(const StudySettings& stored, const StudySettings& requested);

/// Refuses `dir` (InputError) when it holds a study with other settings than `requested` (studyDifference), or is
/// a non-empty folder that is not a study. A missing or empty folder is fine.
void checkResumable(const std::string& dir, const StudySettings& requested);

/// The seeds of `study` still to run in `dir`, sorted: those without a result, and with `retry_failed` those
/// recorded as failures (isFailure). `*kept` counts the others.
std::vector<uint64_t> seedsToRun(const std::string& dir, const StudySettings& study, bool retry_failed,
                                 std::size_t* kept);

/// Creates the study folder (and DIR/seeds), takes its lock, writes study.json and removes what a killed process
/// left (NAME.partial). The lock lasts as long as the returned object.
std::unique_ptr<StudyLock> openStudy(const std::string& dir, const StudySettings& study);

}  // namespace gvins::tools::montecarlo
