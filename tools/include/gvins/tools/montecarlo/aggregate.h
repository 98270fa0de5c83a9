#pragma once
/// Aggregation of a Monte Carlo study: a pure function of the study folder (study.json and the per-seed result
/// files), so that the summary is the same bytes however, wherever and in whatever order the seeds ran
/// (`gvins montecarlo --aggregate DIR` after any engine). Timings go to a separate file.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/nees_consistency.h"

namespace gvins::tools::montecarlo {

/// Statistics of one metric over the ok seeds.
struct MetricSummary {
  std::string name;
  std::string unit;
  std::size_t n = 0;  ///< ok seeds that have the metric (0: the other fields are 0)
  double mean = 0.0;
  double median = 0.0;
  double p95 = 0.0;  ///< 95th percentile, linear interpolation (percentile in error_statistics.h)
  double max = 0.0;
};

/// Everything the report says.
struct StudySummary {
  StudySettings study;
  std::map<uint64_t, SeedResult> results;  ///< the finished seeds, by seed (their NEES series left out: see anees_*)
  std::vector<uint64_t> missing;           ///< seeds of the study without a result
  std::map<SeedStatus, int> counts;        ///< finished seeds per status (every status present, maybe 0)
  int failures = 0;                        ///< no_estimate + error + crashed + timeout
  std::vector<MetricSummary> metrics;      ///< seedMetrics() order, over the ok seeds
  /// ANEES over the ok seeds that have a NEES (absent when none has): position and attitude (3 DoF), heading (1).
  std::optional<AneesReport> anees_position, anees_attitude, anees_heading;

  /// Every seed finished (none missing).
  bool complete() const { return missing.empty(); }
  /// Complete, and every seed ok.
  bool allOk() const;
};

/// Reads dir/study.json and dir/seeds/seed_*.json and aggregates them. A result file for a seed outside the
/// study's seeds is an InputError (it belongs to another study).
StudySummary aggregateStudy(const std::string& dir);

/// summary.json: settings, counts, the seeds that are not ok (with their reason), per-metric mean / median /
/// p95 / max, ANEES with its bounds. Numbers with 10 significant digits; no times, no dates.
std::string summaryJson(const StudySummary& s);
/// summary.md: the same for people, with the plots.
std::string summaryMarkdown(const StudySummary& s);
/// metrics.csv: one row per finished seed (seed, status, every metric; empty where absent), for the plots.
std::string metricsCsv(const StudySummary& s);
/// anees.csv: quantity, time_s, anees, lower, upper; one row per quantity and epoch, for the plots.
std::string aneesCsv(const StudySummary& s);
/// timings.json: wall seconds per seed, their sum and median (not part of the summary: they vary run to run).
std::string timingsJson(const StudySummary& s);

/// Writes summary.json, summary.md, metrics.csv, anees.csv and timings.json into `dir`, each atomically.
void writeStudyReport(const std::string& dir, const StudySummary& s);

}  // namespace gvins::tools::montecarlo
