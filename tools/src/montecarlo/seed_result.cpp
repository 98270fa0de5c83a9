#include "gvins/tools/montecarlo/seed_result.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/montecarlo/seed_file_scan.h"
#include "gvins/tools/output_files.h"

namespace gvins::tools::montecarlo {

namespace ys = yaml_strict;
namespace fs = std::filesystem;

namespace {

constexpr SeedStatus kAllStatuses[] = {SeedStatus::kOk,    SeedStatus::kDiverged, SeedStatus::kNoEstimate,
                                       SeedStatus::kError, SeedStatus::kCrashed,  SeedStatus::kTimeout};

std::string numberList(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    s += jsonNumber(v[i]);
  }
  return s + "]";
}

std::vector<double> readNumberList(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsSequence()) throw InputError(file, ys::lineOf(n), key, "must be a list of numbers");
  std::vector<double> v;
  v.reserve(n.size());
  for (const YAML::Node& e : n) {
    v.push_back(e.IsNull() ? std::numeric_limits<double>::quiet_NaN() : ys::as<double>(e, file, key, "a number"));
  }
  return v;
}

std::string neesJson(const NeesSeries& s) {
  return "{\"time_s\": " + numberList(s.time_s) + ", \"nees\": " + numberList(s.nees) + "}";
}

NeesSeries readNees(const YAML::Node& map, const std::string& file, const std::string& key, SeedFileScan* scan,
                    NeesList time_list) {
  const YAML::Node n = map[key];
  if (!n.IsMap()) throw InputError(file, ys::lineOf(map), "nees." + key, "missing or not an object");
  ys::checkKeys(n, file, "nees." + key, {"time_s", "nees"});
  NeesSeries s;
  std::size_t times = 0, values = 0;
  if (scan) {
    // The scan found both lists where the tree has them (else the tree would not have passed the checks above
    // with empty lists); they are read (and moved out of the scan), and the tree's lists are empty.
    ScannedList& t = scan->lists[static_cast<std::size_t>(time_list)];
    ScannedList& v = scan->lists[static_cast<std::size_t>(time_list) + 1];
    if (!t.found || !v.found || !n["time_s"].IsSequence() || !n["nees"].IsSequence() || n["time_s"].size() != 0 ||
        n["nees"].size() != 0) {
      throw InputError(file, ys::lineOf(n), "nees." + key, "not where the streaming reading found it");
    }
    s = {std::move(t.values), std::move(v.values)};
    times = t.count;
    values = v.count;
  } else {
    s = {readNumberList(n["time_s"], file, "nees." + key + ".time_s"),
         readNumberList(n["nees"], file, "nees." + key + ".nees")};
    times = s.time_s.size();
    values = s.nees.size();
  }
  if (times != values) throw InputError(file, ys::lineOf(n), "nees." + key, "time_s and nees differ in length");
  return s;
}

/// The seed of a file name "seed_S.json", nullopt for any other name.
std::optional<uint64_t> seedOfName(const std::string& name) {
  const std::string prefix = "seed_", suffix = ".json";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  return sim::parseSeed(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()));
}

}  // namespace

const char* toString(SeedStatus s) {
  switch (s) {
    case SeedStatus::kOk:
      return "ok";
    case SeedStatus::kDiverged:
      return "diverged";
    case SeedStatus::kNoEstimate:
      return "no_estimate";
    case SeedStatus::kError:
      return "error";
    case SeedStatus::kCrashed:
      return "crashed";
    case SeedStatus::kTimeout:
      return "timeout";
  }
  return "?";
}

bool isFailure(SeedStatus s) { return s != SeedStatus::kOk && s != SeedStatus::kDiverged; }

