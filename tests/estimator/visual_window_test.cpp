// The visual sliding window (GinsWindow with a camera, paper §III.D–E) on a synthetic world with exact truth.
//
// World: 3.6 s of the exact-IMU motion of tests/estimator/exact_imu.h (~9.7 m/s, yawing at ~0.2 rad/s: a turn of
// ~40°, with roll and pitch motion; no Earth rotation, constant gravity), noise-free 200 Hz IMU increments. Nodes:
// the integer GNSS seconds (3, 4, 5, 6 s) with exact fixes, and keyframes every 0.3 s (60 samples; the first node
// and the one at 6 s are both). Preintegrations are built from the samples between nodes as GinsEstimator's
// createNode builds them. Camera: z forward = body x (R_b_c = rpy(90°, 0, 90°) turned by about a degree), a few cm
// off the IMU, f̄ = 400 px, 640 × 480 px. Landmarks 5–40 m in front of the camera at some pose of the run; the
// features of a keyframe are the exact bearings of the landmarks it sees (2–60 m, inside the image), with the
// true normalized-plane velocities (td = 0), optionally with pixel noise from a seeded std::mt19937. Each
// landmark is handed to the window with its first keyframe (its anchor), at a position the test chooses (truth,
// or 10 % off in depth as a front-end's triangulation would be).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include "exact_imu.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"
#include "gvins/estimator/gins_window.h"
#include "gvins/estimator/marginalization.h"
#include "gvins/estimator/pose_manifold.h"
#include "gvins/estimator/preintegration.h"
#include "gvins/estimator/reprojection_factor.h"

namespace gvins {
namespace {

constexpr double kFocalPx = 400.0;
constexpr double kHalfWidthPx = 320.0;
constexpr double kHalfHeightPx = 240.0;
constexpr int kKeyframeEvery = 60;  // samples (0.3 s at 200 Hz)
constexpr int kGnssEvery = 200;     // samples (1 s); the run starts at 3 s, so these are the integer seconds
constexpr int kLastNode = 720;      // 3.6 s
constexpr uint64_t kFrameIdBase = 1000;

Eigen::Isometry3d isometry(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = p;
  return T;
}

/// The truth: trajectory, IMU, camera, landmarks.
struct World {
  test::ExactRun run;
  PreintegrationParams pre_params;
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> landmarks;  // p_w (m); landmark id = index + 1
  std::vector<int> nodes;                  // sample index of each node, in time order

  static bool isKeyframe(int k) { return k % kKeyframeEvery == 0; }
  static bool hasGnss(int k) { return k % kGnssEvery == 0; }
  static uint64_t frameId(int k) { return kFrameIdBase + static_cast<uint64_t>(k); }
  std::vector<int> keyframes() const {
    std::vector<int> out;
    for (int k : nodes)
      if (isKeyframe(k)) out.push_back(k);
    return out;
  }
  const NavState& truth(int k) const { return run.states[static_cast<size_t>(k)]; }
  Eigen::Isometry3d T_w_c(int k) const { return isometry(truth(k).q_w_b, truth(k).p_w_b) * T_b_c; }
  /// The exact feature of p_w in the camera at sample k, when the camera sees it.
  std::optional<FeatureMeasurement> observe(int k, const Eigen::Vector3d& p_w) const {
    const Eigen::Vector3d p_c = T_w_c(k).inverse() * p_w;
    if (!(p_c.z() > 2.0 && p_c.z() < 60.0)) return std::nullopt;
    if (std::abs(kFocalPx * p_c.x() / p_c.z()) > kHalfWidthPx || std::abs(kFocalPx * p_c.y() / p_c.z()) > kHalfHeightPx)
      return std::nullopt;
    // Normalized-plane velocity by second-order differences over one IMU sample (5 ms): central, one-sided at the
    // first state of the run.
    auto normalized = [&](int j) {
      const Eigen::Vector3d q = T_w_c(j).inverse() * p_w;
      return Eigen::Vector2d(q.x() / q.z(), q.y() / q.z());
    };
    const double dt = run.samples[static_cast<size_t>(k)].dt;
    FeatureMeasurement f;
    f.bearing = p_c.normalized();
    f.velocity =
        k > 0 ? Eigen::Vector2d((normalized(k + 1) - normalized(k - 1)) / (2.0 * dt))
              : Eigen::Vector2d((-3.0 * normalized(k) + 4.0 * normalized(k + 1) - normalized(k + 2)) / (2.0 * dt));
    return f;
  }
  /// Keyframes (sample indices) that see landmark p_w.
  int keyframesSeeing(const Eigen::Vector3d& p_w) const {
    int n = 0;
    for (int k : keyframes()) n += observe(k, p_w).has_value();
    return n;
  }
};

/// `n_random` landmarks 5–40 m in front of the camera at a random pose of the first 2.7 s, each seen by at least
/// three keyframes (and, if `random_unseen_by_first`, not by the first); `n_at_start` more of them in front of the
/// first camera (seen by it and the next keyframe).
World makeWorld(unsigned seed, int n_random, int n_at_start = 0, bool random_unseen_by_first = false) {
  World w;
  test::MotionParams m;  // omega_ie_w = 0, constant gravity
  w.run = test::generateExactRun(m, 3.7);
  w.pre_params.noise = ImuNoiseModel::fromDatasheet(0.6, 0.15, 50.0, 200.0, 1.0);  // EuRoC-like MEMS
  w.pre_params.gravity_w = m.gravity_w;
  w.pre_params.earth_rate_w = Eigen::Vector3d::Zero();
  // Columns x_c = y_b (right), y_c = z_b (down), z_c = x_b (forward).
  const Eigen::Matrix3d R_nominal = rotationFromEuler(Eigen::Vector3d(90.0, 0.0, 90.0) * kDegToRad);
  w.T_b_c = isometry(Eigen::Quaterniond(R_nominal) * quatExp(Eigen::Vector3d(0.6, -1.1, 0.8) * kDegToRad),
                     Eigen::Vector3d(0.08, -0.03, 0.05));
  for (int k = 0; k <= kLastNode; ++k)
    if (World::isKeyframe(k) || World::hasGnss(k)) w.nodes.push_back(k);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pose_at(0, 540);
  std::uniform_real_distribution<double> x_over_z(-0.7, 0.7), y_over_z(-0.5, 0.5), depth(5.0, 40.0);
  auto place = [&](int k) {
    const Eigen::Vector3d ray(x_over_z(rng), y_over_z(rng), 1.0);
    return Eigen::Vector3d(w.T_w_c(k) * (depth(rng) * ray.normalized()));
  };
  while (static_cast<int>(w.landmarks.size()) < n_random) {
    const Eigen::Vector3d p = place(pose_at(rng));
    if (w.keyframesSeeing(p) >= 3 && !(random_unseen_by_first && w.observe(w.nodes.front(), p)))
      w.landmarks.push_back(p);
  }
  for (int added = 0; added < n_at_start;) {
    const Eigen::Vector3d p = place(0);
    if (w.observe(0, p) && w.observe(kKeyframeEvery, p)) {
      w.landmarks.push_back(p);
      ++added;
    }
  }
  return w;
}

/// What a window is fed: the features of each keyframe and the front-end's position of each landmark.
struct Scene {
  std::map<int, NodeFrame> frames;               // by keyframe sample index
  std::map<uint64_t, Eigen::Vector3d> init_p_w;  // landmark id → position handed to attachFrame (m)
};

/// Exact features of every keyframe; landmarks at their true positions.
Scene exactScene(const World& w) {
  Scene s;
  for (int k : w.keyframes()) {
    NodeFrame f;
    f.frame_id = World::frameId(k);
    for (size_t i = 0; i < w.landmarks.size(); ++i)
      if (const auto m = w.observe(k, w.landmarks[i])) f.features[i + 1] = *m;
    s.frames[k] = f;
  }
  for (size_t i = 0; i < w.landmarks.size(); ++i) s.init_p_w[i + 1] = w.landmarks[i];
  return s;
}

/// The bearing moved on the normalized plane by `offset_px` (px), as a pixel error of the front-end would.
Eigen::Vector3d offsetBearing(const Eigen::Vector3d& b, const Eigen::Vector2d& offset_px) {
  const Eigen::Vector2d m = b.head<2>() / b.z() + offset_px / kFocalPx;
  return Eigen::Vector3d(m.x(), m.y(), 1.0).normalized();
}

/// Isotropic Gaussian pixel noise (σ per image axis, px) on every feature.
void addPixelNoise(Scene* s, double sigma_px, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, sigma_px);
  for (auto& [k, f] : s->frames)
    for (auto& [id, m] : f.features) m.bearing = offsetBearing(m.bearing, Eigen::Vector2d(n(*rng), n(*rng)));
}

/// Sample index of the first keyframe whose features contain landmark `id` (its anchor), or -1.
int firstKeyframeOf(const Scene& s, uint64_t id) {
  for (const auto& [k, f] : s.frames)
    if (f.features.count(id) > 0) return k;
  return -1;
}

/// Reprojection factors the scene makes: every observation of a landmark after its anchor keyframe.
int observationPairs(const Scene& s) {
  int n = 0;
  for (const auto& [id, p] : s.init_p_w) {
    const int anchor = firstKeyframeOf(s, id);
    for (const auto& [k, f] : s.frames) n += k > anchor && anchor >= 0 && f.features.count(id) > 0;
  }
  return n;
}

/// Moves every landmark's initial position along the ray from its anchor camera: depth × (1 ± 10 %).
void perturbDepths(const World& w, Scene* s, std::mt19937* rng) {
  std::bernoulli_distribution sign(0.5);
  for (auto& [id, p] : s->init_p_w) {
    const int k = firstKeyframeOf(*s, id);
    if (k < 0) continue;
    const Eigen::Vector3d c = w.T_w_c(k).translation();
    p = c + (sign(*rng) ? 1.1 : 0.9) * (p - c);
  }
}

GinsConfig windowConfig(int window_keyframes) {
  GinsConfig cfg;
  cfg.imu_noise = ImuNoiseModel::fromDatasheet(0.6, 0.15, 50.0, 200.0, 1.0);
  cfg.visual.window_keyframes = window_keyframes;
  return cfg;
}

WindowCameraSetup cameraSetup(const World& w, const GinsConfig& cfg, double assumed_td_s = 0.0) {
  WindowCameraSetup cam;
  cam.config = cfg.visual;
  cam.T_b_c = w.T_b_c;
  cam.td_s = assumed_td_s;
  cam.focal_px = kFocalPx;
  return cam;
}

NodeGnss exactFix(const World& w, int k) {
  NodeGnss g;
  g.p_ant_w = w.truth(k).p_w_b;  // lever arm zero (GinsConfig default)
  g.std_w = Eigen::Vector3d(0.01, 0.01, 0.02);
  return g;
}

/// The window fed with the world's nodes and the scene's frames: start at the truth (the initial priors are
/// centred on it), then preintegrations from the samples; each keyframe brings the landmarks it is the first to see.
/// `assumed_td_s`: the td the window starts from (the truth is 0).
/// `after_node` (optional) runs after each node is appended and its frame attached, as a run optimizes per node.
std::unique_ptr<GinsWindow> buildWindow(const World& w, const Scene& s, const GinsConfig& cfg,
                                        double assumed_td_s = 0.0,
                                        const std::function<void(GinsWindow&)>& after_node = {}) {
  auto win = std::make_unique<GinsWindow>(cfg);
  win->enableCamera(cameraSetup(w, cfg, assumed_td_s));
  std::set<uint64_t> known;
  auto attach = [&](int k) {
    const auto it = s.frames.find(k);
    if (it == s.frames.end()) return;
    std::vector<std::pair<uint64_t, Eigen::Vector3d>> born;
    for (const auto& [id, m] : it->second.features)
      if (known.insert(id).second && s.init_p_w.count(id) > 0) born.emplace_back(id, s.init_p_w.at(id));
    win->attachFrame(it->second, born);
  };
  const int k0 = w.nodes.front();
  win->start(w.truth(k0).t, w.truth(k0), ImuBias{}, InitialPrior{},
             World::hasGnss(k0) ? std::optional<NodeGnss>(exactFix(w, k0)) : std::nullopt);
  attach(k0);
  for (size_t n = 1; n < w.nodes.size(); ++n) {
    const int a = w.nodes[n - 1], b = w.nodes[n];
    const ImuSample* previous = a > 0 ? &w.run.samples[static_cast<size_t>(a - 1)] : nullptr;
    auto pre = std::make_shared<Preintegration>(w.pre_params, win->newest().nav(), win->newest().bias(), 0.0, previous);
    for (int i = a; i < b; ++i) pre->integrate(w.run.samples[static_cast<size_t>(i)]);
    win->addNode(pre, World::hasGnss(b) ? std::optional<NodeGnss>(exactFix(w, b)) : std::nullopt);
    attach(b);
    if (after_node) after_node(*win);
  }
  return win;
}

/// Moves every node off the truth: position ±3 cm and velocity ±3 cm/s per axis, attitude 0.3° about a random axis.
void perturbNodes(GinsWindow* win, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < win->size(); ++i) {
    WindowNode& n = win->mutableNode(i);
    NavState s = n.nav();
    const Eigen::Vector3d axis = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)).normalized();
    s.p_w_b += 0.03 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    s.v_w_b += 0.03 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
    s.q_w_b = s.q_w_b * quatExp(0.3 * kDegToRad * axis);
    n.set(s, n.bias());
  }
}

