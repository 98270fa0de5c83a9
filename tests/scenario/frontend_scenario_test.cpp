// CI scenario tests (label "scenario") of the INS-aided visual front-end on rendered scenarios (issue 6): each
// simulates the scenario, runs the GNSS/INS estimator in-process on its IMU + GNSS, renders the frames and feeds
// them to the front-end with the INS pose prior (tools/frontend_scenario.h). The figures behind the bounds come from
// gvins_frontend_figures (doc/frontend_figures.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "gvins/common/error.h"
#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/frontend_scenario.h"

namespace gvins {
namespace {

sim::Scenario scenario(const std::string& name) {
  return sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name, GVINS_SOURCE_DIR);
}

bool haveGl(std::string* why) {
  try {
    const std::unique_ptr<sim::render::GlContext> context = sim::render::createGlContext({});
    return true;
  } catch (const InputError& e) {
    *why = e.what();
    return false;
  }
}

const tools::FrontendVariantFigures& variant(const tools::FrontendScenarioFigures& f, const std::string& name) {
  for (const tools::FrontendVariantFigures& v : f.variants)
    if (v.name == name) return v;
  throw InputError("no variant " + name);
}

// Paper Fig. 11: over speed bumps the INS-aided tracker keeps > 40 landmarks in every keyframe.
TEST(FrontendScenario, BumpsAidedKeepsLandmarksUnaidedReported) {
  std::string why;
  if (!haveGl(&why)) GTEST_SKIP() << "no GL context: " << why;
  const tools::FrontendScenarioFigures f = tools::runFrontendScenario(scenario("bumps_camera.yaml"), {});
  const tools::FrontendVariantFigures& aided = variant(f, "aided");
  const tools::FrontendVariantFigures& unaided = variant(f, "unaided");
  std::printf("[bumps_camera] frames %d, INS prior RMS %.3f m %.3f deg | aided: %d KF, landmarks min %d mean %.1f, "
              "resets %d | unaided: %d KF, landmarks min %d mean %.1f, resets %d\n",
              f.frames, f.prior_position_rms_m, f.prior_attitude_rms_deg, aided.landmark_keyframes,
              aided.landmarks_min, aided.landmarks_mean, aided.resets, unaided.landmark_keyframes,
              unaided.landmarks_min, unaided.landmarks_mean, unaided.resets);
  EXPECT_GT(f.frames, 400);
  EXPECT_GT(aided.landmark_keyframes, 30);
  EXPECT_GT(aided.landmarks_min, 40);
  EXPECT_EQ(aided.resets, 0);
}

}  // namespace
}  // namespace gvins
