#include "gvins/tools/subcommands.h"

#include "gvins/tools/eval_command.h"

namespace gvins::tools {

// Each subcommand lives in its own file (eval_command.cpp, ...); this table lists them for `gvins --help`.
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> kTable = {
      {"eval", "ATE/ARE, RTE %/RRE over travelled distance, outage drift of a TUM trajectory", runEvalCommand},
  };
  return kTable;
}

}  // namespace gvins::tools
