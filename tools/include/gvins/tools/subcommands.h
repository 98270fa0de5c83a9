#pragma once
/// The subcommands of the `gvins` program. Each takes its arguments (without the program and subcommand
/// names) and returns the exit code: 0 ok, 1 accuracy bound missed, 2 bad input or usage (DESIGN §6).
/// They throw nothing: errors are printed to stderr with the file, line and key at fault.

#include <string>
#include <vector>

namespace gvins::tools {

using Args = std::vector<std::string>;

inline constexpr int kExitOk = 0;
inline constexpr int kExitAccuracy = 1;
inline constexpr int kExitUsage = 2;

/// One registered subcommand.
struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

/// All subcommands, in the order `gvins --help` lists them.
const std::vector<Subcommand>& subcommands();

/// Dispatches `gvins <subcommand> args...`; handles --help and unknown subcommands.
int runGvins(const Args& argv_without_program);

}  // namespace gvins::tools
