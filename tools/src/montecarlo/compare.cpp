#include "gvins/tools/montecarlo/compare.h"

#include <cmath>
#include <fstream>

#include "gvins/common/error.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/output_files.h"

namespace gvins::tools::montecarlo {

namespace {

std::string num(double v) { return jsonNumber(v, "%.10g"); }

}  // namespace

std::string compareDirA(const std::string& dir) { return dir + "/a"; }
std::string compareDirB(const std::string& dir) { return dir + "/b"; }

StudyComparison compareStudies(const std::string& dir) {
  StudyComparison c;
  c.a = aggregateStudy(compareDirA(dir));
  c.b = aggregateStudy(compareDirB(dir));
  // The comparison is paired only if the studies differ in their configuration alone.
  StudySettings a = c.a.study, b = c.b.study;
  a.config = b.config;
  a.config_hash = b.config_hash;
  const std::string diff = studyDifference(a, b);
  if (!diff.empty()) throw InputError(studyFile(compareDirB(dir)), 0, "", "not comparable with study a: " + diff);
  for (const SeedMetric& m : seedMetrics()) {
    PairedDifference p;
    p.name = m.name;
    p.unit = m.unit;
    std::vector<double> va, vb, d;
    for (const auto& [seed, ra] : c.a.results) {
      const auto rb = c.b.results.find(seed);
      if (ra.status != SeedStatus::kOk || rb == c.b.results.end() || rb->second.status != SeedStatus::kOk) continue;
      const auto ia = ra.metrics.find(m.name);
      const auto ib = rb->second.metrics.find(m.name);
      if (ia == ra.metrics.end() || ib == rb->second.metrics.end()) continue;
      va.push_back(ia->second);
      vb.push_back(ib->second);
      d.push_back(ib->second - ia->second);
      if (d.back() < 0.0) ++p.b_lower;
    }
    if (!d.empty()) {
      const ErrorStatistics sd = computeStatistics(d);
      p.n = sd.n;
      p.mean_a = computeStatistics(va).mean;
      p.mean_b = computeStatistics(vb).mean;
      p.mean = sd.mean;
      p.std = sd.std;
      p.median = sd.median;
      p.min = sd.min;
      p.max = sd.max;
    }
    c.metrics.push_back(p);
  }
  return c;
}

std::string comparisonJson(const StudyComparison& c) {
  std::string j = "{\n  \"format\": \"gvins-montecarlo-compare 1\",\n";
  j += "  \"a\": {\"config\": " + jsonString(c.a.study.config) +
       ", \"config_hash\": " + jsonString(c.a.study.config_hash) +
       ", \"ok\": " + std::to_string(c.a.counts.at(SeedStatus::kOk)) + "},\n";
  j += "  \"b\": {\"config\": " + jsonString(c.b.study.config) +
       ", \"config_hash\": " + jsonString(c.b.study.config_hash) +
       ", \"ok\": " + std::to_string(c.b.counts.at(SeedStatus::kOk)) + "},\n";
  j += "  \"paired_differences_b_minus_a\": {";
  for (size_t i = 0; i < c.metrics.size(); ++i) {
    const PairedDifference& p = c.metrics[i];
    j += std::string(i ? "," : "") + "\n    " + jsonString(p.name) + ": {\"unit\": " + jsonString(p.unit) +
         ", \"n\": " + std::to_string(p.n) + ", \"mean_a\": " + num(p.mean_a) + ", \"mean_b\": " + num(p.mean_b) +
         ", \"mean\": " + num(p.mean) + ", \"std\": " + num(p.std) + ", \"median\": " + num(p.median) +
         ", \"min\": " + num(p.min) + ", \"max\": " + num(p.max) + ", \"b_lower\": " + std::to_string(p.b_lower) + "}";
  }
  j += "\n  }\n}\n";
  return j;
}

std::string comparisonMarkdown(const StudyComparison& c) {
  auto f = [](double v) { return jsonNumber(v, "%.4g"); };
  std::string m = "# Monte Carlo comparison\n\n";
  m += "Same scenario, mode, seeds and ablation; configuration a = `" +
       (c.a.study.config.empty() ? std::string("none") : c.a.study.config) + "`, b = `" +
       (c.b.study.config.empty() ? std::string("none") : c.b.study.config) + "`. Full reports: [a](a/summary.md), " +
       "[b](b/summary.md).\n\n";
  m += "Paired differences d = b − a over the seeds ok in both (`b lower`: seeds where b has the smaller value).\n\n";
  m += "| metric | unit | n | mean a | mean b | mean d | std d | median d | min d | max d | b lower |\n"
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PairedDifference& p : c.metrics) {
    if (p.n == 0) {
      m += "| " + p.name + " | " + p.unit + " | 0 | – | – | – | – | – | – | – | – |\n";
      continue;
    }
    m += "| " + p.name + " | " + p.unit + " | " + std::to_string(p.n) + " | " + f(p.mean_a) + " | " + f(p.mean_b) +
         " | " + f(p.mean) + " | " + f(p.std) + " | " + f(p.median) + " | " + f(p.min) + " | " + f(p.max) + " | " +
         std::to_string(p.b_lower) + " |\n";
  }
  return m;
}

void writeComparisonReport(const std::string& dir, const StudyComparison& c) {
  writeStudyReport(compareDirA(dir), c.a);
  writeStudyReport(compareDirB(dir), c.b);
  writeTextFileAtomically(dir + "/compare.md", comparisonMarkdown(c));
  writeTextFileAtomically(dir + "/compare.json", comparisonJson(c));
}

}  // namespace gvins::tools::montecarlo