const std::vector<SeedMetric>& seedMetrics() {
  static const std::vector<SeedMetric> kMetrics = {
      {"ate_m", "m",
       "ATE RMSE of position over the poses outside GNSS outages, after the mode's alignment (posyaw for vins, "
       "none otherwise)"},
      {"are_deg", "deg", "ARE RMSE of attitude, same poses and alignment"},
      {"horiz_rms_m", "m", "horizontal position error RMS, unaligned, outside GNSS outages"},
      {"roll_rms_deg", "deg", "roll error RMS (Euler angles of R_truth^-1 R_est), outside GNSS outages"},
      {"pitch_rms_deg", "deg", "pitch error RMS, outside GNSS outages"},
      {"yaw_rms_deg", "deg", "yaw error RMS, outside GNSS outages"},
      {"max_position_error_m", "m", "largest 3D position error, unaligned, every pose (outages included)"},
      {"outage_drift_rms_m", "m", "RMS over the GNSS outages of the largest horizontal error inside each"},
      // The paper's Tables I and II: mean relative errors over every pose (outages included), no alignment.
      {"rte_50m_percent", "%", "mean RTE over 50 m sub-trajectories (rpg/evo), every pose"},
      {"rre_50m_deg", "deg", "mean RRE over 50 m sub-trajectories"},
      {"rte_100m_percent", "%", "mean RTE over 100 m"},
      {"rre_100m_deg", "deg", "mean RRE over 100 m"},
      {"rte_150m_percent", "%", "mean RTE over 150 m"},
      {"rre_150m_deg", "deg", "mean RRE over 150 m"},
      {"rte_200m_percent", "%", "mean RTE over 200 m"},
      {"rre_200m_deg", "deg", "mean RRE over 200 m"},
      // Camera runs: the online calibration at the end of the run against the true one the frames were rendered
      // with (sensors.yaml states sensors.camera.assumed).
      // Their resolutions: a calibration known to 1 mm, 0.01° and 0.1 ms is known; the spread of a well-held prior
      // (ci_camera vins: 0.02-0.14 mm over seeds 1-11) is not a finding.
      {"extrinsic_translation_error_m", "m", "final |t_b_c estimated - true| (camera runs)", 1e-3},
      {"extrinsic_rotation_error_deg", "deg", "final angle of R_b_c_true^T R_b_c_estimated (camera runs)", 0.01},
      {"td_abs_error_ms", "ms", "final |td estimated - true| (camera runs)", 0.1},
  };
  return kMetrics;
}

std::string seedsDir(const std::string& dir) { return dir + "/seeds"; }
std::string seedResultPath(const std::string& dir, uint64_t seed) {
  return seedsDir(dir) + "/seed_" + std::to_string(seed) + ".json";
}
std::string seedLogPath(const std::string& dir, uint64_t seed) {
  return seedsDir(dir) + "/seed_" + std::to_string(seed) + ".log";
}

std::string seedResultJson(const SeedResult& r) {
  std::string j = "{\n";
  j += "  \"seed\": " + std::to_string(r.seed) + ",\n";
  j += "  \"status\": " + jsonString(toString(r.status)) + ",\n";
  j += "  \"reason\": " + jsonString(r.reason) + ",\n";
  j += "  \"metrics\": {";
  bool first = true;
  for (const auto& [name, value] : r.metrics) {
    j += std::string(first ? "" : ",") + "\n    " + jsonString(name) + ": " + jsonNumber(value);
    first = false;
  }
  j += first ? "},\n" : "\n  },\n";
  j += "  \"nees\": {\n";
  j += "    \"position\": " + neesJson(r.nees_position) + ",\n";
  j += "    \"attitude\": " + neesJson(r.nees_attitude) + ",\n";
  j += "    \"heading\": " + neesJson(r.nees_heading) + "\n";
  j += "  },\n";
  j += "  \"render_cache\": {\"hits\": " + std::to_string(r.render_cache_hits) +
       ", \"misses\": " + std::to_string(r.render_cache_misses) + "},\n";
  j += "  \"wall_s\": " + jsonNumber(r.wall_s) + "\n";
  j += "}\n";
  return j;
}

namespace {

/// A result from its YAML tree; the NEES lists from `scan` when the tree is a scan's skeleton.
SeedResult parseSeedTree(const YAML::Node& root, const std::string& file, SeedFileScan* scan) {
  if (!root.IsMap()) throw InputError(file, 1, "", "must be a JSON object (a Monte Carlo seed result)");
  ys::checkKeys(root, file, "", {"seed", "status", "reason", "metrics", "nees", "render_cache", "wall_s"});
  SeedResult r;
  r.seed = ys::as<uint64_t>(root["seed"], file, "seed", "an unsigned integer");
  const std::string status = ys::as<std::string>(root["status"], file, "status", "a string");
  bool known = false;
  for (SeedStatus s : kAllStatuses) {
    if (status == toString(s)) {
      r.status = s;
      known = true;
    }
  }
  if (!known) {
    throw InputError(file, ys::lineOf(root["status"]), "status",
                     "unknown status '" + status + "' (ok, diverged, no_estimate, error, crashed, timeout)");
  }
  r.reason = ys::as<std::string>(root["reason"], file, "reason", "a string");
  const YAML::Node metrics = root["metrics"];
  if (!metrics.IsMap()) throw InputError(file, ys::lineOf(root), "metrics", "missing or not an object");
  std::set<std::string> names;
  for (const SeedMetric& m : seedMetrics()) names.insert(m.name);
  ys::checkKeys(metrics, file, "metrics", names);
  for (const auto& kv : metrics) {
    const std::string name = kv.first.as<std::string>();
    r.metrics[name] = kv.second.IsNull() ? std::numeric_limits<double>::quiet_NaN()
                                         : ys::as<double>(kv.second, file, "metrics." + name, "a number or null");
  }
  const YAML::Node nees = root["nees"];
  if (!nees.IsMap()) throw InputError(file, ys::lineOf(root), "nees", "missing or not an object");
  ys::checkKeys(nees, file, "nees", {"position", "attitude", "heading"});
  r.nees_position = readNees(nees, file, "position", scan, NeesList::kPositionTime);
  r.nees_attitude = readNees(nees, file, "attitude", scan, NeesList::kAttitudeTime);
  r.nees_heading = readNees(nees, file, "heading", scan, NeesList::kHeadingTime);
  // render_cache is optional: results written before it existed (a resumed study) have none.
  if (const YAML::Node cache = root["render_cache"]) {
    if (!cache.IsMap()) throw InputError(file, ys::lineOf(cache), "render_cache", "not an object");
    ys::checkKeys(cache, file, "render_cache", {"hits", "misses"});
    r.render_cache_hits = ys::as<uint64_t>(cache["hits"], file, "render_cache.hits", "an unsigned integer");
    r.render_cache_misses = ys::as<uint64_t>(cache["misses"], file, "render_cache.misses", "an unsigned integer");
  }
  r.wall_s = ys::as<double>(root["wall_s"], file, "wall_s", "a number");
  return r;
}

}  // namespace

