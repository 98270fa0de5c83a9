// `gvins simulate SCENARIO [--seed N] --out DIR`: runs the simulator and writes the dataset folder (DESIGN §4, §6).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "gvins/common/error.h"
#include "gvins/simulator/dataset_writer.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/render_cache_option.h"
#include "gvins/tools/subcommands.h"

namespace gvins::tools {

namespace {
void printHelp(FILE* out) {
  std::fprintf(out,
               "usage: gvins simulate SCENARIO [--seed N] [--render-cache DIR] --out DIR\n\n"
               "Simulates the scenario (truth, IMU, GNSS, odometer) and writes the dataset folder DIR:\n"
               "imu.txt, gnss.pos, odometer.txt, sensors.yaml, truth.nav, truth.txt, truth_imu_err.txt,\n"
               "gnss_truth.txt, manifest.yaml; with a camera in the scenario also cam0.txt and the rendered\n"
               "frames cam0/*.png.\n\n"
               "  --seed N   sensor seed, an integer in [0, 2^64 - 1]: replaces the scenario's seeds.sensors\n"
               "             (default seeds.scenario); the world (route, terrain, vibration) keeps\n"
               "             seeds.scenario, so every sensor seed sees the same truth\n"
               "  --out DIR  output folder (created)\n"
               "  --render-cache DIR  read rendered frames from DIR, store new ones there (default:\n"
               "             $GVINS_RENDER_CACHE, else off; doc/camera_pipeline.md)\n"
               "  --quiet    no progress bar\n");
}

// A one-line progress bar on a terminal only (stderr), so logs and pipes stay clean.
void progressBar(double fraction, const char* phase) {
  static int last = -1;
  const int pct = static_cast<int>(fraction * 100.0);
  if (pct == last) return;
  last = pct;
  const int width = 40;
  const int filled = pct * width / 100;
  std::fprintf(stderr, "\r[%.*s%*s] %3d%% %-8s", filled, "########################################", width - filled, "",
               pct, phase);
  if (pct >= 100) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}
}  // namespace

int runSimulate(const Args& args) {
  std::string scenario_path, out_dir;
  std::optional<uint64_t> seed;
  std::optional<std::string> render_cache;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      printHelp(stdout);
      return kExitOk;
    } else if (a == "--seed" && i + 1 < args.size()) {
      const std::string& v = args[++i];
      seed = sim::parseSeed(v);
      if (!seed) {
        std::fprintf(stderr, "gvins simulate: --seed: expected an integer in [0, 18446744073709551615], got '%s'\n",
                     v.c_str());
        return kExitUsage;
      }
    } else if (a == "--out" && i + 1 < args.size()) {
      out_dir = args[++i];
    } else if (a == "--render-cache" && i + 1 < args.size()) {
      render_cache = args[++i];
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] != '-' && scenario_path.empty()) {
      scenario_path = a;
    } else {
      std::fprintf(stderr, "gvins simulate: unexpected argument '%s'\n\n", a.c_str());
      printHelp(stderr);
      return kExitUsage;
    }
  }
  if (scenario_path.empty() || out_dir.empty()) {
    printHelp(stderr);
    return kExitUsage;
  }
  try {
    sim::Scenario sc = sim::loadScenario(scenario_path);
    if (seed) sc.seed = *seed;
    sc.render_cache = renderCacheFolder(render_cache);
    const bool bar = !quiet && isatty(fileno(stderr));
    // The records and frames go to their files as they are made and memory does not grow with the data
    // (doc/memory.md); the files are the same bytes as a whole simulation's (writeDataset).
    constexpr double p_sim = 0.1;  // the setup (the truth's first walk); the writing makes the data
    sim::ProgressCallback cb;
    if (bar) cb = [](double f, const char* phase) { progressBar(p_sim * f, phase); };
    sim::Simulator simulator(std::move(sc), cb, sim::SimulatorStorage::kStreamed);
    sim::ProgressCallback wcb;
    if (bar) wcb = [](double f, const char* phase) { progressBar(p_sim + (1.0 - p_sim) * f, phase); };
    const sim::DatasetWriter::Counts n = sim::writeStreamedDataset(simulator, out_dir, wcb);
    std::fprintf(stdout, "simulated %s: %.1f s, %.1f m, %zu IMU, %zu GNSS fixes -> %s\n",
                 simulator.scenario().name.c_str(), simulator.truth().duration(), simulator.truth().totalDistance(),
                 n.imu_records, n.gnss_fixes, out_dir.c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins simulate: %s\n", e.what());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace gvins::tools
