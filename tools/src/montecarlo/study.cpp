#include "gvins/tools/montecarlo/study.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/output_files.h"

namespace gvins::tools::montecarlo {

namespace ys = yaml_strict;
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "gvins-montecarlo-study 1";

std::string optionalBool(const std::optional<bool>& b) { return b ? (*b ? "true" : "false") : "null"; }

std::optional<bool> readOptionalBool(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return ys::as<bool>(n, file, key, "true, false or null");
}

std::string readString(const YAML::Node& map, const std::string& file, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) ys::failMissing(map, file, "", key, {});
  return ys::as<std::string>(n, file, key, "a string");
}

std::string describe(const std::string& v) { return v.empty() ? "none" : v; }

}  // namespace

std::string studyFile(const std::string& dir) { return dir + "/study.json"; }

std::string fileContentHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot read the file");
  uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 0x100000001b3ULL;  // FNV 64-bit prime
  }
  if (in.bad()) throw InputError(path, 0, "", "read error");
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string studyJson(const StudySettings& s) {
  const StudyAblation& a = s.ablation;
  std::string j = "{\n";
  j += "  \"format\": " + jsonString(kFormat) + ",\n";
  j += "  \"scenario\": " + jsonString(s.scenario) + ",\n";
  j += "  \"scenario_hash\": " + jsonString(s.scenario_hash) + ",\n";
  j += "  \"mode\": " + jsonString(s.mode) + ",\n";
  j += "  \"config\": " + jsonString(s.config) + ",\n";
  j += "  \"config_hash\": " + jsonString(s.config_hash) + ",\n";
  j += "  \"first_seed\": " + std::to_string(s.first_seed) + ",\n";
  j += "  \"last_seed\": " + std::to_string(s.last_seed) + ",\n";
  j += "  \"divergence_bound_m\": " + jsonNumber(s.divergence_bound_m) + ",\n";
  j += "  \"ablation\": {\n";
  j += "    \"outages\": " + jsonString(a.outages) + ",\n";
  j += "    \"odometer\": " + optionalBool(a.odometer) + ",\n";
  j += "    \"earth_rotation\": " + optionalBool(a.earth_rotation) + ",\n";
  j += "    \"ins_aiding\": " + optionalBool(a.ins_aiding) + ",\n";
  j += "    \"noise_scale\": " + jsonNumber(a.noise_scale) + ",\n";
  j += "    \"truth_noise_scale\": " + jsonNumber(a.truth_noise_scale) + "\n";
  j += "  },\n";
  j += "  \"timeout_s\": " + jsonNumber(s.timeout_s) + "\n";
  j += "}\n";
  return j;
}

StudySettings parseStudy(const std::string& text, const std::string& file) {
  const YAML::Node root = ys::parse(text, file);
  if (!root.IsMap()) throw InputError(file, 1, "", "must be a JSON object (a Monte Carlo study file)");
  ys::checkKeys(root, file, "",
                {"format", "scenario", "scenario_hash", "mode", "config", "config_hash", "first_seed", "last_seed",
                 "divergence_bound_m", "ablation", "timeout_s"});
  if (readString(root, file, "format") != kFormat) {
    throw InputError(file, ys::lineOf(root["format"]), "format", std::string("expected '") + kFormat + "'");
  }
  StudySettings s;
  s.scenario = readString(root, file, "scenario");
  s.scenario_hash = readString(root, file, "scenario_hash");
  s.mode = readString(root, file, "mode");
  s.config = readString(root, file, "config");
  s.config_hash = readString(root, file, "config_hash");
  s.first_seed = ys::as<uint64_t>(root["first_seed"], file, "first_seed", "an unsigned integer");
  s.last_seed = ys::as<uint64_t>(root["last_seed"], file, "last_seed", "an unsigned integer");
  if (s.last_seed < s.first_seed) throw InputError(file, ys::lineOf(root["last_seed"]), "last_seed", "< first_seed");
  s.divergence_bound_m = ys::as<double>(root["divergence_bound_m"], file, "divergence_bound_m", "a number");
  s.timeout_s = ys::as<double>(root["timeout_s"], file, "timeout_s", "a number");
  const YAML::Node a = root["ablation"];
  if (!a.IsMap()) throw InputError(file, ys::lineOf(root), "ablation", "missing or not an object");
  ys::checkKeys(a, file, "ablation",
                {"outages", "odometer", "earth_rotation", "ins_aiding", "noise_scale", "truth_noise_scale"});
  s.ablation.outages = ys::as<std::string>(a["outages"], file, "ablation.outages", "a string");
  s.ablation.odometer = readOptionalBool(a["odometer"], file, "ablation.odometer");
  s.ablation.earth_rotation = readOptionalBool(a["earth_rotation"], file, "ablation.earth_rotation");
  s.ablation.ins_aiding = readOptionalBool(a["ins_aiding"], file, "ablation.ins_aiding");
  s.ablation.noise_scale = ys::as<double>(a["noise_scale"], file, "ablation.noise_scale", "a number");
  s.ablation.truth_noise_scale = ys::as<double>(a["truth_noise_scale"], file, "ablation.truth_noise_scale", "a number");
  validateAblation(s.ablation, file);
  return s;
}

