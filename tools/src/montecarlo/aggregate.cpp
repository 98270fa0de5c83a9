#include "gvins/tools/montecarlo/aggregate.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "gvins/common/error.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/output_files.h"

namespace gvins::tools::montecarlo {

namespace {

constexpr const char* kSummaryFormat = "gvins-montecarlo-summary 1";
constexpr SeedStatus kStatuses[] = {SeedStatus::kOk,    SeedStatus::kDiverged, SeedStatus::kNoEstimate,
                                    SeedStatus::kError, SeedStatus::kCrashed,  SeedStatus::kTimeout};

/// The summary's one number format: 10 significant digits.
std::string num(double v) { return jsonNumber(v, "%.10g"); }
std::string fmt(const char* format, double v) { return jsonNumber(v, format); }

std::string seedRange(const StudySettings& st) {
  return std::to_string(st.first_seed) + ":" + std::to_string(st.last_seed);
}

std::string aneesJson(const std::optional<AneesReport>& r) {
  if (!r) return "null";
  return "{\"dof\": " + std::to_string(r->dof) + ", \"runs\": " + std::to_string(r->runs) +
         ", \"confidence\": " + num(r->confidence) + ", \"lower\": " + num(r->lower) + ", \"upper\": " + num(r->upper) +
         ", \"epochs\": " + std::to_string(r->anees.size()) + ", \"mean\": " + num(r->mean) +
         ", \"inside\": " + std::to_string(r->inside) + ", \"below\": " + std::to_string(r->below) +
         ", \"above\": " + std::to_string(r->above) + "}";
}

}  // namespace

bool StudySummary::allOk() const {
  if (!complete()) return false;
  for (const auto& [seed, r] : results) {
    if (r.status != SeedStatus::kOk) return false;
  }
  return true;
}

StudySummary aggregateStudy(const std::string& dir) {
  StudySummary s;
  s.study = readStudy(dir);
  // The NEES series are added up seed by seed (in seed order, as averageNees over the seeds' vector would) and
  // dropped: one seed's series are held at a time, not the study's (doc/memory.md, "Studies of long logs").
  AneesAccumulator pos, att, heading;
  s.results = readSeedResults(dir, NeesReading::kKeep, [&](SeedResult& r) {
    if (r.status == SeedStatus::kOk && !r.nees_position.nees.empty()) {
      pos.add(r.nees_position);
      att.add(r.nees_attitude);
      heading.add(r.nees_heading);
    }
    r.nees_position = r.nees_attitude = r.nees_heading = NeesSeries{};
  });
  for (const auto& [seed, r] : s.results) {
    if (seed < s.study.first_seed || seed > s.study.last_seed) {
      throw InputError(seedResultPath(dir, seed), 0, "seed",
                       "seed " + std::to_string(seed) + " is not one of the study's seeds " + seedRange(s.study) +
                           " (a file from another study?)");
    }
  }
  for (uint64_t seed = s.study.first_seed;; ++seed) {
    if (!s.results.count(seed)) s.missing.push_back(seed);
    if (seed == s.study.last_seed) break;
  }
  for (SeedStatus st : kStatuses) s.counts[st] = 0;
  for (const auto& [seed, r] : s.results) {
    ++s.counts[r.status];
    if (isFailure(r.status)) ++s.failures;
  }
  for (const SeedMetric& m : seedMetrics()) {
    std::vector<double> values;
    for (const auto& [seed, r] : s.results) {
      if (r.status != SeedStatus::kOk) continue;
      const auto it = r.metrics.find(m.name);
      if (it != r.metrics.end() && std::isfinite(it->second)) values.push_back(it->second);
    }
    MetricSummary ms;
    ms.name = m.name;
    ms.unit = m.unit;
    if (!values.empty()) {
      const ErrorStatistics st = computeStatistics(values);
      ms.n = st.n;
      ms.mean = st.mean;
      ms.median = st.median;
      ms.max = st.max;
      ms.p95 = percentile(values, 0.95);
    }
    s.metrics.push_back(ms);
  }
  if (pos.runs() > 0) {
    s.anees_position = pos.report(3);
    s.anees_attitude = att.report(3);
    s.anees_heading = heading.report(1);
  }
  return s;
}

std::string summaryJson(const StudySummary& s) {
  const StudySettings& st = s.study;
  std::string j = "{\n";
  j += "  \"format\": " + jsonString(kSummaryFormat) + ",\n";
  j += "  \"study\": {\"scenario\": " + jsonString(st.scenario) +
       ", \"scenario_hash\": " + jsonString(st.scenario_hash) + ", \"mode\": " + jsonString(st.mode) +
       ", \"config\": " + jsonString(st.config) + ", \"config_hash\": " + jsonString(st.config_hash) +
       ", \"seeds\": " + jsonString(seedRange(st)) + ", \"divergence_bound_m\": " + num(st.divergence_bound_m) +
       ", \"ablation\": " + jsonString(describeAblation(st.ablation)) + "},\n";
  j += "  \"seeds\": {\"expected\": " + std::to_string(st.seedCount()) +
       ", \"finished\": " + std::to_string(s.results.size()) + ", \"missing\": " + std::to_string(s.missing.size());
  for (const auto& [status, n] : s.counts) j += ", " + jsonString(toString(status)) + ": " + std::to_string(n);
  j += ", \"failures\": " + std::to_string(s.failures) + "},\n";
  j += "  \"missing_seeds\": [";
  for (size_t i = 0; i < s.missing.size(); ++i) j += (i ? ", " : "") + std::to_string(s.missing[i]);
  j += "],\n";
  j += "  \"not_ok\": [";
  bool first = true;
  for (const auto& [seed, r] : s.results) {
    if (r.status == SeedStatus::kOk) continue;
    j += std::string(first ? "" : ",") + "\n    {\"seed\": " + std::to_string(seed) +
         ", \"status\": " + jsonString(toString(r.status)) + ", \"reason\": " + jsonString(r.reason) +
         ", \"log\": " + jsonString("seeds/seed_" + std::to_string(seed) + ".log") + "}";
    first = false;
  }
  j += first ? "],\n" : "\n  ],\n";
  j += "  \"metrics\": {";
  for (size_t i = 0; i < s.metrics.size(); ++i) {
    const MetricSummary& m = s.metrics[i];
    j += std::string(i ? "," : "") + "\n    " + jsonString(m.name) + ": {\"unit\": " + jsonString(m.unit) +
         ", \"n\": " + std::to_string(m.n) + ", \"mean\": " + num(m.mean) + ", \"median\": " + num(m.median) +
         ", \"p95\": " + num(m.p95) + ", \"max\": " + num(m.max) + "}";
  }
  j += "\n  },\n";
  j += "  \"anees\": {\n    \"position\": " + aneesJson(s.anees_position) +
       ",\n    \"attitude\": " + aneesJson(s.anees_attitude) + ",\n    \"heading\": " + aneesJson(s.anees_heading) +
       "\n  }\n";
  j += "}\n";
  return j;
}

std::string summaryMarkdown(const StudySummary& s) {
  const StudySettings& st = s.study;
  std::string m = "# Monte Carlo study\n\n";
  m += "| setting | value |\n|---|---|\n";
  m += "| scenario | `" + st.scenario + "` (" + st.scenario_hash + ") |\n";
  m += "| mode | " + st.mode + " |\n";
  m += "| config | " + (st.config.empty() ? std::string("none") : "`" + st.config + "` (" + st.config_hash + ")") +
       " |\n";
  m += "| sensor seeds | " + seedRange(st) + " (" + std::to_string(st.seedCount()) + ") |\n";
  m += "| divergence bound | " + fmt("%g", st.divergence_bound_m) + " m position error, or a non-finite state |\n";
  m += "| ablation | " + describeAblation(st.ablation) + " |\n\n";

  m += "## Seeds\n\n";
  m += std::to_string(s.results.size()) + " of " + std::to_string(st.seedCount()) + " finished";
  if (!s.missing.empty()) m += " (**" + std::to_string(s.missing.size()) + " missing**: the study is incomplete)";
  m += ". ";
  bool first = true;
  for (const auto& [status, n] : s.counts) {
    m += std::string(first ? "" : ", ") + toString(status) + " " + std::to_string(n);
    first = false;
  }
  m += "; failures " + std::to_string(s.failures) + ", diverged " + std::to_string(s.counts.at(SeedStatus::kDiverged)) +
       ".\n\n";
  if (s.results.size() > static_cast<size_t>(s.counts.at(SeedStatus::kOk))) {
    m += "| seed | status | reason | log |\n|---|---|---|---|\n";
    for (const auto& [seed, r] : s.results) {
      if (r.status == SeedStatus::kOk) continue;
      const std::string log = "seeds/seed_" + std::to_string(seed) + ".log";
      std::string reason = r.reason;
      for (char& c : reason) {
        if (c == '|' || c == '\n') c = ' ';
      }
      m += "| " + std::to_string(seed) + " | " + toString(r.status) + " | " + reason + " | [" + log + "](" + log +
           ") |\n";
    }
    m += "\n";
  }

  m += "## Metrics over the ok seeds\n\n";
  m += "| metric | unit | n | mean | median | p95 | max |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const MetricSummary& ms : s.metrics) {
    if (ms.n == 0) {
      m += "| " + ms.name + " | " + ms.unit + " | 0 | – | – | – | – |\n";
      continue;
    }
    m += "| " + ms.name + " | " + ms.unit + " | " + std::to_string(ms.n) + " | " + fmt("%.4g", ms.mean) + " | " +
         fmt("%.4g", ms.median) + " | " + fmt("%.4g", ms.p95) + " | " + fmt("%.4g", ms.max) + " |\n";
  }
  m += "\n";
  for (const SeedMetric& sm : seedMetrics()) m += "- `" + std::string(sm.name) + "`: " + sm.description + "\n";
  m += "\n![metric distributions](plots/metrics.png)\n\n";

