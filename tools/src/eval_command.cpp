#include "gvins/tools/eval_command.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/eval_report.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

namespace {

const char* const kUsage =
    "usage: gvins eval --truth FILE --est FILE [options]\n"
    "\n"
    "Evaluates an estimated trajectory against the truth. Both are TUM files (t x y z qx qy qz qw; t in GPS\n"
    "seconds of week, R_w_b quaternion; truth.txt / trajectory.txt of a dataset or run folder).\n"
    "\n"
    "options:\n"
    "  --truth FILE          ground-truth TUM trajectory (required)\n"
    "  --est FILE            estimated TUM trajectory (required)\n"
    "  --align MODE          alignment for the absolute errors: none (default; GNSS-fused output is in the\n"
    "                        truth frame), se3 (Umeyama), sim3 (Umeyama with scale), posyaw (4-DoF: yaw +\n"
    "                        translation), origin (first pose)\n"
    "  --max-dt S            association tolerance in seconds (default 0.01)\n"
    "  --association MODE    nearest (default; evo: every stamp of the shorter trajectory, |dt| <= max-dt)\n"
    "                        or unique (rpg: greedy one-to-one, |dt| < max-dt)\n"
    "  --distances LIST      comma-separated sub-trajectory lengths in m for RTE/RRE (default 50,100,150,200)\n"
    "  --outages FILE        outage intervals, one 'start_sow duration_s' per line, for the drift report\n"
    "  --outage START:LEN    one outage interval (SOW s : s); may be repeated\n"
    "  --week N              GPS week of the first record of every file (default 0)\n"
    "  --json                machine-readable JSON instead of the table\n"
    "  --help                this text\n"
    "\n"
    "ATE (m) / ARE (deg) after alignment; roll/pitch/yaw errors from R_truth^-1 R_est; horizontal and\n"
    "vertical position errors without alignment; RTE (% of d) / RRE (deg) as rpg_trajectory_evaluation\n"
    "(pairs along the truth path, every start, |D_j - D_i - d| < 0.2 d; only the sim3 scale enters).\n"
    "exit codes: 0 ok, 2 bad input or usage\n";

double parseNumber(const std::string& text, const std::string& field) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v) || errno == ERANGE) {
    throw InputError(field + ": not a valid number: '" + text + "'");
  }
  return v;
}

std::vector<double> parseList(const std::string& text, const std::string& field) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) values.push_back(parseNumber(item, field));
  if (values.empty()) throw InputError(field + ": empty list");
  for (double v : values) {
    if (!(v > 0.0)) throw InputError(field + ": values must be positive");
  }
  return values;
}

OutageInterval makeOutage(double start_sow, double duration_s, int gps_week, const std::string& where) {
  if (!(duration_s > 0.0)) throw InputError(where + "duration must be positive");
  return {fromWeekSow(gps_week, start_sow), secondsToNs(duration_s)};
}

struct EvalArgs {
  std::string truth;
  std::string est;
  std::string outage_file;
  std::vector<std::pair<double, double>> outage_args;  // (start SOW, duration s)
  int week = 0;
  bool json = false;
  bool help = false;
  EvalOptions options;
};

EvalArgs parseArgs(const Args& args) {
  EvalArgs a;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& opt = args[k];
    if (opt == "--help" || opt == "-h") {
      a.help = true;
      return a;
    }
    if (opt == "--json") {
      a.json = true;
      continue;
    }
    if (k + 1 >= args.size()) throw InputError(opt + ": " + (opt.rfind("--", 0) == 0 ? "missing value" : "unknown option"));
    const std::string& value = args[++k];
    if (opt == "--truth") {
      a.truth = value;
    } else if (opt == "--est") {
      a.est = value;
    } else if (opt == "--align") {
      a.options.alignment = parseAlignmentMode(value);
    } else if (opt == "--max-dt") {
      const double s = parseNumber(value, opt);
      if (s < 0.0) throw InputError(opt + ": must be non-negative");
      a.options.association.max_dt = secondsToNs(s);
    } else if (opt == "--association") {
      if (value == "nearest") {
        a.options.association.mode = AssociationMode::kNearest;
      } else if (value == "unique") {
        a.options.association.mode = AssociationMode::kGreedyUnique;
      } else {
        throw InputError(opt + ": unknown mode '" + value + "' (nearest, unique)");
      }
    } else if (opt == "--distances") {
      a.options.relative.distances_m = parseList(value, opt);
    } else if (opt == "--outages") {
      a.outage_file = value;
    } else if (opt == "--outage") {
      const std::size_t colon = value.find(':');
      if (colon == std::string::npos) throw InputError(opt + ": expected START:LEN, got '" + value + "'");
      a.outage_args.emplace_back(parseNumber(value.substr(0, colon), opt),
                                 parseNumber(value.substr(colon + 1), opt));
    } else if (opt == "--week") {
      const double w = parseNumber(value, opt);
      if (w < 0.0 || w != std::floor(w)) throw InputError(opt + ": must be a non-negative integer");
      a.week = static_cast<int>(w);
    } else {
      throw InputError(opt + ": unknown option (see gvins eval --help)");
    }
  }
  if (a.truth.empty()) throw InputError("--truth: required");
  if (a.est.empty()) throw InputError("--est: required");
  return a;
}

}  // namespace

std::vector<OutageInterval> readOutageFile(const std::string& path, int gps_week) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open outage file");
  std::vector<OutageInterval> outages;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    std::vector<std::string> fields;
    std::string f;
    while (ss >> f) fields.push_back(f);
    if (fields.empty()) continue;
    if (fields.size() != 2) {
      throw InputError(path, n, "", "expected 2 fields (start_sow duration_s), found " + std::to_string(fields.size()));
    }
    double v[2];
    const char* names[2] = {"start_sow", "duration_s"};
    for (int k = 0; k < 2; ++k) {
      try {
        v[k] = parseNumber(fields[k], names[k]);
      } catch (const InputError&) {
        throw InputError(path, n, names[k], "not a valid number: '" + fields[k] + "'");
      }
    }
    if (!(v[1] > 0.0)) throw InputError(path, n, "duration_s", "must be positive");
    outages.push_back(makeOutage(v[0], v[1], gps_week, ""));
  }
  return outages;
}

int runEvalCommand(const Args& args) {
  try {
    EvalArgs a = parseArgs(args);
    if (a.help) {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    const std::vector<StampedPose> truth = readTumTrajectory(a.truth, a.week);
    const std::vector<StampedPose> est = readTumTrajectory(a.est, a.week);
    if (truth.empty()) throw InputError(a.truth, 0, "", "no poses");
    if (est.empty()) throw InputError(a.est, 0, "", "no poses");
    if (!a.outage_file.empty()) a.options.outages = readOutageFile(a.outage_file, a.week);
    for (const auto& [start, len] : a.outage_args) {
      a.options.outages.push_back(makeOutage(start, len, a.week, "--outage: "));
    }
    const EvalResult result = evaluateTrajectories(truth, est, a.options);
    const std::string text = a.json ? formatEvalJson(result) : formatEvalTable(result);
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins eval: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace gvins::tools
