// `gvins run`: runs the estimator on a dataset folder (DESIGN §6). Thin: parse, configure, run, write.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "gvins/common/error.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/subcommands.h"

namespace gvins::tools {

namespace {
const char* const kUsage =
    "usage: gvins run [--config FILE] --dataset DIR --out DIR [--mode gvins|vins|gins] [--sigma|--no-sigma]\n"
    "\n"
    "Runs the estimator on a dataset folder (imu.txt, gnss.pos, odometer.txt, cam0.txt + cam0/, sensors.yaml)\n"
    "and writes\n"
    "gvins.nav, trajectory.txt (TUM), imu_err.txt, gvins.std (with --sigma), statistics.txt and config.yaml into\n"
    "the output folder, each record as it is produced (memory stays flat on logs of hours: doc/memory.md).\n"
    "\n"
    "options:\n"
    "  --dataset DIR   dataset folder (required)\n"
    "  --out DIR       output folder (required; created)\n"
    "  --config FILE   YAML with the sections estimator (noise in datasheet units, window, chi2, gnss, odometer,\n"
    "                  init, origin, earth_rotation, output) and frontend; over the built-in defaults plus the\n"
    "                  dataset's sensors.yaml (which also says which sensors are used)\n"
    "  --mode MODE     gvins (GNSS + camera + IMU), vins (GNSS only for the first estimator.visual.vins_gnss_s\n"
    "                  after initialization, then camera + IMU; the odometer only when --config sets\n"
    "                  estimator.odometer.enabled) or gins (GNSS/INS, camera ignored). Default: gvins when the\n"
    "                  dataset has a camera, else gins\n"
    "  --sigma         compute the covariance of the newest node after each optimization and write gvins.std (one\n"
    "                  line per optimization: SOW, sigma N E D (m), vN vE vD (m/s), roll pitch yaw (deg), gyro\n"
    "                  bias (deg/h), accel bias (mGal)); the estimate is the same, optimizations take longer\n"
    "  --no-sigma      no covariances, no gvins.std (the default)\n"
    "  --help          this text\n"
    "Outputs are written whole or not at all (NAME.partial, renamed when complete); the previous run's\n"
    "outputs in DIR are removed when the run starts. The summary (stdout and the head of statistics.txt)\n"
    "names the inputs, the sensors used and the settings.\n"
    "exit codes: 0 ok, 2 bad input or usage, or no output (the estimator never initialized: the reason\n"
    "is printed)\n";
}  // namespace

int runRunCommand(const Args& args) {
  std::optional<std::string> config, dataset, out;
  std::optional<std::string> mode;
  bool sigma = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (a == "--sigma" || a == "--no-sigma") {
      sigma = a == "--sigma";
      continue;
    }
    std::optional<std::string>* target = a == "--config" ? &config : a == "--dataset" ? &dataset : a == "--out" ? &out : nullptr;
    if (target != nullptr || a == "--mode") {
      const std::optional<std::string> v = value();
      if (!v) {
        std::fprintf(stderr, "gvins run: %s needs a value\n%s", a.c_str(), kUsage);
        return kExitUsage;
      }
      if (target != nullptr) *target = v; else mode = *v;
      continue;
    }
    std::fprintf(stderr, "gvins run: unknown argument '%s'\n%s", a.c_str(), kUsage);
    return kExitUsage;
  }
  if (!dataset || !out) {
    std::fprintf(stderr, "gvins run: --dataset and --out are required\n%s", kUsage);
    return kExitUsage;
  }
  try {
    if (config && std::filesystem::is_directory(*config))
      throw InputError(*config, 0, "--config", "is a directory, not an estimator configuration file");
    // Clear the previous run's outputs first (once the dataset folder is known to exist, so that a mistyped path
    // leaves the folder alone): a run killed later leaves none of them looking current.
    if (!std::filesystem::is_directory(*dataset))
      throw InputError(*dataset, 0, "--dataset",
                       "not a folder (a dataset folder holds imu.txt, gnss.pos, sensors.yaml)");
    clearGinsOutputs(*out);
    // Every input file is validated whole here but streamed from disk during the run, and the records go to their
    // files as they come: nothing that grows with the log stays in memory (doc/memory.md).
    DatasetReaderOptions reader_options;
    reader_options.keep_samples = false;
    DatasetReader reader(*dataset, reader_options);
    RunConfig cfg = runConfigForDataset(reader, config);
    applyMode(&cfg, mode, reader.imageSummary().count > 0);
    cfg.estimator.compute_covariance = sigma;
    GinsOutputStream output(*out, cfg);
    GinsRunOptions run_options;
    run_options.keep_records = false;
    run_options.output = &output;
    GinsRunResult res = runGins(reader, cfg, run_options);
    res.inputs = describeDataset(reader, config);
    output.finish(res);
    std::printf("gvins run: %s; %.1f s of data in %.2f s; outputs in %s\n%s", toString(res.status).c_str(),
                res.data_seconds, res.wall_seconds, out->c_str(), formatRunSummary(res, cfg.estimator, "  ").c_str());
    std::fflush(stdout);
    if (!res.failure.empty()) {
      std::fprintf(stderr, "gvins run: no output: %s (statistics.txt and config.yaml written, no trajectory)\n",
                   res.failure.c_str());
      return kExitUsage;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "gvins run: %s\n", e.what());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace gvins::tools