  // Camera studies only. The counts depend on how the study ran (what the cache held, which seeds went first and
  // side by side), so this section, unlike the rest, may differ between two runs of one study; summary.json has
  // no such figure.
  uint64_t hits = 0, misses = 0, seeds_with_frames = 0;
  for (const auto& [seed, r] : s.results) {
    hits += r.render_cache_hits;
    misses += r.render_cache_misses;
    seeds_with_frames += r.render_cache_hits + r.render_cache_misses > 0 ? 1 : 0;
  }
  if (hits + misses > 0) {
    m += "## Render cache\n\n";
    m += std::to_string(hits) + " of " + std::to_string(hits + misses) + " camera frames read from the cache (" +
         fmt("%.1f", 100.0 * static_cast<double>(hits) / static_cast<double>(hits + misses)) + " % hit rate), " +
         std::to_string(misses) + " rendered, over " + std::to_string(seeds_with_frames) +
         " seeds (doc/camera_pipeline.md). This depends on how the study ran, not on its results.\n\n";
    m += "| seed | frames from the cache | frames rendered |\n|---:|---:|---:|\n";
    for (const auto& [seed, r] : s.results) {
      if (r.render_cache_hits + r.render_cache_misses == 0) continue;
      m += "| " + std::to_string(seed) + " | " + std::to_string(r.render_cache_hits) + " | " +
           std::to_string(r.render_cache_misses) + " |\n";
    }
    m += "\n";
  }