StudySettings readStudy(const std::string& dir) {
  const std::string file = studyFile(dir);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "", "cannot read the study file (is " + dir + " a Monte Carlo study folder?)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseStudy(text, file);
}

void writeStudy(const std::string& dir, const StudySettings& s) {
  const std::string text = studyJson(s);
  writeFileAtomically(studyFile(dir), [&text](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw InputError(tmp, 0, "", "write error");
  });
}

StudyLock::StudyLock(const std::string& dir) {
  const std::string path = dir + "/lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path, 0, "", std::string("cannot open the study's lock file: ") + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    fd_ = -1;
    throw InputError(dir, 0, "", "another gvins montecarlo is running this study (it holds " + path + ")");
  }
}

StudyLock::~StudyLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

std::string studyDifference(const StudySettings& a, const StudySettings& b) {
  auto diff = [](const std::string& what, const std::string& x, const std::string& y) {
    return what + ": the study has " + x + ", the command " + y;
  };
  if (a.scenario_hash != b.scenario_hash) {
    return diff("scenario content (" + a.scenario + " vs " + b.scenario + ")", a.scenario_hash, b.scenario_hash);
  }
  if (a.mode != b.mode) return diff("mode", a.mode, b.mode);
  if (a.config_hash != b.config_hash) {
    return diff("--config (" + describe(a.config) + " vs " + describe(b.config) + ")", describe(a.config_hash),
                describe(b.config_hash));
  }
  if (a.first_seed != b.first_seed || a.last_seed != b.last_seed) {
    return diff("seeds", std::to_string(a.first_seed) + ":" + std::to_string(a.last_seed),
                std::to_string(b.first_seed) + ":" + std::to_string(b.last_seed));
  }
  if (a.divergence_bound_m != b.divergence_bound_m) {
    return diff("--divergence-m", jsonNumber(a.divergence_bound_m, "%g"), jsonNumber(b.divergence_bound_m, "%g"));
  }
  if (!(a.ablation == b.ablation)) {
    return diff("ablation", describeAblation(a.ablation), describeAblation(b.ablation));
  }
  return "";
}

void checkResumable(const std::string& dir, const StudySettings& req) {
  std::error_code ec;
  if (fs::exists(studyFile(dir), ec)) {
    const StudySettings stored = readStudy(dir);
    const std::string diff = studyDifference(stored, req);
    if (!diff.empty()) {
      throw InputError(studyFile(dir), 0, "",
                       "this study was started with other settings (" + diff +
                           "); resume it with its own settings, or choose a new --out folder");
    }
  } else if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError(dir, 0, "", "exists and is not a Monte Carlo study folder (no study.json): choose a new --out");
  }
}

std::vector<uint64_t> seedsToRun(const std::string& dir, const StudySettings& req, bool retry_failed,
                                 std::size_t* kept) {
  std::error_code ec;
  const std::map<uint64_t, SeedResult> done =
      fs::is_directory(seedsDir(dir), ec) ? readSeedResults(dir, NeesReading::kSkip) : std::map<uint64_t, SeedResult>{};
  std::vector<uint64_t> todo;
  *kept = 0;
  for (uint64_t seed = req.first_seed;; ++seed) {
    const auto it = done.find(seed);
    if (it == done.end() || (retry_failed && isFailure(it->second.status)))
      todo.push_back(seed);
    else
      ++*kept;
    if (seed == req.last_seed) break;
  }
  return todo;
}

std::unique_ptr<StudyLock> openStudy(const std::string& dir, const StudySettings& req) {
  std::error_code ec;
  fs::create_directories(seedsDir(dir), ec);
  if (ec) throw InputError(dir, 0, "", "cannot create the study folder: " + ec.message());
  auto lock = std::make_unique<StudyLock>(dir);
  writeStudy(dir, req);
  removePartialFiles(dir);
  return lock;
}

}  // namespace gvins::tools::montecarlo
