#include "gvins/tools/scenario_bounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/error_statistics.h"

namespace gvins::tools {

namespace ys = yaml_strict;
namespace fs = std::filesystem;
namespace mc = montecarlo;

namespace {

/// A bound is statistic × factor rounded up to 6 significant digits, written and read back as decimal text: the
/// reader recomputes it from the stored values and allows only the decimal conversion's last-bit difference.
constexpr double kBoundRelativeTolerance = 1e-12;
constexpr int kBoundDigits = 6;

double statisticOf(const std::vector<double>& v, const std::string& statistic) {
  if (statistic == "max") return *std::max_element(v.begin(), v.end());
  return percentile(v, 0.95);  // summary.json's p95 (Hyndman & Fan definition 7)
}

/// x with `digits` significant digits, rounded up (a bound never below its rule).
double roundUp(double x, int digits) {
  if (x <= 0.0 || !std::isfinite(x)) return x;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(x))));
  return std::ceil(x * scale - 1e-9) / scale;
}

std::string number(double x, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace

std::string BoundsRule::text() const { return statistic + "*" + number(factor, 6); }

std::optional<BoundsRule> parseBoundsRule(const std::string& text) {
  const size_t star = text.find('*');
  if (star == std::string::npos) return std::nullopt;
  BoundsRule r;
  r.statistic = text.substr(0, star);
  if (r.statistic != "max" && r.statistic != "p95") return std::nullopt;
  const std::string f = text.substr(star + 1);
  char* end = nullptr;
  r.factor = std::strtod(f.c_str(), &end);
  if (f.empty() || *end != '\0' || !std::isfinite(r.factor) || r.factor <= 1.0) return std::nullopt;
  return r;
}

double derivedBound(const std::string& metric, const std::vector<double>& values, const BoundsRule& rule) {
  double resolution = 0.0;
  for (const mc::SeedMetric& m : mc::seedMetrics())
    if (metric == m.name) resolution = m.resolution;
  return std::max(roundUp(statisticOf(values, rule.statistic) * rule.factor, kBoundDigits), resolution);
}

std::string boundsPath(const std::string& scenario_path, const std::string& mode) {
  const fs::path p(scenario_path);
  return (p.parent_path() / "bounds" / (p.stem().string() + "." + mode + ".yaml")).string();
}

StoredBounds deriveBounds(const std::string& dir, const mc::StudySummary& study, const BoundsRule& rule,
                          const std::string& commit, const std::string& date) {
  const std::string where = mc::studyFile(dir);
  const auto refuse = [&](const std::string& why) {
    throw InputError(where, 0, "", "no bounds from this study: " + why);
  };
  if (!study.study.config.empty()) refuse("it ran with --config " + study.study.config + " (bounds hold for the scenario as shipped)");
  if (!(study.study.ablation == mc::StudyAblation{}))
    refuse("it ran with an ablation (" + mc::describeAblation(study.study.ablation) + ")");
  if (!study.complete()) refuse(std::to_string(study.missing.size()) + " seeds have no result yet (finish the study)");
  if (!study.allOk()) {
    std::string seeds;
    for (const auto& [seed, r] : study.results)
      if (r.status != mc::SeedStatus::kOk) {
        seeds += ' ';
        seeds += std::to_string(seed);
        seeds += " (";
        seeds += mc::toString(r.status);
        seeds += ')';
      }
    refuse("seeds not ok:" + seeds + "; a bound from a distribution with failures would hide them");
  }
  if (study.results.size() < 3) refuse("fewer than 3 seeds");

  StoredBounds b;
  const sim::Scenario sc = sim::loadScenario(study.study.scenario);
  b.scenario = sc.name;
  b.scenario_file = fs::path(study.study.scenario).filename().string();
  b.scenario_hash = study.study.scenario_hash;
  b.mode = study.study.mode;
  b.rule = rule;
  b.commit = commit;
  b.date = date;
  for (const auto& [seed, r] : study.results) b.seeds.push_back(seed);
  for (const mc::SeedMetric& m : mc::seedMetrics()) {
    std::vector<double> v;
    for (const auto& [seed, r] : study.results) {
      const auto it = r.metrics.find(m.name);
      if (it != r.metrics.end() && std::isfinite(it->second)) v.push_back(it->second);
    }
    if (v.size() != study.results.size()) continue;  // not every seed has it: not bounded
    b.values[m.name] = v;
  }
  for (const auto& [name, v] : b.values) {
    // Written with 9 digits and read back: derive from the values as the file will hold them.
    std::vector<double> stored;
    for (double x : v) stored.push_back(std::strtod(number(x, 9).c_str(), nullptr));
    b.values[name] = stored;
    b.bounds[name] = derivedBound(name, stored, rule);
  }
  return b;
}

std::string boundsYaml(const StoredBounds& b) {
  std::string y;
  y += "# Stored Monte Carlo distribution of scenarios/" + b.scenario_file + " in mode " + b.mode +
       ", and the accuracy bounds\n";
  y += "# derived from it (rule: " + b.rule.text() +
       "). gvins scenario and the CI scenario tests read their bounds from here.\n";
  y += "# Written by gvins montecarlo --derive-bounds; do not edit: regenerate with tools/regenerate_bounds.sh\n";
  y += "# (doc/scenario_library.md).\n";
  y += "scenario: " + b.scenario + "\n";
  y += "scenario_file: " + b.scenario_file + "\n";
  y += "scenario_hash: \"" + b.scenario_hash + "\"\n";
  y += "mode: " + b.mode + "\n";
  y += "rule: \"" + b.rule.text() + "\"\n";
  y += "commit: \"" + b.commit + "\"\n";
  y += "date: \"" + b.date + "\"\n";
  y += "seeds: [";
  for (size_t i = 0; i < b.seeds.size(); ++i) {
    if (i) y += ", ";
    y += std::to_string(b.seeds[i]);
  }
  y += "]\n";
  y += "values:  # per metric, one value per seed in the order of seeds\n";
  for (const auto& [name, v] : b.values) {
    y += "  " + name + ": [";
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) y += ", ";
      y += number(v[i], 9);
    }
    y += "]\n";
  }
  y += "bounds:  # " + b.rule.text() + " of the values above\n";
  for (const auto& [name, bound] : b.bounds) y += "  " + name + ": " + number(bound, kBoundDigits) + "\n";
  return y;
}

