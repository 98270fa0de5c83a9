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
#include "gvins/tools/report_data.h"
#include "gvins/tools/report_figures.h"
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
    "  --outage START:LEN    outage interval(s) (SOW s : s), comma-separated list; may be repeated\n"
    "  --week N              GPS week of the first record of every file (default 0)\n"
    "  --evo-rpe             also report evo's default RPE (consecutive pairs along the estimate path,\n"
    "                        what evo < 1.22 gives without --all_pairs --pairs_from_reference)\n"
    "  --json                machine-readable JSON instead of the table\n"
    "  --report DIR          also write a report into DIR: report.html (self-contained, with the figures: top\n"
    "                        view, position and attitude errors, outages marked), report.md, report.json, CSVs\n"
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

/// Largest --max-dt (s): one day.
constexpr double kMaxAssociationDtS = 86400.0;
/// Largest position magnitude accepted (m): ten times the Earth's radius; beyond it squares of errors lose
/// their precision, and no trajectory of a ground vehicle in any frame is that far out.
constexpr double kMaxPositionM = 6.4e7;

/// Trajectories the metrics can be computed on: at least two poses and positions of a sane magnitude
/// (the reader has already checked order, finiteness and quaternions).
void checkTrajectory(const std::vector<StampedPose>& poses, const std::string& path) {
  if (poses.empty()) throw InputError(path, 0, "", "no poses");
  if (poses.size() < 2) throw InputError(path, 0, "", "only one pose: a trajectory needs at least two");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!(poses[i].p.cwiseAbs().maxCoeff() <= kMaxPositionM)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "pose %zu (SOW %.6f): |position| above %.3g m", i + 1,
                    toWeekSow(poses[i].t).sow, kMaxPositionM);
      throw InputError(path, 0, "x y z", buf);
    }
  }
}

/// Every number the report prints must be finite: a NaN or Inf is a failure to evaluate, never a result.
void checkFinite(const EvalResult& r) {
  auto stats = [](const ErrorStatistics& s, const std::string& name) {
    for (double v : {s.rmse, s.mean, s.median, s.std, s.min, s.max, s.sse})
      if (!std::isfinite(v)) throw InputError("evaluation: " + name + " is not finite (degenerate trajectories?)");
  };
  stats(r.ate_m, "ATE");
  stats(r.are_deg, "ARE");
  stats(r.attitude.roll, "roll error");
  stats(r.attitude.pitch, "pitch error");
  stats(r.attitude.yaw, "yaw error");
  stats(r.position_unaligned.horizontal, "horizontal error");
  stats(r.position_unaligned.vertical, "vertical error");
  for (const RelativeErrorAtDistance& d : r.relative) {
    stats(d.rte_percent, "RTE");
    stats(d.rre_deg, "RRE");
  }
  for (const RelativeErrorAtDistance& d : r.relative_evo_consecutive) {
    stats(d.rte_percent, "evo RPE");
    stats(d.rre_deg, "evo RRE");
  }
  if (!std::isfinite(r.transform.scale) || !r.transform.t.allFinite() || !r.transform.R.allFinite())
    throw InputError("evaluation: the alignment is not finite (degenerate trajectories?)");
  for (const OutageDrift& d : r.outages.outages)
    if (!std::isfinite(d.max_horizontal_m) || !std::isfinite(d.final_horizontal_m))
      throw InputError("evaluation: outage drift is not finite");
}

struct EvalArgs {
  std::string truth;
  std::string est;
  std::string outage_file;
  std::vector<std::pair<double, double>> outage_args;  // (start SOW, duration s)
  int week = 0;
  bool json = false;
  std::string report_dir;  ///< --report DIR (empty: none)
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
    if (opt == "--evo-rpe") {
      a.options.evo_consecutive = true;
      continue;
    }
    if (k + 1 >= args.size())
      throw InputError(opt + ": " + (opt.rfind("--", 0) == 0 ? "missing value" : "unknown option"));
    const std::string& value = args[++k];
    if (opt == "--truth") {
      a.truth = value;
    } else if (opt == "--est") {
      a.est = value;
    } else if (opt == "--align") {
      a.options.alignment = parseAlignmentMode(value);
    } else if (opt == "--max-dt") {
      const double s = parseNumber(value, opt);
      // Nanoseconds in int64: the bound keeps t ± max-dt far from overflow (and is far above any useful value).
      if (!(s >= 0.0 && s <= kMaxAssociationDtS))
        throw InputError(opt + ": must be in [0, " + std::to_string(static_cast<int>(kMaxAssociationDtS)) +
                         "] s, got '" + value + "'");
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
      // START:LEN[,START:LEN...]
      std::stringstream ss(value);
      std::string item;
      while (std::getline(ss, item, ',')) {
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) throw InputError(opt + ": expected START:LEN, got '" + item + "'");
        a.outage_args.emplace_back(parseNumber(item.substr(0, colon), opt), parseNumber(item.substr(colon + 1), opt));
      }
    } else if (opt == "--report") {
      if (value.empty()) throw InputError(opt + ": empty folder name");
      a.report_dir = value;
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

/// The report of `gvins eval --report DIR` (the data, then the figures; a figure failure is one line, not an error).
void writeEvalReport(const EvalArgs& a, const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                     const EvalResult& result) {
  ReportInput in;
  in.title = "gvins eval " + a.est;
  in.facts = {{"estimate", a.est + " (" + std::to_string(est.size()) + " poses)"},
              {"truth", a.truth + " (" + std::to_string(truth.size()) + " poses)"},
              {"alignment", alignmentModeName(a.options.alignment)},
              {"outages", std::to_string(a.options.outages.size()) + " given (--outage, --outages)"}};
  in.truth = truth;
  in.est = est;
  in.options = a.options;
  in.result = result;
  writeReportData(a.report_dir, in);
  const FiguresOutcome fig = drawReportFigures(a.report_dir);
  if (!fig.ok) writeReportMarkdown(a.report_dir, in, "The figures were not drawn: " + fig.message + ".");
  // stdout may carry the JSON: the report line goes to stderr then.
  std::FILE* where = a.json ? stderr : stdout;
  std::fprintf(where, "%s\n",
               fig.ok ? fig.message.c_str() : ("report: " + a.report_dir + "/report.md (" + fig.message + ")").c_str());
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
    checkTrajectory(truth, a.truth);
    checkTrajectory(est, a.est);
    if (!a.outage_file.empty()) a.options.outages = readOutageFile(a.outage_file, a.week);
    for (const auto& [start, len] : a.outage_args) {
      a.options.outages.push_back(makeOutage(start, len, a.week, "--outage: "));
    }
    const EvalResult result = evaluateTrajectories(truth, est, a.options);
    checkFinite(result);
    const std::string text = a.json ? formatEvalJson(result) : formatEvalTable(result);
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
    if (!a.report_dir.empty()) writeEvalReport(a, truth, est, result);
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins eval: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace gvins::tools
