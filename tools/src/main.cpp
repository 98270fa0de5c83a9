// The `gvins` program: a thin dispatcher over the subcommands in gvins_tools.
#include <string>
#include <vector>

#include "gvins/tools/subcommands.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return gvins::tools::runGvins(args);
}
