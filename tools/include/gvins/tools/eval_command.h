#pragma once
/// `gvins eval`: evaluates an estimated TUM trajectory against the truth (DESIGN §6).

#include <string>
#include <vector>

#include "gvins/tools/absolute_errors.h"
#include "gvins/tools/subcommands.h"

namespace gvins::tools {

/// Runs `gvins eval args...` (args without program and subcommand name). Prints the table (or JSON with
/// --json) to stdout; returns kExitOk, or kExitUsage with "gvins eval: file:line: field: message" on stderr.
int runEvalCommand(const Args& args);

/// Reads outage intervals: one `start_sow duration_s` pair per line, `#` comments. Throws InputError
/// naming file:line:field.
std::vector<OutageInterval> readOutageFile(const std::string& path, int gps_week = 0);

}  // namespace gvins::tools
