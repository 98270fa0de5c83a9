#pragma once
/// The one place a scenario's accuracy bounds come from: a stored Monte Carlo distribution per scenario and mode,
/// `scenarios/bounds/<scenario file stem>.<mode>.yaml` beside the scenario, holding the rule, the seeds, the commit
/// and date of the study, every seed's value of every metric and the bounds derived from them. It is written by
/// `gvins montecarlo --derive-bounds DIR --write FILE` from a finished study (tools/regenerate_bounds.sh runs both
/// for the library) and read by `gvins scenario` and the CI scenario tests, so no bound lives anywhere else
/// (doc/scenario_library.md). Metric names are those of the study files (montecarlo::seedMetrics(), summary.json).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/report_data.h"

namespace gvins::tools {

/// How a bound follows from a metric's distribution over the seeds: `statistic` × `factor`.
struct BoundsRule {
  std::string statistic = "max";  ///< "max" (the worst seed) or "p95" (summary.json's p95)
  double factor = 1.5;            ///< > 1

  /// "max*1.5" (the text of the rule in files and on the command line).
  std::string text() const;
};

/// Parses "max*1.5" or "p95*1.2" (statistic max or p95, factor a number > 1); nullopt when malformed.
std::optional<BoundsRule> parseBoundsRule(const std::string& text);

/// The bound of `metric` from its stored `values` by `rule`: the statistic × factor, rounded up to 6 significant
/// digits, and at least the metric's resolution (montecarlo::SeedMetric::resolution). The one derivation that
/// writing a bounds file and checking one both use.
double derivedBound(const std::string& metric, const std::vector<double>& values, const BoundsRule& rule);

/// A stored distribution and the bounds derived from it.
struct StoredBounds {
  std::string scenario;       ///< the scenario's name (its `name:`)
  std::string scenario_file;  ///< the scenario file's name (e.g. ci_gins.yaml)
  std::string scenario_hash;  ///< fileContentHash of the scenario file the study ran
  std::string mode;           ///< gins, vins or gvins
  BoundsRule rule;
  std::vector<uint64_t> seeds;  ///< the study's seeds, in order
  std::string commit;           ///< the source commit of the program that ran the study (as given to --commit)
  std::string date;             ///< UTC date the bounds were derived (YYYY-MM-DD)
  /// Per metric, every seed's value in `seeds` order.
  std::map<std::string, std::vector<double>> values;
  /// Per metric, the bound: rule.statistic of values × rule.factor.
  std::map<std::string, double> bounds;
  std::string source;  ///< the file it was read from (empty when derived in memory)
};

/// The bounds file of `scenario_path` for `mode`: <scenario folder>/bounds/<file stem>.<mode>.yaml.
std::string boundsPath(const std::string& scenario_path, const std::string& mode);

/// Derives the bounds from the finished study of folder `dir` (aggregateStudy(dir)): every seed must be ok (a failed or diverged seed, a missing seed,
/// a --config or an ablation is an InputError: bounds hold for the scenario as shipped, from a whole
/// distribution). Every metric that all seeds have is bounded.
StoredBounds deriveBounds(const std::string& dir, const montecarlo::StudySummary& study, const BoundsRule& rule, const std::string& commit,
                          const std::string& date);

/// The YAML text of a bounds file (a header comment says what it is and how to regenerate it; numbers with 6
/// significant digits, bounds rounded up so that they never fall below statistic × factor).
std::string boundsYaml(const StoredBounds& b);

/// Reads a bounds file strictly (InputError "file:line: key: message" for a bad file). The bounds must be the
/// rule applied to the stored values (a hand-edited bound is an error naming it).
StoredBounds loadBounds(const std::string& path);

/// The stored bounds of `scenario_path` in `mode` when its bounds file exists (loadBounds), else nullopt.
std::optional<StoredBounds> findBounds(const std::string& scenario_path, const std::string& mode);

/// Each bound against the run's metric of that name (scenarioMetrics): a metric the run lacks or that is not
/// finite counts as measured NaN, which misses its bound.
std::vector<ReportCheck> checkStoredBounds(const StoredBounds& b, const std::map<std::string, double>& metrics);

}  // namespace gvins::tools
