#pragma once
/// The visual front-end on a simulated scenario with a camera, in-process (doc/frontend_figures.md): simulate, run the
/// GNSS/INS estimator on the simulated IMU + GNSS, render the frames (sim::CameraMeasurementStream), and feed
/// every frame to one or more front-end variants whose pose prior is the INS at image time + td (InsPoseBuffer)
/// or, as a labelled comparison, the truth. Measures per frame what the figures need: features, landmarks,
/// resets, time, and which features were born on moving objects (renderer's instance mask) and whether they
/// were triangulated. Shared by the scenario tests and tests/bench/frontend_figures.cpp.

#include <string>
#include <vector>

#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/simulator/scenario.h"

namespace gvins::tools {

/// One front-end run over the scenario's frames.
struct FrontendVariant {
  std::string name;            ///< label (file and column names), e.g. "aided", "unaided", "truth"
  FrontendConfig config;       ///< e.g. tracker.use_ins_prediction = false for the ablation
  bool truth_poses = false;    ///< pose prior = the truth instead of the INS (a comparison line only)
};

/// What one frame did in one variant.
struct FrontendFrameRecord {
  double time_s = 0.0;       ///< camera stamp, s since the scenario start
  double north_m = 0.0;      ///< truth x of the IMU in w (= scene x) at the exposure (m), to cut a route in segments
  bool has_pose = false;     ///< the pose prior answered
  bool keyframe = false;     ///< a keyframe (not an observation frame)
  bool reset = false;        ///< tracking restarted (all tracks were lost)
  bool black = false;        ///< a scheduled black frame
  int features = 0;          ///< current features after this frame
  int tracked = 0;           ///< tracks that survived from the previous frame
  int lost = 0;              ///< tracks that died at this frame
  int rejected_backward = 0; ///< of which by the backward check
  int rejected_ransac = 0;   ///< of which by RANSAC
  int new_features = 0;      ///< corners detected at this frame
  int landmarks = 0;         ///< current features with a landmark
  int on_moving = 0;         ///< current features whose pixel lies on a moving object (mask)
  double ms = 0.0;           ///< front-end CPU time (ms)
  /// INS pose prior against the truth at the exposure (-1: no INS pose): position (m), attitude (deg).
  double prior_position_error_m = -1.0;
  double prior_attitude_error_deg = -1.0;
};

/// One variant's results.
struct FrontendVariantFigures {
  std::string name;
  std::vector<FrontendFrameRecord> frames;
  int keyframes = 0;
  int resets = 0;
  /// Landmarks in the latest keyframe (paper Fig. 11) over the posed keyframes after the warm-up.
  int landmark_keyframes = 0;
  int landmarks_min = 0;
  double landmarks_mean = 0.0;
  /// Features born on a moving object (mask at the detection pixel), of which seen in >= 2 keyframes (the
  /// triangulation candidates) and triangulated; the same for static-born features.
  int moving_born = 0;
  int moving_candidates = 0;
  int moving_triangulated = 0;
  int static_born = 0;
  int static_candidates = 0;
  int static_triangulated = 0;
  /// With FrontendScenarioOptions::truth_depth: triangulated depth / true depth (renderer's depth at the feature's
  /// pixel) in the keyframe that triangulated it, for landmarks born on moving objects and on static ones.
  std::vector<double> moving_depth_ratio;
  std::vector<double> static_depth_ratio;
  double ms_mean = 0.0;
  double ms_median = 0.0;
  double ms_max = 0.0;
};

struct FrontendScenarioOptions {
  std::vector<FrontendVariant> variants;  ///< empty: "aided" and "unaided" on the INS
  int warmup_keyframes = 3;    ///< posed keyframes left out of the landmark statistics at the start
  std::string output_dir;      ///< non-empty: writes <output_dir>/<variant>/tracking.txt per variant
  double max_time_s = -1.0;    ///< stop after this scenario time (s); < 0: the whole run
  /// Frames are rendered from this scenario time on (s); < 0: from 1 s before the end of the route's static start
  /// (the INS starts when the vehicle moves: static frames would only wait for it).
  double frames_from_s = -1.0;
  bool truth_depth = false;    ///< render depth too and fill the depth ratios (slower)
};

struct FrontendScenarioFigures {
  std::vector<FrontendVariantFigures> variants;
  int frames = 0;                  ///< delivered frames
  double render_ms_mean = 0.0;     ///< wall time per rendered frame (ms)
  double ins_first_pose_s = -1.0;  ///< scenario time of the first frame with an INS pose (-1: none)
  /// The INS pose prior against the truth at the posed frames (image time + td): position error RMS (m) and
  /// attitude error RMS (deg).
  double prior_position_rms_m = 0.0;
  double prior_attitude_rms_deg = 0.0;
};

/// Default variants: INS-aided and unaided (no predicted initial flow), both with the INS pose prior.
std::vector<FrontendVariant> defaultFrontendVariants();

/// Runs the scenario (it must have a camera and a scene). Throws InputError for a bad scenario or no GL context.
FrontendScenarioFigures runFrontendScenario(const sim::Scenario& sc, const FrontendScenarioOptions& options);

}  // namespace gvins::tools