/// Largest errors of the window's nodes and landmarks against the truth.
struct Errors {
  double position_m = 0.0;
  double attitude_deg = 0.0;
  double velocity_m_s = 0.0;
  double landmark_m = 0.0;
  bool finite = true;
};

Errors errorsOf(const World& w, const GinsWindow& win) {
  Errors e;
  for (size_t i = 0; i < win.size(); ++i) {
    const WindowNode& n = win.node(i);
    const auto it = std::find_if(w.nodes.begin(), w.nodes.end(), [&](int k) { return w.truth(k).t == n.t; });
    EXPECT_NE(it, w.nodes.end());
    if (it == w.nodes.end()) continue;
    const NavState s = n.nav(), t = w.truth(*it);
    for (double x : n.pose) e.finite = e.finite && std::isfinite(x);
    for (double x : n.sb) e.finite = e.finite && std::isfinite(x);
    e.position_m = std::max(e.position_m, (s.p_w_b - t.p_w_b).norm());
    e.velocity_m_s = std::max(e.velocity_m_s, (s.v_w_b - t.v_w_b).norm());
    e.attitude_deg = std::max(e.attitude_deg, rotationAngleBetween(s.q_w_b, t.q_w_b) * kRadToDeg);
  }
  for (const auto& [id, p] : win.landmarkPositions()) {
    e.finite = e.finite && p.allFinite();
    if (id >= 1 && id <= w.landmarks.size()) e.landmark_m = std::max(e.landmark_m, (p - w.landmarks[id - 1]).norm());
  }
  return e;
}

void printErrors(const char* what, const Errors& e) {
  std::printf("[ figures  ] %s: position %.3e m, attitude %.3e deg, velocity %.3e m/s, landmarks %.3e m\n", what,
              e.position_m, e.attitude_deg, e.velocity_m_s, e.landmark_m);
}

/// The parameter blocks of a window: per node, and the camera's, and each landmark's inverse depth.
struct WindowBlocks {
  std::vector<double*> pose, sb;
  double* ext = nullptr;
  double* td = nullptr;
  std::map<uint64_t, double*> rho;
};

WindowBlocks blocksOf(GinsWindow* win) {
  WindowBlocks b;
  for (size_t i = 0; i < win->size(); ++i) {
    b.pose.push_back(win->mutableNode(i).pose.data());
    b.sb.push_back(win->mutableNode(i).sb.data());
  }
  for (const WindowFactor& f : win->factors()) {
    if (f.kind != WindowFactor::Kind::kReprojection) continue;
    b.ext = f.blocks[2];
    b.td = f.blocks[4];
    b.rho[f.landmark] = f.blocks[3];
  }
  return b;
}