StoredBounds loadBounds(const std::string& path) {
  const YAML::Node root = ys::loadFile(path);
  if (!root.IsMap()) throw InputError(path, 1, "", "must be a map (a stored bounds file)");
  ys::checkKeys(root, path, "",
                {"scenario", "scenario_file", "scenario_hash", "mode", "rule", "commit", "date", "seeds", "values",
                 "bounds"});
  for (const char* key : {"scenario", "scenario_file", "scenario_hash", "mode", "rule", "commit", "date", "seeds",
                          "values", "bounds"}) {
    if (!root[key]) throw InputError(path, 1, key, "missing required key '" + std::string(key) + "'");
  }
  StoredBounds b;
  b.source = path;
  const auto text = [&](const char* key) { return ys::as<std::string>(root[key], path, key, "a string"); };
  b.scenario = text("scenario");
  b.scenario_file = text("scenario_file");
  b.scenario_hash = text("scenario_hash");
  b.mode = text("mode");
  if (b.mode != "gins" && b.mode != "vins" && b.mode != "gvins")
    throw InputError(path, ys::lineOf(root["mode"]), "mode", "must be gins, vins or gvins, not '" + b.mode + "'");
  const std::optional<BoundsRule> rule = parseBoundsRule(text("rule"));
  if (!rule) throw InputError(path, ys::lineOf(root["rule"]), "rule", "must be max*F or p95*F with F > 1");
  b.rule = *rule;
  b.commit = text("commit");
  b.date = text("date");
  const YAML::Node seeds = root["seeds"];
  if (!seeds.IsSequence() || seeds.size() < 3)
    throw InputError(path, ys::lineOf(seeds), "seeds", "must be a list of at least 3 seeds");
  for (size_t i = 0; i < seeds.size(); ++i)
    b.seeds.push_back(ys::as<uint64_t>(seeds[i], path, "seeds[" + std::to_string(i) + "]", "an unsigned integer"));

  std::set<std::string> names;
  for (const mc::SeedMetric& m : mc::seedMetrics()) names.insert(m.name);
  const YAML::Node values = root["values"];
  ys::checkKeys(values, path, "values", names);
  for (const auto& kv : values) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = "values." + name;
    if (!kv.second.IsSequence() || kv.second.size() != b.seeds.size()) {
      throw InputError(path, ys::lineOf(kv.second), key,
                       "must be a list of " + std::to_string(b.seeds.size()) + " numbers (one per seed)");
    }
    std::vector<double>& v = b.values[name];
    for (size_t i = 0; i < kv.second.size(); ++i) v.push_back(ys::as<double>(kv.second[i], path, key, "a number"));
  }
  const YAML::Node bounds = root["bounds"];
  ys::checkKeys(bounds, path, "bounds", names);
  for (const auto& kv : bounds) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = "bounds." + name;
    const double bound = ys::as<double>(kv.second, path, key, "a number");
    const auto it = b.values.find(name);
    if (it == b.values.end()) throw InputError(path, ys::lineOf(kv.second), key, "has no values to come from");
    // One way through: the bound is the rule applied to the stored distribution, never a number typed in.
    const double derived = derivedBound(name, it->second, b.rule);
    if (std::abs(bound - derived) > kBoundRelativeTolerance * std::abs(derived) + 1e-12) {
      throw InputError(path, ys::lineOf(kv.second), key,
                       "is " + number(bound, 9) + " but the rule " + b.rule.text() + " of the stored values gives " +
                           number(derived, 9) + " (regenerate the file with tools/regenerate_bounds.sh)");
    }
    b.bounds[name] = bound;
  }
  if (b.bounds.empty()) throw InputError(path, ys::lineOf(bounds), "bounds", "no bound at all");
  return b;
}

std::optional<StoredBounds> findBounds(const std::string& scenario_path, const std::string& mode) {
  const std::string path = boundsPath(scenario_path, mode);
  if (!fs::exists(path)) return std::nullopt;
  return loadBounds(path);
}

std::vector<ReportCheck> checkStoredBounds(const StoredBounds& b, const std::map<std::string, double>& metrics) {
  std::vector<ReportCheck> checks;
  for (const auto& [name, bound] : b.bounds) {
    const auto it = metrics.find(name);
    const double measured = it == metrics.end() ? std::nan("") : it->second;
    checks.push_back({name, measured, bound});
  }
  return checks;
}

}  // namespace gvins::tools
