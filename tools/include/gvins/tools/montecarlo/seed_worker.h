#pragma once
/// One seed of a Monte Carlo study, in-process: the entry point every engine calls (the local engine as a child
/// process per seed, a batch system as one task per seed), `gvins montecarlo --worker DIR --seed S`.

#include <cstdint>
#include <string>

#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/study.h"

namespace gvins::tools::montecarlo {

/// Simulates the study's scenario with sensor seed `seed` (the world keeps seeds.scenario), applies the
/// ablation, configures the estimator as `gvins scenario --config --mode` does with covariances on (for the
/// NEES), runs and scores it (runGinsScenario), and classifies the outcome: no_estimate, diverged (a non-finite
/// state, or a position error above divergence_bound_m), else ok. Throws InputError for bad input.
/// Camera frames come from the render cache `render_cache` ("" = off): the frames do not depend on the sensor seed,
/// so a study renders each of them once.
SeedResult runSeed(const StudySettings& study, uint64_t seed, const std::string& render_cache = "");

/// Name of the environment variable of the test hook: "abort:S" makes the worker of seed S abort, "hang:S"
/// makes it sleep forever (tests of crash and timeout handling). Not for users.
inline constexpr const char* kFaultEnv = "GVINS_MONTECARLO_TEST_FAULT";

/// The worker: reads dir/study.json, checks that the scenario and configuration files still have the hashes
/// recorded there, runs the seed and writes dir/seeds/seed_S.json (atomically). Its output (the run summary,
/// errors) goes to stdout/stderr, which the engine points at dir/seeds/seed_S.log. Returns 0 when the result
/// (any status) was written; 2 when the input was refused (a result with status error is written if the study
/// file could be read, so the refusal is recorded). Never throws.
int runWorker(const std::string& dir, uint64_t seed);

}  // namespace gvins::tools::montecarlo