/// A Ceres problem over a list of window factors as optimize() builds it: 7-double blocks on the PoseManifold,
/// the Huber loss on the reprojections. The problem owns neither the cost functions (the list does) nor the
/// manifold; every block of the list is free.
class FactorProblem {
 public:
  FactorProblem(std::vector<WindowFactor> factors, double huber_delta)
      : factors_(std::move(factors)), problem_(options()) {
    for (const WindowFactor& f : factors_) {
      const std::vector<int32_t>& sizes = f.cost->parameter_block_sizes();
      for (size_t b = 0; b < f.blocks.size(); ++b) {
        if (problem_.HasParameterBlock(f.blocks[b])) continue;
        if (sizes[b] == kPoseAmbientSize) {
          problem_.AddParameterBlock(f.blocks[b], sizes[b], &manifold_);
        } else {
          problem_.AddParameterBlock(f.blocks[b], sizes[b]);
        }
      }
      ceres::LossFunction* loss =
          f.kind == WindowFactor::Kind::kReprojection ? new ceres::HuberLoss(huber_delta) : nullptr;
      problem_.AddResidualBlock(f.cost.get(), loss, f.blocks);
    }
  }
  /// Holds a block at its value (as the window holds the calibration until it estimates it).
  void setConstant(double* block) { problem_.SetParameterBlockConstant(block); }

  /// Joint covariance of `blocks` in their tangent spaces (sparse QR: fails on a rank-deficient problem).
  std::optional<Eigen::MatrixXd> covariance(const std::vector<const double*>& blocks) {
    ceres::Covariance::Options o;
    o.algorithm_type = ceres::SPARSE_QR;
    o.sparse_linear_algebra_library_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)
                                               ? ceres::SUITE_SPARSE
                                               : ceres::EIGEN_SPARSE;
    o.num_threads = 1;
    ceres::Covariance cov(o);
    if (!cov.Compute(blocks, &problem_)) return std::nullopt;
    int n = 0;
    for (const double* b : blocks) n += problem_.ParameterBlockTangentSize(b);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
    if (!cov.GetCovarianceMatrixInTangentSpace(blocks, c.data())) return std::nullopt;
    return Eigen::MatrixXd(c);
  }

  /// The Gauss-Newton step δ = argmin ‖J δ + r‖ at the current values, in the tangent spaces of `blocks`, which
  /// must be every block of the problem (J and r as Ceres evaluates them, with the robust loss). Values unchanged.
  Eigen::VectorXd gaussNewtonStep(const std::vector<double*>& blocks) {
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    eo.num_threads = 1;
    std::vector<double> residuals;
    ceres::CRSMatrix crs;
    EXPECT_EQ(static_cast<int>(blocks.size()), problem_.NumParameterBlocks());
    EXPECT_TRUE(problem_.Evaluate(eo, nullptr, &residuals, nullptr, &crs));
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int row = 0; row < crs.num_rows; ++row)
      for (int k = crs.rows[static_cast<size_t>(row)]; k < crs.rows[static_cast<size_t>(row) + 1]; ++k)
        J(row, crs.cols[static_cast<size_t>(k)]) = crs.values[static_cast<size_t>(k)];
    const Eigen::Map<const Eigen::VectorXd> r(residuals.data(), static_cast<Eigen::Index>(residuals.size()));
    return J.colPivHouseholderQr().solve(-r);
  }

 private:
  static ceres::Problem::Options options() {
    ceres::Problem::Options o;
    o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
  }
  std::vector<WindowFactor> factors_;  // owns the cost functions; declared before the problem, outlives it
  PoseManifold manifold_;
  ceres::Problem problem_;
};

