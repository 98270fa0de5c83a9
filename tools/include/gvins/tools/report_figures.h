#pragma once
/// Drawing a report's figures and its self-contained report.html from the data writeReportData wrote: runs
/// tools/report/draw_report.py (matplotlib from Debian) with Debian's python3. Missing python3 or matplotlib is
/// reported, never an error of the command: the data and report.md stay.

#include <optional>
#include <string>
#include <vector>

namespace gvins::tools {

/// The script that draws a report folder (in the folder findReportTools returns).
inline constexpr const char* kReportScript = "draw_report.py";

/// The folder holding the report scripts, first of: $GVINS_REPORT_TOOLS; `<dir of exe>/../share/gvins/report` (an
/// installed layout: bin/gvins beside share/gvins/report); the source tree's tools/report (known at build time, for
/// a build tree). Each must hold kReportScript. Absent when none does.
std::optional<std::string> findReportTools(const std::string& exe_path);

/// The Python interpreter: $GVINS_PYTHON; else /usr/bin/python3 (Debian's, the one that sees python3-matplotlib,
/// even where another python3 comes first on PATH); else "python3" from PATH.
std::string reportPython();

/// What became of the figures.
struct FiguresOutcome {
  bool ok = false;
  std::string message;  ///< one line: where report.html is, or why the figures are missing
};

/// Runs `python3 <report tools>/<script> <args...>` (findReportTools, reportPython) with its stdout and stderr to
/// `log`, for at most `timeout_s` (then it is killed). ok when it exits 0; otherwise the message says why in one line
/// (interpreter missing, script missing, or the last line the script printed). For any report script: a study's
/// plots as well as a run's.
FiguresOutcome runReportScript(const std::string& script, const std::vector<std::string>& args, const std::string& log,
                               double timeout_s = 300.0);

/// Runs the report script on `dir` (which holds report.json, the CSVs and report.md), its output going to
/// dir/figures.log; at most `timeout_s`, then the script is killed. Never throws for a missing interpreter, library
/// or script: the outcome says what was missing.
FiguresOutcome drawReportFigures(const std::string& dir, double timeout_s = 300.0);

}  // namespace gvins::tools