  m += "## Consistency (ANEES over the ok seeds)\n\n";
  if (!s.anees_position) {
    m += "No ok seed has a NEES.\n";
    return m;
  }
  m += "At each epoch common to all N runs, ANEES = (1/N) Σ NEES; the estimator is consistent at 95 % when it lies "
       "in [χ²₀.₀₂₅(N·dof), χ²₀.₉₇₅(N·dof)] / N.\n\n";
  m += "| quantity | dof | runs N | epochs | mean ANEES | 95 % bounds | inside | below | above |\n"
       "|---|---:|---:|---:|---:|---|---:|---:|---:|\n";
  const std::pair<const char*, const std::optional<AneesReport>*> rows[] = {
      {"position", &s.anees_position}, {"attitude", &s.anees_attitude}, {"heading", &s.anees_heading}};
  for (const auto& [name, rep] : rows) {
    const AneesReport& r = **rep;
    const double e = std::max<double>(1.0, static_cast<double>(r.anees.size()));
    m += std::string("| ") + name + " | " + std::to_string(r.dof) + " | " + std::to_string(r.runs) + " | " +
         std::to_string(r.anees.size()) + " | " + fmt("%.3f", r.mean) + " | [" + fmt("%.3f", r.lower) + ", " +
         fmt("%.3f", r.upper) + "] | " + fmt("%.1f", 100.0 * r.inside / e) + " % | " +
         fmt("%.1f", 100.0 * r.below / e) + " % | " + fmt("%.1f", 100.0 * r.above / e) + " % |\n";
  }
  m += "\n![ANEES against its bounds](plots/anees.png)\n";
  return m;
}