/// Largest relative disagreement of covariance C with the reference C_ref in any direction: max |λ − 1| over the
/// generalized eigenvalues of C v = λ C_ref v. Scale-free (metres, radians, biases and inverse depths alike).
double relativeDisagreement(const Eigen::MatrixXd& C_ref, const Eigen::MatrixXd& C) {
  const Eigen::MatrixXd a = 0.5 * (C + C.transpose()), b = 0.5 * (C_ref + C_ref.transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(a, b);
  return (es.eigenvalues().array() - 1.0).abs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------------------------
// 1. Noise-free: the truth is the minimum of every factor, so the solve must return to it from perturbed states.

TEST(VisualWindow, NoiseFreeSolveReturnsToTheTruthFromPerturbedStates) {
  const World w = makeWorld(11, 60);
  Scene s = exactScene(w);
  std::mt19937 rng(7);
  perturbDepths(w, &s, &rng);
  const GinsConfig cfg = windowConfig(20);  // all 13 keyframes stay: nothing is marginalized
  auto win = buildWindow(w, s, cfg);
  ASSERT_EQ(win->size(), w.nodes.size());
  ASSERT_EQ(win->keyframeCount(), 13u);
  ASSERT_EQ(win->landmarks().size(), w.landmarks.size());
  perturbNodes(win.get(), &rng);
  const Errors before = errorsOf(w, *win);
  printErrors("perturbed", before);
  ASSERT_GT(before.position_m, 0.02);
  ASSERT_GT(before.attitude_deg, 0.2);
  ASSERT_GT(before.landmark_m, 2.0);

  const OptimizationStats st = win->optimize();
  const Errors after = errorsOf(w, *win);
  printErrors("solved", after);
  std::printf("[ figures  ] %d reprojection factors, rms %.2e px, iterations %d + %d\n", st.visual_factors,
              st.reprojection_rms_px, st.iterations_first, st.iterations_second);
  EXPECT_TRUE(after.finite);
  // Measured (GCC 12.2, x86-64): 1.1e-7 m, 5.3e-7°, 1.4e-6 m/s, 5.2e-7 m, rms 7.7e-7 px: the numerical floor of
  // the preintegrated 200 Hz increments (tests/estimator/preintegration_test.cpp) and of the solver's tolerances.
  // The bounds leave a factor of 10-20 over it, against a start 4 cm, 0.3° and 6 m (depth) off.
  EXPECT_LT(after.position_m, 2e-6);
  EXPECT_LT(after.attitude_deg, 1e-5);
  EXPECT_LT(after.velocity_m_s, 2e-5);
  EXPECT_LT(after.landmark_m, 1e-5);
  EXPECT_LT(st.reprojection_rms_px, 1e-5);
  EXPECT_TRUE(st.converged);
  // Every observation is a factor, and no inlier is rejected or culled.
  EXPECT_EQ(st.visual_factors, observationPairs(s));
  EXPECT_EQ(st.visual_rejected_chi2, 0);
  EXPECT_EQ(st.observations_culled, 0);
  EXPECT_TRUE(st.landmarks_removed.empty());
  EXPECT_EQ(st.landmarks, static_cast<int>(w.landmarks.size()));
  EXPECT_EQ(st.gnss_downweighted, 0);
}

/// The excitation gate of the online td (visual.calibration_min_rotation_deg): the window measures how far its
/// keyframes turned, and td is free only when that reaches the gate. The world turns ~40° with roll and pitch.
TEST(VisualWindow, ExcitationGateFreesTdOnlyWhenTheKeyframesTurnedEnough) {
  const World w = makeWorld(11, 60);
  const Scene s = exactScene(w);
  // The truth's sum of angles between consecutive keyframes (observation frames are keyframes here).
  double turned = 0.0;
  const std::vector<int> kf = w.keyframes();
  for (size_t i = 1; i < kf.size(); ++i) turned += w.truth(kf[i - 1]).q_w_b.angularDistance(w.truth(kf[i]).q_w_b);
  ASSERT_GT(turned, 30.0 * kDegToRad);
  const double assumed_td = 0.005;  // 5 ms off the true 0
  struct Case {
    const char* what;
    double gate_rad;
    bool excited;
  };
  for (const Case& c : {Case{"gate off", 0.0, true}, Case{"gate below the turn", 0.5 * turned, true},
                        Case{"gate above the turn", 1.5 * turned, false}}) {
    SCOPED_TRACE(c.what);
    GinsConfig cfg = windowConfig(13);  // all 13 keyframes: the calibration is released after the first solve
    cfg.visual.calibration_min_rotation_rad = c.gate_rad;
    // The extrinsic held at the truth: free, it would take up a time shift of a steady turn (a shift along the
    // path and a turn of the camera), and td would not have to move.
    cfg.visual.estimate_extrinsic = false;
    // No pull back to the assumed value: this short window's image motion carries a few ms of td information,
    // which the default 10 ms prior around the assumed td would share with it.
    cfg.visual.td_prior_std_s = 1.0;
    auto win = buildWindow(w, s, cfg, assumed_td);
    ASSERT_EQ(win->keyframeCount(), 13u);
    // At the truth (the nodes start there) the window measures the truth's turn.
    EXPECT_NEAR(win->keyframeRotationRad(), turned, 1e-9);
    const OptimizationStats first = win->optimize();  // calibration still held
    EXPECT_FALSE(first.calibration_estimated);
    EXPECT_DOUBLE_EQ(first.td_s, assumed_td);
    OptimizationStats second = win->optimize();
    for (int k = 0; k < 5; ++k) second = win->optimize();
    EXPECT_TRUE(second.calibration_estimated);
    EXPECT_EQ(second.calibration_excited, c.excited);
    std::printf("[ figures  ] %s: td %.4f ms after six free solves\n", c.what, 1e3 * second.td_s);
    if (c.excited) {
      EXPECT_LT(std::abs(second.td_s), 0.1 * assumed_td);  // found from the exact image motion
    } else {
      EXPECT_DOUBLE_EQ(second.td_s, assumed_td);  // held exactly
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// 2. Outliers: ~10 % of the observations after the anchor moved by 10–30 px; the others with 0.5 px noise.

/// Largest state differences between the last nodes of two windows, from node `a0` of `a` and `b0` of `b` on.
struct StateGap {
  double position_m = 0.0, attitude_deg = 0.0, velocity_m_s = 0.0;
};

StateGap gapBetween(const GinsWindow& a, size_t a0, const GinsWindow& b, size_t b0) {
  StateGap g;
  EXPECT_EQ(a.size() - a0, b.size() - b0);
  for (size_t i = 0; a0 + i < a.size() && b0 + i < b.size(); ++i) {
    const NavState x = a.node(a0 + i).nav(), y = b.node(b0 + i).nav();
    g.position_m = std::max(g.position_m, (x.p_w_b - y.p_w_b).norm());
    g.attitude_deg = std::max(g.attitude_deg, rotationAngleBetween(x.q_w_b, y.q_w_b) * kRadToDeg);
    g.velocity_m_s = std::max(g.velocity_m_s, (x.v_w_b - y.v_w_b).norm());
  }
  return g;
}

/// What became of one observation (landmark, keyframe) after optimize().
enum class Fate { kFactor, kChi2Rejected, kCulled, kLandmarkRemoved };

/// Fate of every observation after the anchor, read from the window: culled observations are in the landmark's
/// outlier_frames, removed landmarks in the statistics, and a pair still listed as an observation without a
/// factor in factors() (the second pass's list) is one the chi-square test left out.
std::map<std::pair<uint64_t, int>, Fate> fates(const Scene& s, const GinsWindow& win, const OptimizationStats& st) {
  std::set<std::pair<uint64_t, uint64_t>> factor_pairs;
  for (const WindowFactor& f : win.factors())
    if (f.kind == WindowFactor::Kind::kReprojection) factor_pairs.insert({f.landmark, f.frame});
  const std::set<uint64_t> removed(st.landmarks_removed.begin(), st.landmarks_removed.end());
  std::map<std::pair<uint64_t, int>, Fate> out;
  for (const auto& [id, p] : s.init_p_w) {
    const int anchor = firstKeyframeOf(s, id);
    for (const auto& [k, f] : s.frames) {
      if (!(k > anchor && anchor >= 0 && f.features.count(id) > 0)) continue;
      Fate fate = Fate::kFactor;
      if (removed.count(id) > 0) {
        fate = Fate::kLandmarkRemoved;
      } else if (win.landmarks().at(id).outlier_frames.count(World::frameId(k)) > 0) {
        fate = Fate::kCulled;
      } else if (factor_pairs.count({id, World::frameId(k)}) == 0) {
        fate = Fate::kChi2Rejected;
      }
      out[{id, k}] = fate;
    }
  }
  return out;
}

/// The outlier scene: 0.5 px noise on every feature; with `corrupted`, ~10 % of the observations after each
/// landmark's anchor (the anchor bearing defines the landmark's ray and is not a factor of its own) moved by
/// 10–30 px in a random image direction, recorded with their offset (px). Same noise with and without.
Scene outlierScene(const World& w, std::map<std::pair<uint64_t, int>, Eigen::Vector2d>* corrupted) {
  Scene s = exactScene(w);
  std::mt19937 noise(5), outliers(6);
  addPixelNoise(&s, 0.5, &noise);
  if (corrupted == nullptr) return s;
  std::bernoulli_distribution pick(0.1);
  std::uniform_real_distribution<double> size_px(10.0, 30.0), direction(-kPi, kPi);
  for (auto& [k, f] : s.frames)
    for (auto& [id, m] : f.features) {
      if (firstKeyframeOf(s, id) == k || !pick(outliers)) continue;
      const double a = direction(outliers);
      const Eigen::Vector2d offset = size_px(outliers) * Eigen::Vector2d(std::cos(a), std::sin(a));
      m.bearing = offsetBearing(m.bearing, offset);
      (*corrupted)[{id, k}] = offset;
    }
  return s;
}

/// The outlier scene through one optimize() from perturbed states (the same perturbation for every call).
std::unique_ptr<GinsWindow> solveOutlierScene(const World& w, Scene s, OptimizationStats* st) {
  std::mt19937 rng(7);
  perturbDepths(w, &s, &rng);
  auto win = buildWindow(w, s, windowConfig(20));
  perturbNodes(win.get(), &rng);
  *st = win->optimize();
  return win;
}

/// Unit direction, in keyframe k's image, of the epipolar line of the true landmark p_w anchored in keyframe a:
/// where the anchor ray's points project as the depth changes. An error along it is a depth error to the solver.
Eigen::Vector2d epipolarDirection(const World& w, int a, int k, const Eigen::Vector3d& p_w) {
  const Eigen::Vector3d p_a = w.T_w_c(a).inverse() * p_w;
  auto image = [&](double scale) {
    const Eigen::Vector3d q = w.T_w_c(k).inverse() * (w.T_w_c(a) * (scale * p_a));
    return Eigen::Vector2d(q.x() / q.z(), q.y() / q.z());
  };
  return (image(1.001) - image(0.999)).normalized();
}

/// Largest NEES of the node poses against the truth: eᵀ C⁻¹ e with e = [p − p_true, Log(q_true⁻¹ q)] and C the
/// pose's marginal covariance from the window's factors at its estimate (calibration held as the solve held it).
double maxPoseNees(const World& w, GinsWindow* win) {
  FactorProblem problem(win->factors(), windowConfig(20).visual.huber_delta);
  const WindowBlocks b = blocksOf(win);
  if (!win->estimatingCalibration()) {
    problem.setConstant(b.ext);
    problem.setConstant(b.td);
  }
  const auto c = problem.covariance(std::vector<const double*>(b.pose.begin(), b.pose.end()));
  EXPECT_TRUE(c.has_value());
  if (!c) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (size_t i = 0; i < win->size(); ++i) {
    const NavState s = win->node(i).nav();
    const auto it = std::find_if(w.nodes.begin(), w.nodes.end(), [&](int k) { return w.truth(k).t == s.t; });
    const NavState& t = w.truth(*it);
    Eigen::Matrix<double, 6, 1> e;
    e << s.p_w_b - t.p_w_b, quatLog(t.q_w_b.conjugate() * s.q_w_b);
    const Eigen::Matrix<double, 6, 6> ci =
        c->block<6, 6>(static_cast<Eigen::Index>(6 * i), static_cast<Eigen::Index>(6 * i));
    worst = std::max(worst, e.dot(ci.ldlt().solve(e)));
  }
  return worst;
}

TEST(VisualWindow, ChiSquareTestAndCullingRemoveInjectedOutliersAndKeepTheInliers) {
  const World w = makeWorld(23, 70);
  std::map<std::pair<uint64_t, int>, Eigen::Vector2d> corrupted;
  const Scene s = outlierScene(w, &corrupted);
  const Scene clean = outlierScene(w, nullptr);
  OptimizationStats st, st_clean;
  auto win = solveOutlierScene(w, s, &st);
  // Reference: the same noisy scene without the outliers. With 0.5 px noise some landmarks leave the map in any
  // case: the anchor bearing's noise is fixed into the landmark's ray and grows by depth_anchor / depth_j where
  // the camera approaches the landmark, so that even at the true states the mean error of about one landmark in
  // five exceeds the 1.5 px of the culling.
  auto ref = solveOutlierScene(w, clean, &st_clean);

  // An error along the epipolar line of a landmark is, to any reprojection test, a depth error: it is caught only
  // where the landmark's other views pin its depth. Detectable for certain is an error with at least 5 px across
  // the line (the chi-square test rejects 3.7 px at σ = 1.5 px; the noise is 0.5 px).
  const auto fate = fates(s, *win, st);
  const auto fate_clean = fates(clean, *ref, st_clean);
  int across = 0, across_left_in = 0, along_left_in = 0, clean_lost = 0, clean_lost_beyond_reference = 0;
  std::map<Fate, int> bad, good;
  for (const auto& [obs, f] : fate) {
    const auto c = corrupted.find(obs);
    if (c == corrupted.end()) {
      ++good[f];
      clean_lost += f == Fate::kChi2Rejected || f == Fate::kCulled;
      clean_lost_beyond_reference += f != Fate::kFactor && fate_clean.at(obs) == Fate::kFactor;
      continue;
    }
    ++bad[f];
    const int anchor = firstKeyframeOf(s, obs.first);
    const Eigen::Vector2d e = epipolarDirection(w, anchor, obs.second, w.landmarks[obs.first - 1]);
    const double across_px = (c->second - c->second.dot(e) * e).norm();
    if (across_px >= 5.0) {
      ++across;
      across_left_in += f == Fate::kFactor;
    } else {
      along_left_in += f == Fate::kFactor;
    }
  }
  // Whatever is left in the solve fits: the culling leaves no observation above 4.5 px (whitened on the unit
  // sphere: 4.5 px / 1.5 px = 3, the sphere's error being at most the image plane's).
  double worst_left_in = 0.0;
  for (const WindowFactor& f : win->factors()) {
    if (f.kind != WindowFactor::Kind::kReprojection) continue;
    std::vector<const double*> params(f.blocks.begin(), f.blocks.end());
    Eigen::Vector2d r;
    ASSERT_TRUE(f.cost->Evaluate(params.data(), r.data(), nullptr));
    worst_left_in = std::max(worst_left_in, r.norm());
  }
  const Errors e = errorsOf(w, *win), e_ref = errorsOf(w, *ref);
  const double nees = maxPoseNees(w, win.get()), nees_ref = maxPoseNees(w, ref.get());
  const StateGap gap = gapBetween(*win, 0, *ref, 0);
  const int n_clean = static_cast<int>(fate.size() - corrupted.size());
  std::printf(
      "[ figures  ] %zu observations after the anchor, %zu corrupted (%d with >= 5 px across the epipolar "
      "line): chi2 %d, culled %d, landmark removed %d, left in %d (%d of them across)\n",
      fate.size(), corrupted.size(), across, bad[Fate::kChi2Rejected], bad[Fate::kCulled], bad[Fate::kLandmarkRemoved],
      bad[Fate::kFactor], across_left_in);
  std::printf(
      "[ figures  ] %d clean: chi2 %d, culled %d, landmark removed %d, left in %d; lost beyond the "
      "no-outlier reference: %d\n",
      n_clean, good[Fate::kChi2Rejected], good[Fate::kCulled], good[Fate::kLandmarkRemoved], good[Fate::kFactor],
      clean_lost_beyond_reference);
  std::printf(
      "[ figures  ] window statistics: %d chi2-rejected, %d culled, %zu landmarks removed (reference: %d, %d, "
      "%zu); worst factor left in %.2f (whitened)\n",
      st.visual_rejected_chi2, st.observations_culled, st.landmarks_removed.size(), st_clean.visual_rejected_chi2,
      st_clean.observations_culled, st_clean.landmarks_removed.size(), worst_left_in);
  printErrors("with outliers", e);
  printErrors("reference", e_ref);
  std::printf("[ figures  ] max pose NEES %.2f (reference %.2f); with outliers − reference: %.2e m, %.2e deg\n", nees,
              nees_ref, gap.position_m, gap.attitude_deg);

  ASSERT_EQ(static_cast<int>(fate.size()), st.visual_factors);
  ASSERT_GT(corrupted.size(), 0.07 * fate.size());
  ASSERT_GT(across, static_cast<int>(corrupted.size()) / 2);
  // Every detectable outlier is out of the solve; the undetectable ones that stay fit the estimate.
  EXPECT_EQ(across_left_in, 0);
  EXPECT_LE(along_left_in, static_cast<int>(corrupted.size()) / 10);
  EXPECT_LE(worst_left_in, 3.0);
  // Clean observations: (almost) none rejected or culled, and (almost) none lost with a landmark beyond what the
  // reference loses.
  EXPECT_LE(clean_lost, n_clean / 100);
  EXPECT_LE(clean_lost_beyond_reference, n_clean / 100);
  // The estimate stays where the noise alone puts it: consistent with its covariance (every pose inside the
  // 99.9 % bound of χ²(6) = 22.46), like the reference's.
  EXPECT_TRUE(e.finite);
  EXPECT_LT(nees, 22.46);
  EXPECT_LT(nees_ref, 22.46);
}

// ---------------------------------------------------------------------------------------------------------------
// 3. Marginalization with visual factors.
//
// Claim: marginalizing the oldest node (a keyframe, with the landmarks anchored in it) at the current estimate
// x* replaces its factors by their Schur complement, so that the reduced problem (prior + remaining factors) has,
// linearized at x*, exactly the information of the full problem on the remaining blocks, and the same gradient:
//   H_red = H_kk − H_kd H_dd⁻¹ H_dk,  b_red = b_k − H_kd H_dd⁻¹ b_d.
// Two consequences are tested on two windows fed the same data (noisy features, so that x* is not the truth and
// the gradient terms matter), one that keeps all 13 keyframes ("full") and one that keeps 12 ("reduced") and so
// marginalizes the first node at the end of the same solve; both solves are identical, so the reduced window's
// prior is linearized at the full window's x*:
// (a) the covariance of every remaining block (poses, speed-biases, extrinsic, td, inverse depths) computed with
//     ceres::Covariance on the full window's factors equals the one from the reduced window's factors;
// (b) the linear case of "the marginalized problem gives the solution of the full one": with new information (a
//     GNSS fix a few cm off on the newest node), the Gauss-Newton step from x* of the reduced problem equals the
//     remaining blocks' part of the full problem's step (this checks the prior's gradient as well as its
//     information). Solved to convergence instead, the two differ by the prior's linearization error, second
//     order in the distance from x* (measured while writing this: 9e-6 m, 4.5e-4° after a 4.5 cm move, against
//     8e-4 m, 0.06° for the prior without the landmark terms); x* is not the optimum of the factors listed after
//     the solve (the culling removed landmarks, the calibration is free here), hence no exact comparison there.
// The exactness needs the marginalization to use the factors the solve uses. Two of the window's rules would
// otherwise break it and are kept out of the scene on purpose: (1) a landmark anchored in the oldest keyframe that
// two later keyframes still see moves its anchor and its observations in the oldest keyframe are dropped (no
// measurement used twice, information given up: not the full problem); here the landmarks of the first keyframe
// are tracked into the second keyframe only, as when the front-end loses them. (2) The marginalization linearizes
// without the Huber loss: equal to the solve where the loss is quadratic, which the culling guarantees for the
// landmarks marginalized here (a two-view landmark whose only error exceeds 1.5 px is removed); the test checks it.
// Sensitivity: the same comparison with a prior computed without the oldest keyframe's reprojection factors (the
// landmark terms dropped) must fail by orders of magnitude.

/// Landmarks seen in the first keyframe are tracked into the second keyframe only (see the comment above).
Scene marginalizationScene(const World& w, std::mt19937* rng) {
  Scene s = exactScene(w);
  addPixelNoise(&s, 0.5, rng);
  const std::vector<int> kf = w.keyframes();
  const NodeFrame first = s.frames.at(kf[0]);
  for (auto& [k, f] : s.frames) {
    if (k == kf[0] || k == kf[1]) continue;
    for (auto it = f.features.begin(); it != f.features.end();)
      it = first.features.count(it->first) > 0 ? f.features.erase(it) : std::next(it);
  }
  return s;
}

/// A window of the marginalization scene after its first optimize(); `window_keyframes` 13 keeps every keyframe,
/// 12 marginalizes the first node at the end of the solve.
std::unique_ptr<GinsWindow> marginalizationWindow(const World& w, const Scene& s, int window_keyframes) {
  auto win = buildWindow(w, s, windowConfig(window_keyframes));
  const OptimizationStats st = win->optimize();
  EXPECT_EQ(st.reintegrations, 0);  // the prior is linearized at the solve's state, with the same preintegrations
  return win;
}

World marginalizationWorld() { return makeWorld(31, 50, 24, true); }

/// The blocks that remain after the first node is marginalized, in one order for both windows: nodes from
/// `first_node` on (pose, speed-bias), extrinsic, td, the inverse depths of `landmarks`.
std::vector<const double*> remainingBlocks(const WindowBlocks& b, size_t first_node,
                                           const std::set<uint64_t>& landmarks) {
  std::vector<const double*> out;
  for (size_t i = first_node; i < b.pose.size(); ++i) {
    out.push_back(b.pose[i]);
    out.push_back(b.sb[i]);
  }
  out.push_back(b.ext);
  out.push_back(b.td);
  for (uint64_t id : landmarks)
    if (b.rho.count(id) > 0) out.push_back(b.rho.at(id));  // landmarks with factors
  return out;
}

/// The prior a wrong marginalization would leave: the first node's factors without its reprojections.
std::vector<WindowFactor> withPriorDroppingLandmarkTerms(const GinsWindow& win, const WindowBlocks& b) {
  std::vector<MarginalizationResidual> res;
  std::vector<WindowFactor> rest;
  for (WindowFactor& f : win.factors()) {
    if (f.node != 0) {
      rest.push_back(std::move(f));
    } else if (f.kind != WindowFactor::Kind::kReprojection) {
      res.push_back({f.cost, f.blocks});
    }
  }
  std::vector<double*> poses = b.pose;
  poses.push_back(b.ext);
  MarginalizationPrior prior;
  EXPECT_TRUE(prior.compute(res, {b.pose[0], b.sb[0]}, poses));
  rest.insert(rest.begin(),
              WindowFactor{WindowFactor::Kind::kMarginalization,
                           std::shared_ptr<ceres::CostFunction>(prior.makeCostFunction()), prior.keptBlocks(), 0});
  return rest;
}

/// Checks what the exactness needs of the two windows (see the comment above) and returns the landmarks of the
/// reduced window.
std::set<uint64_t> checkMarginalizationPremises(const World& w, const GinsWindow& full, const GinsWindow& reduced) {
  EXPECT_EQ(reduced.size() + 1, full.size());
  // Same solve: the remaining states are bit-identical.
  for (size_t i = 0; i + 1 < full.size(); ++i) {
    EXPECT_EQ(full.node(i + 1).pose, reduced.node(i).pose) << i;
    EXPECT_EQ(full.node(i + 1).sb, reduced.node(i).sb) << i;
  }
  // The landmarks anchored in the first keyframe were marginalized, none moved its anchor.
  std::set<uint64_t> kept, marginalized;
  for (const auto& [id, l] : full.landmarks()) {
    if (l.anchor_frame == World::frameId(w.keyframes()[0])) {
      marginalized.insert(id);
      EXPECT_EQ(reduced.landmarks().count(id), 0u) << id;
    } else {
      kept.insert(id);
      EXPECT_EQ(reduced.landmarks().count(id), 1u) << id;
      if (reduced.landmarks().count(id) == 0) continue;
      EXPECT_EQ(reduced.landmarks().at(id).anchor_frame, l.anchor_frame) << id;
      EXPECT_EQ(reduced.landmarks().at(id).rho, l.rho) << id;
    }
  }
  // The first keyframe's reprojection factors: enough of them to matter, each in the quadratic part of the Huber loss.
  int first_node_reprojections = 0;
  for (const WindowFactor& f : full.factors()) {
    if (f.node != 0 || f.kind != WindowFactor::Kind::kReprojection) continue;
    ++first_node_reprojections;
    std::vector<const double*> params(f.blocks.begin(), f.blocks.end());
    Eigen::Vector2d r;
    EXPECT_TRUE(f.cost->Evaluate(params.data(), r.data(), nullptr));
    EXPECT_LE(r.squaredNorm(), 1.0) << "landmark " << f.landmark;
  }
  std::printf("[ figures  ] %zu landmarks marginalized with the first keyframe (%d reprojection factors), %zu kept\n",
              marginalized.size(), first_node_reprojections, kept.size());
  EXPECT_GE(first_node_reprojections, 10);
  return kept;
}

TEST(VisualWindowMarginalization, PriorCarriesTheInformationOfTheFullProblem) {
  const World w = marginalizationWorld();
  std::mt19937 rng(3);
  const Scene s = marginalizationScene(w, &rng);
  auto full = marginalizationWindow(w, s, 13);
  auto reduced = marginalizationWindow(w, s, 12);
  const std::set<uint64_t> kept = checkMarginalizationPremises(w, *full, *reduced);
  const double huber = windowConfig(13).visual.huber_delta;
  const WindowBlocks bf = blocksOf(full.get()), br = blocksOf(reduced.get());

  FactorProblem full_problem(full->factors(), huber);
  FactorProblem reduced_problem(reduced->factors(), huber);
  const auto c_full = full_problem.covariance(remainingBlocks(bf, 1, kept));
  const auto c_reduced = reduced_problem.covariance(remainingBlocks(br, 0, kept));
  ASSERT_TRUE(c_full && c_reduced);
  ASSERT_EQ(c_full->rows(), c_reduced->rows());
  const double disagreement = relativeDisagreement(*c_full, *c_reduced);

  FactorProblem wrong_problem(withPriorDroppingLandmarkTerms(*full, bf), huber);
  const auto c_wrong = wrong_problem.covariance(remainingBlocks(bf, 1, kept));
  ASSERT_TRUE(c_wrong);
  const double wrong = relativeDisagreement(*c_full, *c_wrong);
  std::printf(
      "[ figures  ] covariance of %ld remaining parameters: relative disagreement %.2e (window's prior), "
      "%.2e (prior without the landmark terms)\n",
      static_cast<long>(c_full->rows()), disagreement, wrong);
  // Measured: 7e-8 to 1.2e-7 (rounding in the sparse QR; the information spans ~10 decades), and 0.36 without the
  // landmark terms (the same figure as a window whose marginalization skips its reprojection factors).
  EXPECT_LT(disagreement, 1e-6);
  EXPECT_GT(wrong, 0.05);
}

// visual.reanchor_landmarks: false (IC-GVINS): a landmark anchored in the marginalized keyframe that later keyframes
// still see is marginalized with all its observations and leaves the map (its id reported, for the front-end),
// instead of moving its anchor and dropping the marginalized keyframe's observation. So the prior keeps what those
// tracks said, and the remaining nodes are known better: what carries vins's scale from window to window
// (doc/visual_estimator.md "Perfect tracking").
TEST(VisualWindowMarginalization, WithoutReanchoringTheLongTracksStayInThePrior) {
  const World w = marginalizationWorld();
  std::mt19937 rng(3);
  Scene s = exactScene(w);
  addPixelNoise(&s, 0.5, &rng);
  const uint64_t first = World::frameId(w.keyframes()[0]);
  struct Run {
    std::unique_ptr<GinsWindow> win;
    OptimizationStats st;
    double position_variance = 0.0;  ///< trace of the remaining nodes' position covariance (m²)
  };
  const auto run = [&](bool reanchor) {
    GinsConfig cfg = windowConfig(12);  // 13 keyframes: the first is marginalized at the end of the solve
    cfg.visual.reanchor_landmarks = reanchor;
    Run r;
    r.win = buildWindow(w, s, cfg);
    r.st = r.win->optimize();
    const WindowBlocks b = blocksOf(r.win.get());
    std::vector<const double*> blocks(b.pose.begin(), b.pose.end());
    FactorProblem problem(r.win->factors(), cfg.visual.huber_delta);
    const std::optional<Eigen::MatrixXd> c = problem.covariance(blocks);
    EXPECT_TRUE(c.has_value());
    for (size_t i = 0; c && i < blocks.size(); ++i) r.position_variance += c->block<3, 3>(6 * i, 6 * i).trace();
    return r;
  };
  const Run moved = run(true), marginalized = run(false);
  ASSERT_EQ(moved.win->size(), marginalized.win->size());
  // Re-anchoring keeps some of the first keyframe's landmarks (with a new anchor) and reports none.
  EXPECT_TRUE(moved.st.landmarks_marginalized.empty());
  int reanchored = 0;
  for (const auto& [id, l] : moved.win->landmarks()) reanchored += marginalized.win->landmarks().count(id) == 0;
  EXPECT_GE(reanchored, 5);
  // Without it: none of them is left, and each one a later keyframe saw is reported.
  for (const auto& [id, l] : marginalized.win->landmarks()) EXPECT_NE(l.anchor_frame, first) << id;
  // Reported: every landmark anchored there (also those no later keyframe saw twice, which re-anchoring
  // marginalizes too), so every re-anchored one among them.
  const std::set<uint64_t> reported(marginalized.st.landmarks_marginalized.begin(),
                                    marginalized.st.landmarks_marginalized.end());
  for (const auto& [id, l] : moved.win->landmarks()) {
    if (marginalized.win->landmarks().count(id) == 0) {
      EXPECT_EQ(reported.count(id), 1u) << id;
    }
  }
  for (uint64_t id : reported) EXPECT_EQ(marginalized.win->landmarks().count(id), 0u) << id;
  std::printf("[ figures  ] %d landmarks of the first keyframe re-anchored, %zu marginalized; position variance of "
              "the remaining nodes %.3e (re-anchored) vs %.3e (marginalized) m^2\n",
              reanchored, reported.size(), moved.position_variance, marginalized.position_variance);
  EXPECT_LT(marginalized.position_variance, moved.position_variance);
}

// window.first_estimate_jacobians: the blocks the prior keeps get their linearization point when they enter it
// (their values at that marginalization) and keep it through later solves and marginalizations while the estimate
// moves on; without the option there are none. The window is solved after every node, as a run does, with a
// camera window of 6 keyframes, so that it marginalizes many times. On these nearly exact measurements both ways
// reach the same estimate.
TEST(VisualWindowMarginalization, FirstEstimatesAreTheKeptBlocksAtTheirFirstMarginalization) {
  const World w = marginalizationWorld();
  std::mt19937 rng(3);
  Scene s = exactScene(w);
  addPixelNoise(&s, 0.5, &rng);
  GinsConfig cfg = windowConfig(6);
  cfg.visual.reanchor_landmarks = false;
  cfg.first_estimate_jacobians = true;
  std::map<const double*, std::vector<double>> first_seen;  // each block's first estimate when it appeared
  int marginalizations = 0, kept_through = 0, moved = 0;
  const auto check = [&](GinsWindow& win) {
    if (win.size() < 2) return;
    win.optimize();
    const std::vector<WindowFactor> f = win.factors();
    if (f.empty() || f.front().kind != WindowFactor::Kind::kMarginalization) {
      EXPECT_TRUE(win.firstEstimates().empty());
      return;
    }
    ++marginalizations;
    // Exactly the prior's blocks.
    const std::set<const double*> kept(f.front().blocks.begin(), f.front().blocks.end());
    ASSERT_EQ(win.firstEstimates().size(), kept.size());
    for (const auto& [block, e] : win.firstEstimates()) {
      ASSERT_EQ(kept.count(block), 1u);
      ASSERT_TRUE(e.value.has_value());
      const auto it = first_seen.find(block);
      if (it == first_seen.end()) {
        first_seen.emplace(block, *e.value);
      } else {
        EXPECT_EQ(*e.value, it->second);  // unchanged since it entered the prior
        ++kept_through;
      }
      if (*e.value != std::vector<double>(block, block + e.value->size())) ++moved;
    }
    // A block that left the prior left with its node, whose memory a later node may reuse: forget it.
    for (auto it = first_seen.begin(); it != first_seen.end();)
      it = win.firstEstimates().count(it->first) == 0 ? first_seen.erase(it) : std::next(it);
  };
  auto win = buildWindow(w, s, cfg, 0.0, check);
  EXPECT_GT(marginalizations, 5);
  EXPECT_GT(kept_through, 20);  // blocks stayed in the prior over several marginalizations
  EXPECT_GT(moved, 20);         // and their estimates moved away from the linearization point meanwhile
  // Pose flags: every node pose the prior keeps, and the extrinsic (the one other pose block); no other block.
  const WindowBlocks b = blocksOf(win.get());
  int other_poses = 0;
  for (const auto& [block, e] : win->firstEstimates()) {
    const bool node_pose = std::find(b.pose.begin(), b.pose.end(), block) != b.pose.end();
    if (node_pose) {
      EXPECT_TRUE(e.pose);
    }
    if (e.pose && !node_pose) ++other_poses;
  }
  EXPECT_EQ(other_poses, 1);
  // Without the option: no first estimates, and nearly the same estimate (measured: 1.08 mm apart at most after the
  // ~25 marginalizations, against errors of a few mm from the truth; the bound leaves room for other compilers'
  // rounding, not for a different solution).
  cfg.first_estimate_jacobians = false;
  auto plain = buildWindow(w, s, cfg, 0.0, [](GinsWindow& x) {
    if (x.size() >= 2) x.optimize();
    EXPECT_TRUE(x.firstEstimates().empty());
  });
  ASSERT_EQ(plain->size(), win->size());
  for (size_t i = 0; i < win->size(); ++i)
    EXPECT_LT((win->node(i).nav().p_w_b - plain->node(i).nav().p_w_b).norm(), 2e-3) << i;
}

TEST(VisualWindowMarginalization, ReducedProblemTakesTheGaussNewtonStepOfTheFullOne) {
  // The linear case of "the marginalized problem gives the solution of the full one": from x*, with new
  // information (a GNSS fix on the newest node 3–4 cm off its estimate, σ 1 cm), the Gauss-Newton step of the
  // reduced problem must equal the remaining blocks' part of the full problem's step. This checks the prior's
  // gradient (b) as well as its information (H).
  const World w = marginalizationWorld();
  std::mt19937 rng(3);
  const Scene s = marginalizationScene(w, &rng);
  auto full = marginalizationWindow(w, s, 13);
  auto reduced = marginalizationWindow(w, s, 12);
  const std::set<uint64_t> kept = checkMarginalizationPremises(w, *full, *reduced);
  const double huber = windowConfig(13).visual.huber_delta;
  const WindowBlocks bf = blocksOf(full.get()), br = blocksOf(reduced.get());

  const Eigen::Vector3d fix = full->newest().nav().p_w_b + Eigen::Vector3d(0.03, -0.02, 0.04);
  auto withFix = [&](std::vector<WindowFactor> f, double* pose) {
    f.push_back({WindowFactor::Kind::kGnss,
                 std::shared_ptr<ceres::CostFunction>(
                     makeGnssFactor(fix, Eigen::Vector3d::Constant(0.01), Eigen::Vector3d::Zero())),
                 {pose},
                 0});
    return f;
  };
  // Column order: the remaining blocks first (same order in every problem), then what only the full problem has.
  auto columns = [&](const WindowBlocks& b, size_t first_node, bool with_first) {
    std::vector<double*> out;
    for (const double* p : remainingBlocks(b, first_node, kept)) out.push_back(const_cast<double*>(p));
    if (with_first) {
      out.push_back(b.pose[0]);
      out.push_back(b.sb[0]);
      for (const auto& [id, rho] : b.rho)
        if (kept.count(id) == 0) out.push_back(rho);
    }
    return out;
  };
  FactorProblem full_problem(withFix(full->factors(), bf.pose.back()), huber);
  FactorProblem reduced_problem(withFix(reduced->factors(), br.pose.back()), huber);
  FactorProblem wrong_problem(withFix(withPriorDroppingLandmarkTerms(*full, bf), bf.pose.back()), huber);
  const Eigen::VectorXd step_reduced = reduced_problem.gaussNewtonStep(columns(br, 0, false));
  const Eigen::VectorXd step_full = full_problem.gaussNewtonStep(columns(bf, 1, true)).head(step_reduced.size());
  const Eigen::VectorXd step_wrong = wrong_problem.gaussNewtonStep(columns(bf, 1, false));
  ASSERT_EQ(step_wrong.size(), step_reduced.size());

  // Compared in the metric of the remaining blocks' information (scale-free), and in metres / degrees.
  const auto c_full = full_problem.covariance(remainingBlocks(bf, 1, kept));
  ASSERT_TRUE(c_full);
  const Eigen::LLT<Eigen::MatrixXd> info(*c_full);
  auto norm = [&](const Eigen::VectorXd& d) { return std::sqrt(d.dot(info.solve(d))); };
  auto maxima = [&](const Eigen::VectorXd& d, double* dp, double* dth) {
    *dp = *dth = 0.0;
    for (size_t i = 0; i + 1 < full->size(); ++i) {  // nodes: 15 tangent entries each [δp, δθ, δv, δb_g, δb_a]
      *dp = std::max(*dp, d.segment<3>(static_cast<Eigen::Index>(15 * i)).norm());
      *dth = std::max(*dth, d.segment<3>(static_cast<Eigen::Index>(15 * i + 3)).norm() * kRadToDeg);
    }
  };
  double p_full = 0.0, th_full = 0.0, p_gap = 0.0, th_gap = 0.0, p_wrong = 0.0, th_wrong = 0.0;
  maxima(step_full, &p_full, &th_full);
  maxima(step_reduced - step_full, &p_gap, &th_gap);
  maxima(step_wrong - step_full, &p_wrong, &th_wrong);
  const double relative = norm(step_reduced - step_full) / norm(step_full);
  const double relative_wrong = norm(step_wrong - step_full) / norm(step_full);
  std::printf("[ figures  ] full step: up to %.2e m, %.2e deg (information norm %.2f)\n", p_full, th_full,
              norm(step_full));
  std::printf(
      "[ figures  ] reduced − full: %.2e m, %.2e deg, relative %.2e (window's prior); %.2e m, %.2e deg, "
      "relative %.2e (prior without the landmark terms)\n",
      p_gap, th_gap, relative, p_wrong, th_wrong, relative_wrong);
  // Measured: full step 4.5 cm / 0.12°; reduced − full 2.6e-11 m, 2.5e-9° (relative 1.4e-9); without the landmark
  // terms 8e-4 m, 0.05° (relative 0.06).
  EXPECT_GT(p_full, 5e-3);
  EXPECT_LT(relative, 1e-7);
  EXPECT_GT(relative_wrong, 1e-2);
}

// ---------------------------------------------------------------------------------------------------------------
// 4. Degenerate input must neither crash nor leave non-finite states, and must not move the estimate: on exact
// data the window still returns to the truth at the numerical floor.

TEST(VisualWindow, DegenerateFramesAndLandmarksNeitherCrashNorPoisonTheEstimate) {
  const World w = makeWorld(41, 50);
  Scene s = exactScene(w);
  const std::vector<int> kf = w.keyframes();
  // (a) A keyframe whose features are all unknown ids (no landmark of the window, none handed over).
  NodeFrame& unknown = s.frames.at(kf[6]);
  const size_t n_unknown = unknown.features.size();
  unknown.features.clear();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (uint64_t id = 900001; id < 900001 + std::max<uint64_t>(n_unknown, 20); ++id)
    unknown.features[id] =
        FeatureMeasurement{Eigen::Vector3d(u(rng), u(rng), 1.0).normalized(), Eigen::Vector2d::Zero()};
  // (b) A landmark in front of keyframe 2 whose triangulation came out behind it (negative depth), and (c) one whose
  // observations are what a point behind the cameras gives on the normalized plane (P_c and −P_c project to the
  // same x/z, y/z), handed over in front at 20 m: no positive depth fits them, and the solver may take the inverse
  // depth negative, where the tangent-plane residual cannot tell P_cj from −P_cj (reprojection_factor.h).
  const Eigen::Vector3d ahead = w.T_w_c(kf[2]) * Eigen::Vector3d(0.5, -0.3, 12.0);
  const Eigen::Vector3d behind = w.T_w_c(kf[2]) * Eigen::Vector3d(-2.0, 0.5, -15.0);
  for (int j = 2; j <= 5; ++j) {
    if (const auto m = w.observe(kf[static_cast<size_t>(j)], ahead))
      s.frames.at(kf[static_cast<size_t>(j)]).features[800001] = *m;
    const Eigen::Vector3d p_c = w.T_w_c(kf[static_cast<size_t>(j)]).inverse() * behind;
    ASSERT_LT(p_c.z(), 0.0);
    s.frames.at(kf[static_cast<size_t>(j)]).features[800002] =
        FeatureMeasurement{-p_c.normalized(), Eigen::Vector2d::Zero()};
  }
  ASSERT_GT(s.frames.at(kf[2]).features.count(800001), 0u);
  const Eigen::Vector3d c2 = w.T_w_c(kf[2]).translation();
  s.init_p_w[800001] = c2 - (ahead - c2);  // mirrored through the camera centre: depth −12 m
  s.init_p_w[800002] =
      w.T_w_c(kf[2]) * Eigen::Vector3d(2.0 / 15.0 * 20.0, -0.5 / 15.0 * 20.0, 20.0);  // +20 m on the ray
  // (d) NaN in bearings: an observation after the anchor, an anchor observation (of a landmark first seen there),
  // and a NaN velocity.
  uint64_t nan_later = 0, nan_anchor = 0, nan_velocity = 0;
  int nan_later_kf = -1, nan_velocity_kf = -1;
  for (const auto& [id, p] : s.init_p_w) {
    if (id > w.landmarks.size()) continue;
    const int a = firstKeyframeOf(s, id);
    int later = -1;
    for (const auto& [k, f] : s.frames)
      if (k > a && f.features.count(id) > 0) later = k;
    if (later < 0) continue;
    if (nan_later == 0) {
      nan_later = id;
      nan_later_kf = later;
      s.frames.at(later).features.at(id).bearing.x() = std::nan("");
    } else if (nan_anchor == 0) {
      nan_anchor = id;
      s.frames.at(a).features.at(id).bearing = Eigen::Vector3d::Constant(std::nan(""));
    } else if (nan_velocity == 0) {
      nan_velocity = id;
      nan_velocity_kf = later;
      s.frames.at(later).features.at(id).velocity.y() = std::nan("");
    }
  }
  ASSERT_NE(nan_velocity, 0u);

  auto win = buildWindow(w, s, windowConfig(20));
  EXPECT_EQ(win->landmarks().count(800001), 0u);      // refused: behind its anchor
  ASSERT_EQ(win->landmarks().count(800002), 1u);      // accepted: in front of its anchor
  EXPECT_EQ(win->landmarks().count(nan_anchor), 0u);  // its anchor observation is unusable: not created
  OptimizationStats st;
  ASSERT_NO_THROW(st = win->optimize());
  const Errors first = errorsOf(w, *win);
  printErrors("first solve", first);
  EXPECT_TRUE(first.finite);
  for (const auto& [id, l] : win->landmarks()) EXPECT_TRUE(std::isfinite(l.rho[0])) << id;
  // The landmark no positive depth fits leaves the map (the culling's depth test).
  EXPECT_EQ(std::count(st.landmarks_removed.begin(), st.landmarks_removed.end(), 800002u), 1);
  EXPECT_EQ(win->landmarks().count(800002), 0u);
  std::printf("[ figures  ] %d factors, %d chi2-rejected, %d culled, %zu landmark(s) removed\n", st.visual_factors,
              st.visual_rejected_chi2, st.observations_culled, st.landmarks_removed.size());
  // No factor from a NaN measurement; the other observations of those landmarks are used.
  int nan_landmark_factors = 0;
  for (const WindowFactor& f : win->factors()) {
    if (f.kind != WindowFactor::Kind::kReprojection) continue;
    EXPECT_FALSE(f.landmark == nan_later && f.frame == World::frameId(nan_later_kf));
    EXPECT_FALSE(f.landmark == nan_velocity && f.frame == World::frameId(nan_velocity_kf));
    nan_landmark_factors += f.landmark == nan_later || f.landmark == nan_velocity;
  }
  EXPECT_GT(nan_landmark_factors, 0);
  // The estimate is at the numerical floor (measured 4.9e-7 m, 6.8e-6°, landmarks 9.4e-6 m): the impossible landmark
  // did not pull it (its observations fit a negative depth exactly), the unusable measurements were left out.
  EXPECT_LT(first.position_m, 5e-6);
  EXPECT_LT(first.attitude_deg, 5e-5);
  EXPECT_LT(first.landmark_m, 1e-4);
  // The window goes on: the next solve, without the removed landmark, stays there.
  ASSERT_NO_THROW(st = win->optimize());
  const Errors second = errorsOf(w, *win);
  printErrors("second solve", second);
  EXPECT_TRUE(second.finite);
  EXPECT_LT(second.position_m, 5e-6);
  EXPECT_LT(second.attitude_deg, 5e-5);
  EXPECT_LT(second.landmark_m, 1e-4);
}

}  // namespace
}  // namespace gvins