SeedResult parseSeedResult(const std::string& text, const std::string& file) {
  return parseSeedTree(ys::parse(text, file), file, nullptr);
}

void writeSeedResult(const std::string& dir, const SeedResult& r) {
  std::error_code ec;
  fs::create_directories(seedsDir(dir), ec);
  if (ec) throw InputError(seedsDir(dir), 0, "", "cannot create the folder: " + ec.message());
  const std::string text = seedResultJson(r);
  writeFileAtomically(seedResultPath(dir, r.seed), [&text](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw InputError(tmp, 0, "", "write error");
  });
}

namespace {

SeedResult readResultFile(const std::string& file, NeesReading nees) {
  const bool keep = nees == NeesReading::kKeep;
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, 0, "", "cannot read the seed result");
    if (std::optional<SeedFileScan> scan = scanSeedFile(in, keep)) {
      try {
        return parseSeedTree(ys::parse(scan->skeleton, file), file, &*scan);
      } catch (const InputError&) {
        // Not a valid result: the whole-file reading below gives the error, exactly as it always has.
      }
    }
  }
  // Not plain JSON (hand-edited, YAML syntax) or not valid: the whole text through the YAML tree.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "", "cannot read the seed result");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SeedResult r = parseSeedResult(text, file);
  if (!keep) r.nees_position = r.nees_attitude = r.nees_heading = NeesSeries{};
  return r;
}

}  // namespace

std::optional<SeedResult> readSeedResult(const std::string& dir, uint64_t seed, NeesReading nees) {
  const std::string file = seedResultPath(dir, seed);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  return readResultFile(file, nees);
}

std::map<uint64_t, SeedResult> readSeedResults(const std::string& dir, NeesReading nees,
                                               const std::function<void(SeedResult&)>& visit) {
  std::map<uint64_t, SeedResult> results;
  std::error_code ec;
  if (!fs::is_directory(seedsDir(dir), ec)) return results;
  // Listed first, then read in seed order: `visit` sees the seeds in that order (and the first bad file in it is
  // the one reported), however the folder lists them.
  std::map<uint64_t, std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(seedsDir(dir), ec)) {
    const std::optional<uint64_t> seed = seedOfName(e.path().filename().string());
    if (seed) files.emplace(*seed, e.path().string());
  }
  if (ec) throw InputError(seedsDir(dir), 0, "", "cannot list the folder: " + ec.message());
  for (const auto& [seed, file] : files) {
    SeedResult r = readResultFile(file, nees);
    if (r.seed != seed) {
      throw InputError(
          file, 0, "seed",
          "the file is named for seed " + std::to_string(seed) + " but holds seed " + std::to_string(r.seed));
    }
    if (visit) visit(r);
    results.emplace(seed, std::move(r));
  }
  return results;
}

void removePartialFiles(const std::string& dir) {
  const std::string suffix = kPartialSuffix;
  for (const std::string& folder : {dir, seedsDir(dir)}) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> stale;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
      const std::string name = e.path().filename().string();
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        stale.push_back(e.path());
      }
    }
    for (const fs::path& p : stale) fs::remove(p, ec);
  }
}

}  // namespace gvins::tools::montecarlo
