#include "gvins/tools/subcommands.h"

namespace gvins::tools {

// Each subcommand lives in its own file (eval_command.cpp, ...); this table lists them for `gvins --help`.
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> kTable = {};
  return kTable;
}

}  // namespace gvins::tools