std::string metricsCsv(const StudySummary& s) {
  std::string c = "seed,status";
  for (const SeedMetric& m : seedMetrics()) c += std::string(",") + m.name;
  c += "\n";
  for (const auto& [seed, r] : s.results) {
    c += std::to_string(seed) + "," + toString(r.status);
    for (const SeedMetric& m : seedMetrics()) {
      const auto it = r.metrics.find(m.name);
      c += ",";
      if (it != r.metrics.end() && std::isfinite(it->second)) c += jsonNumber(it->second);
    }
    c += "\n";
  }
  return c;
}

namespace {

/// anees.csv, handed to `out` a row at a time: a day-long study has 260,000 rows (21 MB), which the study process
/// writes to the file as they come instead of building the text first.
void forEachAneesCsvPiece(const StudySummary& s, const std::function<void(const std::string&)>& out) {
  out("quantity,time_s,anees,lower,upper\n");
  const std::pair<const char*, const std::optional<AneesReport>*> rows[] = {
      {"position", &s.anees_position}, {"attitude", &s.anees_attitude}, {"heading", &s.anees_heading}};
  for (const auto& [name, rep] : rows) {
    if (!*rep) continue;
    const AneesReport& r = **rep;
    for (size_t i = 0; i < r.anees.size(); ++i) {
      out(std::string(name) + "," + jsonNumber(r.time_s[i], "%.6f") + "," + jsonNumber(r.anees[i]) + "," +
          jsonNumber(r.lower) + "," + jsonNumber(r.upper) + "\n");
    }
  }
}

}  // namespace

std::string aneesCsv(const StudySummary& s) {
  std::string c;
  forEachAneesCsvPiece(s, [&c](const std::string& piece) { c += piece; });
  return c;
}

std::string timingsJson(const StudySummary& s) {
  std::vector<double> walls;
  std::string per_seed;
  for (const auto& [seed, r] : s.results) {
    per_seed += std::string(per_seed.empty() ? "" : ", ") + jsonString(std::to_string(seed)) + ": " +
                jsonNumber(r.wall_s, "%.3f");
    walls.push_back(r.wall_s);
  }
  const ErrorStatistics st = computeStatistics(walls);
  uint64_t hits = 0, misses = 0;
  for (const auto& [seed, r] : s.results) {
    hits += r.render_cache_hits;
    misses += r.render_cache_misses;
  }
  return "{\n  \"seeds\": " + std::to_string(walls.size()) +
         ",\n  \"render_cache_hits\": " + std::to_string(hits) +
         ",\n  \"render_cache_misses\": " + std::to_string(misses) +
         ",\n  \"seed_wall_s_sum\": " + jsonNumber(st.mean * static_cast<double>(st.n), "%.3f") +
         ",\n  \"seed_wall_s_median\": " + jsonNumber(st.median, "%.3f") +
         ",\n  \"seed_wall_s_max\": " + jsonNumber(st.max, "%.3f") + ",\n  \"seed_wall_s\": {" + per_seed + "}\n}\n";
}

void writeStudyReport(const std::string& dir, const StudySummary& s) {
  writeTextFileAtomically(dir + "/metrics.csv", metricsCsv(s));
  writeFileAtomically(dir + "/anees.csv", [&s](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    forEachAneesCsvPiece(s, [&out](const std::string& piece) { out << piece; });
    if (!out.flush()) throw InputError(tmp, 0, "", "write error");
  });
  writeTextFileAtomically(dir + "/timings.json", timingsJson(s));
  writeTextFileAtomically(dir + "/summary.md", summaryMarkdown(s));
  writeTextFileAtomically(dir + "/summary.json", summaryJson(s));
}

}  // namespace gvins::tools::montecarlo
