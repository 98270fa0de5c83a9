#include "gvins/tools/subcommands.h"

namespace gvins::tools {

int runSimulate(const Args& args);  // simulate_command.cpp

// Each subcommand lives in its own file (eval_command.cpp, ...); this table lists them for `gvins --help`.
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> kTable = {
      {"simulate", "write a simulated dataset folder from a scenario file", &runSimulate},
  };
  return kTable;
}

}  // namespace gvins::tools
