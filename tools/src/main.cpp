// The `gvins` program: a thin dispatcher over the subcommands in gvins_tools.
#include <malloc.h>

#include <string>
#include <vector>

#include "gvins/tools/subcommands.h"

int main(int argc, char** argv) {
  // glibc serves blocks above its mmap threshold (128 KiB at start) with mmap and gives them back at free: every
  // optimization's dense window matrices (~1 MB) then cost fresh zeroed pages, 3x the run time of `gvins run` when
  // nothing large was freed earlier to raise the dynamic threshold (doc/memory.md: 622k page faults, 31 s instead
  // of 11 s on 1650 s of data). Fixed thresholds keep such blocks in the heap; memory still does not grow.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  std::vector<std::string> args(argv + 1, argv + argc);
  return gvins::tools::runGvins(args);
}
