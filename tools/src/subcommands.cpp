#include "gvins/tools/subcommands.h"

#include <cstdio>

namespace gvins::tools {

namespace {
void printUsage(FILE* out) {
  std::fprintf(out,
               "gvins: INS-centric GNSS-visual-inertial navigation and its simulation harness\n\n"
               "usage: gvins <command> [options]   (gvins <command> --help for its options)\n\ncommands:\n");
  for (const Subcommand& s : subcommands()) std::fprintf(out, "  %-11s %s\n", s.name, s.summary);
  std::fprintf(out, "\nexit codes: 0 ok, 1 accuracy bound missed, 2 bad input or usage\n");
}
}  // namespace

int runGvins(const Args& args) {
  if (args.empty()) {
    printUsage(stderr);
    return kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(stdout);
    return kExitOk;
  }
  for (const Subcommand& s : subcommands()) {
    if (args[0] == s.name) return s.run(Args(args.begin() + 1, args.end()));
  }
  std::fprintf(stderr, "gvins: unknown command '%s'\n\n", args[0].c_str());
  printUsage(stderr);
  return kExitUsage;
}

}  // namespace gvins::tools
