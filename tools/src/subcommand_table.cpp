#include "gvins/tools/subcommands.h"

#include "gvins/tools/eval_command.h"

namespace gvins::tools {

int runSimulate(const Args& args);  // simulate_command.cpp
int runRunCommand(const Args& args);  // run_command.cpp
int runScenarioCommand(const Args& args);  // scenario_command.cpp
int runMontecarloCommand(const Args& args);  // montecarlo_command.cpp

// Each subcommand lives in its own file (eval_command.cpp, ...); this table lists them for `gvins --help`.
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> kTable = {
      {"simulate", "write a simulated dataset folder from a scenario file", &runSimulate},
      {"run", "run the estimator on a dataset folder (--mode gins: GNSS/INS)", &runRunCommand},
      {"scenario", "simulate, run and evaluate a scenario in-process; exit 1 if an accuracy bound is missed",
       &runScenarioCommand},
      {"montecarlo", "a resumable study over sensor seeds in worker processes: statistics, ANEES, report",
       &runMontecarloCommand},
      {"eval", "ATE/ARE, RTE %/RRE over travelled distance, outage drift of a TUM trajectory", runEvalCommand},
  };
  return kTable;
}

}  // namespace gvins::tools
