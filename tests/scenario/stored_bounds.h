#pragma once
// The scenario tests' bounds: the stored Monte Carlo distribution of the scenario (scenarios/bounds/NAME.MODE.yaml,
// tools/scenario_bounds.h), never constants in the test. A test asserts every stored bound on its run's metrics
// (tools::scenarioMetrics, the names of summary.json), and that the distribution was measured on the scenario file
// as it is now (its content hash), so an edited scenario cannot keep the bounds of its old version.
#include <gtest/gtest.h>

#include <string>

#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/scenario_bounds.h"

namespace gvins::testing_bounds {

inline std::string scenarioPath(const std::string& file) {
  return std::string(GVINS_SOURCE_DIR) + "/scenarios/" + file;
}

/// The stored bounds of scenarios/`file` in `mode` (fails the test when absent or stale).
inline tools::StoredBounds storedBounds(const std::string& file, const std::string& mode) {
  const std::string scenario = scenarioPath(file);
  const tools::StoredBounds b = tools::loadBounds(tools::boundsPath(scenario, mode));
  EXPECT_EQ(b.scenario_hash, tools::montecarlo::fileContentHash(scenario))
      << file << " changed since " << b.source << " was derived: run tools/regenerate_bounds.sh";
  EXPECT_EQ(b.mode, mode);
  return b;
}

/// Every stored bound of scenarios/`file` in `mode` holds for the run `f`.
inline void expectWithinStoredBounds(const tools::GinsSeedFigures& f, const std::string& file,
                                     const std::string& mode) {
  const tools::StoredBounds b = storedBounds(file, mode);
  for (const tools::ReportCheck& c : tools::checkStoredBounds(b, tools::scenarioMetrics(f))) {
    EXPECT_LE(c.measured, c.bound) << file << " (" << mode << "): " << c.name << " above its stored bound ("
                                   << b.rule.text() << " over seeds " << b.seeds.front() << ".." << b.seeds.back()
                                   << ", " << b.source << ")";
  }
}

}  // namespace gvins::testing_bounds
