#include "gvins/estimator/gins_window.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <ctime>
#include <cmath>

#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"
#include "gvins/estimator/marginal_covariance.h"

namespace gvins {

NavState WindowNode::nav() const {
  NavState s;
  s.t = t;
  s.p_w_b = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  s.q_w_b = Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]).normalized();
  s.v_w_b = Eigen::Vector3d(sb[0], sb[1], sb[2]);
  return s;
}

ImuBias WindowNode::bias() const {
  ImuBias b;
  b.gyro = Eigen::Vector3d(sb[3], sb[4], sb[5]);
  b.accel = Eigen::Vector3d(sb[6], sb[7], sb[8]);
  return b;
}

void WindowNode::set(const NavState& s, const ImuBias& b) {
  t = s.t;
  for (int i = 0; i < 3; ++i) {
    pose[i] = s.p_w_b[i];
    sb[i] = s.v_w_b[i];
    sb[3 + i] = b.gyro[i];
    sb[6 + i] = b.accel[i];
  }
  const Eigen::Quaterniond q = s.q_w_b.normalized();
  pose[3] = q.x();
  pose[4] = q.y();
  pose[5] = q.z();
  pose[6] = q.w();
}

GinsWindow::GinsWindow(const GinsConfig& config, double odo_scale)
    : config_(config), initial_scale_(odo_scale) {}

void GinsWindow::start(TimeNs t, const NavState& state, const ImuBias& bias, const InitialPrior& prior,
                       std::optional<NodeGnss> gnss) {
  nodes_.clear();
  pre_.clear();
  marg_ = MarginalizationPrior();
  first_estimates_.clear();
  landmarks_.clear();
  chi2_rejected_.clear();
  estimating_calibration_ = false;
  newest_optimized_ = false;
  observation_nodes_removed_ = 0;
  gyro_k_.fill(0.0);  // a new start has a new prior on it
  auto n = std::make_unique<WindowNode>();
  NavState s = state;
  s.t = t;
  n->set(s, bias);
  n->scale[0] = initial_scale_;
  n->gnss = gnss;
  nodes_.push_back(std::move(n));
  initial_prior_ = prior;
  prior_state_ = s;
  prior_bias_ = bias;
}

bool GinsWindow::addNode(std::shared_ptr<Preintegration> pre, std::optional<NodeGnss> gnss) {
  GVINS_ASSERT(!nodes_.empty(), "addNode before start");
  GVINS_ASSERT(pre->startTime() == nodes_.back()->t, "preintegration does not start at the newest node");
  auto n = std::make_unique<WindowNode>();
  n->set(pre->predict(nodes_.back()->nav(), nodes_.back()->bias(), odoScale(), gyroErrors()), nodes_.back()->bias());
  n->t = pre->endTime();
  n->scale = nodes_.back()->scale;
  n->gnss = gnss;
  nodes_.push_back(std::move(n));
  pre_.push_back(std::move(pre));
  // An observation-frame node leaves once it has had its optimization and the interval after it exists.
  const bool removed = newest_optimized_ && removeObservationNode(nodes_.size() - 2);
  newest_optimized_ = false;
  return removed;
}

void GinsWindow::markAtRest(size_t i) {
  GVINS_ASSERT(i < nodes_.size(), "markAtRest: no such node");
  nodes_[i]->at_rest = true;
}

std::vector<WindowFactor> GinsWindow::nodeFactors(size_t i) const {
  GVINS_ASSERT(i < nodes_.size(), "nodeFactors: no such node");
  std::vector<WindowFactor> out;
  WindowNode& n = *nodes_[i];
  auto add = [&](WindowFactor::Kind kind, ceres::CostFunction* cost, std::vector<double*> blocks) {
    out.push_back({kind, std::shared_ptr<ceres::CostFunction>(cost), std::move(blocks), i});
  };
  const bool odo = config_.odometer_enabled;
  if (i == 0 && initial_prior_) {
    add(WindowFactor::Kind::kInitialPose,
        makePosePriorFactor(prior_state_.p_w_b, prior_state_.q_w_b, initial_prior_->pos_std, initial_prior_->att_std),
        {n.pose.data()});
    Eigen::Matrix<double, 9, 1> x0, sd;
    x0 << prior_state_.v_w_b, prior_bias_.gyro, prior_bias_.accel;
    sd << initial_prior_->vel_std, initial_prior_->gyro_bias_std, initial_prior_->accel_bias_std;
    add(WindowFactor::Kind::kInitialSpeedBias, makeSpeedBiasPriorFactor(x0, sd), {n.sb.data()});
    if (odo)
      add(WindowFactor::Kind::kInitialScale, makeScalarPriorFactor(initial_scale_, config_.odometer_scale_prior_std),
          {n.scale.data()});
    if (config_.estimate_gyro_errors) {
      Eigen::Matrix<double, 9, 1> sd;
      const double s = config_.imu_noise.gyro_scale_std, m = config_.imu_noise.gyro_misalignment_std;
      sd << s, m, m, m, s, m, m, m, s;
      add(WindowFactor::Kind::kGyroErrorPrior, makeSpeedBiasPriorFactor(Eigen::Matrix<double, 9, 1>::Zero(), sd),
          {const_cast<double*>(gyro_k_.data())});  // the factor list points at the window's blocks
    }
  }
  if (n.gnss)
    add(WindowFactor::Kind::kGnss, makeGnssFactor(n.gnss->p_ant_w, n.gnss->std_w, config_.gnss_lever_b),
        {n.pose.data()});
  if (config_.zupt_enabled && n.at_rest)
    add(WindowFactor::Kind::kZeroVelocity, makeZeroVelocityFactor(config_.zupt_velocity_std), {n.sb.data()});
  if (i + 1 < nodes_.size()) {
    WindowNode& next = *nodes_[i + 1];
    if (config_.zupt_enabled && config_.zupt_zero_rotation && next.at_rest) {
      add(WindowFactor::Kind::kZeroRotation, makeZeroRotationFactor(config_.zupt_rotation_std),
          {n.pose.data(), next.pose.data()});
      out.back().node = i + 1;  // listed with the node at rest, whose test created it
    }
    std::vector<double*> blocks = {n.pose.data(), n.sb.data(), next.pose.data(), next.sb.data()};
    if (pre_[i]->params().use_odometer) blocks.push_back(n.scale.data());
    if (pre_[i]->params().gyro_errors) blocks.push_back(const_cast<double*>(gyro_k_.data()));
    out.push_back({WindowFactor::Kind::kPreintegration, std::make_shared<PreintegrationFactor>(pre_[i]),
                   std::move(blocks), i});
    if (odo)
      add(WindowFactor::Kind::kScaleRandomWalk,
          makeScalarRandomWalkFactor(config_.odometer_scale_random_walk * std::sqrt(pre_[i]->deltaTime())),
          {n.scale.data(), next.scale.data()});
  } else {
    // Weak absolute bias bound on the newest node.
    add(WindowFactor::Kind::kBiasBound,
        makeBiasErrorFactor(config_.bias_bound_gyro_rad_per_s, config_.bias_bound_accel_m_per_s2),
        {n.sb.data()});
  }
  if (camera_) addVisualFactors(i, &out);
  return out;
}

namespace {
// Order of the factor kinds in the optimization problem. Ceres sums the residual blocks in the order they were
// added, so this order is part of the results (kept as it was when each kind was added in its own loop).
int problemGroup(WindowFactor::Kind k) {
  switch (k) {
    case WindowFactor::Kind::kMarginalization: return -1;
    case WindowFactor::Kind::kInitialPose:
    case WindowFactor::Kind::kInitialSpeedBias:
    case WindowFactor::Kind::kInitialScale:
    case WindowFactor::Kind::kExtrinsicPrior:
    case WindowFactor::Kind::kTimeOffsetPrior:
    case WindowFactor::Kind::kGyroErrorPrior: return 0;
    case WindowFactor::Kind::kPreintegration:
    case WindowFactor::Kind::kScaleRandomWalk: return 1;
    case WindowFactor::Kind::kZeroVelocity:
    case WindowFactor::Kind::kZeroRotation: return 2;
    case WindowFactor::Kind::kGnss: return 3;
    case WindowFactor::Kind::kBiasBound: return 4;
    case WindowFactor::Kind::kReprojection: return 5;
  }
  return 5;
}
}  // namespace

std::vector<WindowFactor> GinsWindow::listFactors(bool first_pass) const {
  std::vector<WindowFactor> factors;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    std::vector<WindowFactor> f = nodeFactors(i);
    factors.insert(factors.end(), std::make_move_iterator(f.begin()), std::make_move_iterator(f.end()));
  }
  std::stable_sort(factors.begin(), factors.end(), [](const WindowFactor& a, const WindowFactor& b) {
    const int ga = problemGroup(a.kind), gb = problemGroup(b.kind);
    if (ga != gb) return ga < gb;
    if (a.node != b.node) return a.node < b.node;
    return a.kind < b.kind;
  });
  // The marginalization prior first.
  if (!marg_.empty())
    factors.insert(factors.begin(), WindowFactor{WindowFactor::Kind::kMarginalization,
                                                 std::shared_ptr<ceres::CostFunction>(marg_.makeCostFunction()),
                                                 marg_.keptBlocks(), 0});
  // Factors the chi-square test took out of the second pass are left out of it.
  if (!first_pass && !chi2_rejected_.empty())
    factors.erase(std::remove_if(factors.begin(), factors.end(),
                                 [&](const WindowFactor& f) {
                                   return f.kind == WindowFactor::Kind::kReprojection &&
                                          chi2_rejected_.count({f.landmark, f.frame}) > 0;
                                 }),
                  factors.end());
  return factors;
}

std::vector<WindowFactor> GinsWindow::factors() const { return listFactors(false); }

std::vector<WindowFactor> GinsWindow::buildProblem(
    ceres::Problem* problem, bool first_pass, std::vector<std::pair<WindowNode*, ceres::ResidualBlockId>>* gnss_blocks,
    std::vector<std::pair<size_t, ceres::ResidualBlockId>>* visual_blocks) {
  const bool odo = config_.odometer_enabled;
  for (auto& n : nodes_) {
    problem->AddParameterBlock(n->pose.data(), 7, &manifold_);
    problem->AddParameterBlock(n->sb.data(), 9);
    problem->AddParameterBlock(n->scale.data(), 1);
    if (!odo) problem->SetParameterBlockConstant(n->scale.data());
  }
  if (config_.estimate_gyro_errors) problem->AddParameterBlock(gyro_k_.data(), 9);
  if (camera_) {
    problem->AddParameterBlock(ext_.data(), 7, &manifold_);
    problem->AddParameterBlock(td_.data(), 1);
    if (!estimating_calibration_ || !camera_->config.estimate_extrinsic) problem->SetParameterBlockConstant(ext_.data());
    if (!estimating_calibration_ || !calibration_excited_ || !camera_->config.estimate_td)
      problem->SetParameterBlockConstant(td_.data());
  }
  std::vector<WindowFactor> factors = listFactors(first_pass);
  for (WindowFactor& f : factors) f.cost = linearizedAtFirstEstimates(f);
  for (size_t k = 0; k < factors.size(); ++k) {
    const WindowFactor& f = factors[k];
    const bool gnss = f.kind == WindowFactor::Kind::kGnss;
    const bool visual = f.kind == WindowFactor::Kind::kReprojection;
    ceres::LossFunction* loss = nullptr;
    if (gnss && first_pass) loss = new ceres::HuberLoss(config_.huber_delta);
    if (visual) loss = new ceres::HuberLoss(camera_->config.huber_delta);  // both passes, as IC-GVINS
    const ceres::ResidualBlockId id = problem->AddResidualBlock(f.cost.get(), loss, f.blocks);
    if (gnss && gnss_blocks != nullptr) gnss_blocks->emplace_back(nodes_[f.node].get(), id);
    if (visual && visual_blocks != nullptr) visual_blocks->emplace_back(k, id);
  }
  return factors;
}

namespace {
ceres::Solver::Options solverOptions(int iterations) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Sparse Cholesky of the normal equations by Eigen's simplicial LDLT: on the visual window (~30 nodes, ~180
  // inverse depths, ~650 unknowns) it takes half the CPU time of CHOLMOD's supernodal factorization, whose BLAS
  // and OpenMP overhead dominates at this size (ci_camera, mode gvins: 23 vs 45 ms median per optimization); on
  // the GNSS/INS window the two are equally fast.
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    o.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else {
    o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  }
  o.max_num_iterations = iterations;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void GinsWindow::addCorrelatedGnssVariance(Eigen::Matrix<double, 6, 6>* pose_covariance) const {
  // The window takes every fix's error as white, so the slowly varying part of the receiver error (multipath,
  // atmosphere: correlated over tens of seconds, longer than the window) is averaged down as if independent. It
  // is common to the fixes of the window, so the estimate inherits it whole: its variance, the configured share
  // of the newest fix's reported variance, is added to the position block.
  const double share = config_.gnss_correlated_variance_fraction;
  if (share <= 0.0) return;
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    if (!(*it)->gnss) continue;
    const NodeGnss& g = *(*it)->gnss;
    const Eigen::Vector3d sigma = g.std_reported ? *g.std_reported : g.std_w;
    pose_covariance->topLeftCorner<3, 3>() += (share * sigma.cwiseAbs2()).asDiagonal();
    return;
  }
}

OptimizationStats GinsWindow::optimize() {
  const double cpu0 = threadCpuMs();
  OptimizationStats st;
  st.t = nodes_.back()->t;
  st.nodes = static_cast<int>(nodes_.size());
  st.observation_nodes_removed = observation_nodes_removed_;
  observation_nodes_removed_ = 0;
  chi2_rejected_.clear();
  const std::array<double, 7> ext_before = ext_;
  if (camera_) {
    const double gate = camera_->config.calibration_min_rotation_rad;
    calibration_excited_ = !(gate > 0.0) || keyframeRotationRad() >= gate;
  }
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  // The factor list buildProblem returns owns the cost functions; it outlives the problem.
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<WindowFactor> factors;  // declared first: outlives the problem, which does not own them
    ceres::Problem problem(po);
    std::vector<std::pair<WindowNode*, ceres::ResidualBlockId>> gnss_blocks;
    std::vector<std::pair<size_t, ceres::ResidualBlockId>> visual_blocks;
    factors = buildProblem(&problem, true, &gnss_blocks, &visual_blocks);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(config_.first_pass_iterations), &problem, &summary);
    st.iterations_first = static_cast<int>(summary.iterations.size()) - 1;
    st.gnss_factors = static_cast<int>(gnss_blocks.size());
    // Chi-square test on the (un-robustified) whitened GNSS residuals: down-weight inconsistent fixes.
    // The test uses the reported σ every time and the inflation is recomputed, not compounded: a fix that
    // becomes consistent again (after the state recovered from a jump or a gap) regains its full weight.
    if (config_.chi2_enabled) {
      for (auto& [node, id] : gnss_blocks) {
        double cost = 0.0;
        Eigen::Vector3d r;
        if (!problem.EvaluateResidualBlockAssumingParametersUnchanged(id, false, &cost, r.data(), nullptr)) continue;
        NodeGnss& g = *node->gnss;
        if (!g.std_reported) g.std_reported = g.std_w;
        const Eigen::Vector3d r_reported = r.cwiseProduct(g.std_w).cwiseQuotient(*g.std_reported);
        const double chi2 = r_reported.squaredNorm();
        g.downweighted = chi2 > config_.chi2_threshold;
        g.std_w = *g.std_reported * (g.downweighted ? std::sqrt(chi2 / config_.chi2_threshold) : 1.0);
        if (g.downweighted) ++st.gnss_downweighted;
      }
    }
    if (camera_) testReprojections(problem, factors, visual_blocks, &st);
    st.ms_first = msSince(t0);
  }
  if (config_.second_pass_iterations > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<WindowFactor> factors;
    ceres::Problem problem(po);
    factors = buildProblem(&problem, false, nullptr, nullptr);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(config_.second_pass_iterations), &problem, &summary);
    st.iterations_second = static_cast<int>(summary.iterations.size()) - 1;
    st.final_cost = summary.final_cost;
    st.converged = summary.termination_type == ceres::CONVERGENCE;
    st.ms_second = msSince(t0);
    if (config_.compute_covariance) {
      // Our own computation, not ceres::Covariance, whose column order follows the blocks' heap addresses and
      // made gvins.std differ in its last digits between runs (marginal_covariance.h). Both blocks of the newest
      // node in one computation: the factorization is shared (doc/memory.md measures it).
      const std::optional<Eigen::MatrixXd> c =
          marginalCovariance(&problem, {nodes_.back()->pose.data(), nodes_.back()->sb.data()});
      if (c) {
        st.newest_pose_covariance = c->topLeftCorner<6, 6>();
        addCorrelatedGnssVariance(&*st.newest_pose_covariance);
        st.newest_speed_bias_covariance = c->bottomRightCorner<9, 9>();
      }
    }
  }
  if (config_.estimate_gyro_errors) st.gyro_errors = gyroErrors();
  if (camera_) {
    guardCalibration(ext_before);
    cullLandmarks(&st);
    st.extrinsic = extrinsic();
    st.td_s = td_[0];
    st.calibration_estimated = estimating_calibration_;
    st.calibration_excited = calibration_excited_;
  }
  // Re-integrate where a bias estimate moved far from its linearization point, or the gyro error matrix by more
  // than its smaller prior σ (its first-order correction is then still exact to ~1e-7 rad per rad turned).
  const double thr_g = config_.reintegration_sigmas * config_.imu_noise.gyro_bias_std;
  const double thr_a = config_.reintegration_sigmas * config_.imu_noise.accel_bias_std;
  const double thr_k = std::min(config_.imu_noise.gyro_scale_std, config_.imu_noise.gyro_misalignment_std);
  const GyroErrors k = gyroErrors();
  for (size_t i = 0; i < pre_.size(); ++i) {
    const ImuBias b = nodes_[i]->bias();
    const ImuBias& lin = pre_[i]->linearizationBias();
    const bool k_moved =
        config_.estimate_gyro_errors && (k - pre_[i]->linearizationGyroErrors()).cwiseAbs().maxCoeff() > thr_k;
    if ((b.gyro - lin.gyro).cwiseAbs().maxCoeff() > thr_g || (b.accel - lin.accel).cwiseAbs().maxCoeff() > thr_a ||
        k_moved) {
      auto copy = std::make_shared<Preintegration>(*pre_[i]);
      copy->reintegrate(b, nodes_[i]->scale[0], nodes_[i]->nav().q_w_b, k);
      pre_[i] = std::move(copy);
      ++st.reintegrations;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (windowOverfull()) marginalizeOldest(&st.landmarks_marginalized);
  if (camera_) {
    st.keyframes = static_cast<int>(keyframeCount());
    st.observation_nodes = static_cast<int>(observationNodeCount());
    st.landmarks = static_cast<int>(landmarks_.size());
    // IC-GVINS releases the calibration once the window holds its full count of keyframes.
    if (st.keyframes >= camera_->config.window_keyframes) estimating_calibration_ = true;
  }
  st.ms_marginalization = msSince(t0);
  newest_optimized_ = true;
  st.cpu_ms_total = threadCpuMs() - cpu0;
  return st;
}

double GinsWindow::keyframeRotationRad() const {
  double total = 0.0;
  const WindowNode* previous = nullptr;
  for (const auto& n : nodes_) {
    if (!n->frame) continue;  // GNSS-only nodes carry no camera: the camera nodes alone span the window
    if (previous) {
      const Eigen::Map<const Eigen::Quaterniond> a(previous->pose.data() + 3), b(n->pose.data() + 3);
      total += a.angularDistance(b);
    }
    previous = n.get();
  }
  return total;
}

std::shared_ptr<ceres::CostFunction> GinsWindow::linearizedAtFirstEstimates(const WindowFactor& f) const {
  if (first_estimates_.empty() || f.kind == WindowFactor::Kind::kMarginalization) return f.cost;
  std::vector<FirstEstimate> estimates(f.blocks.size());
  bool any = false;
  for (size_t i = 0; i < f.blocks.size(); ++i) {
    const auto it = first_estimates_.find(f.blocks[i]);
    if (it == first_estimates_.end()) continue;
    estimates[i] = it->second;
    any = true;
  }
  return any ? std::make_shared<FirstEstimateFactor>(f.cost, std::move(estimates)) : f.cost;
}

void GinsWindow::marginalizeOldest(std::vector<uint64_t>* marginalized) {
  GVINS_ASSERT(nodes_.size() >= 2 && !pre_.empty(), "marginalization needs two nodes");
  WindowNode& n0 = *nodes_[0];
  // Landmarks anchored here that later keyframes still see move their anchor first (their node-0 factors then
  // are no longer listed with node 0), unless the configuration marginalizes them; the others are marginalized
  // with the node.
  const bool reanchor = camera_ && camera_->config.reanchorLandmarks(config_.mode);
  if (reanchor) reanchorLandmarksOfOldest();
  if (camera_ && !reanchor && n0.frame) {
    // Every one leaves the map; the front-end drops its track, which would otherwise go on without a landmark.
    for (const auto& [id, l] : landmarks_)
      if (l.anchor_frame == n0.frame->frame_id) marginalized->push_back(id);
  }
  // The oldest node's factors are exactly those touching it (no factor reaches further back), plus the prior.
  std::vector<MarginalizationResidual> res;
  if (!marg_.empty()) res.push_back({std::shared_ptr<ceres::CostFunction>(marg_.makeCostFunction()), marg_.keptBlocks()});
  std::vector<double*> drop = {n0.pose.data(), n0.sb.data()};
  if (config_.odometer_enabled) drop.push_back(n0.scale.data());
  for (WindowFactor& f : nodeFactors(0)) {
    // A reprojection the latest chi-square test left out of the solve stays out of the prior as well.
    if (f.kind == WindowFactor::Kind::kReprojection && chi2_rejected_.count({f.landmark, f.frame}) > 0) continue;
    const bool visual = f.kind == WindowFactor::Kind::kReprojection;
    if (visual && std::find(drop.begin(), drop.end(), f.blocks[3]) == drop.end())
      drop.push_back(f.blocks[3]);  // the inverse depth of a landmark anchored here
    // The reprojections carry their Huber loss in both passes (buildProblem), so also into the prior.
    res.push_back({linearizedAtFirstEstimates(f), std::move(f.blocks), visual ? camera_->config.huber_delta : 0.0});
  }
  std::vector<double*> poses;
  for (auto& n : nodes_) poses.push_back(n->pose.data());
  if (camera_) poses.push_back(ext_.data());
  MarginalizationPrior next;
  const bool ok = next.compute(res, drop, poses);
  GVINS_ASSERT(ok, "marginalization failed to evaluate a residual");
  if (config_.first_estimate_jacobians) {
    // A block keeps the linearization point it had when it first entered the prior; one entering now gets its
    // current value; a block the prior no longer keeps (the dropped node's) leaves the list.
    std::map<const double*, FirstEstimate> kept;
    for (size_t k = 0; k < next.keptBlocks().size(); ++k) {
      const double* b = next.keptBlocks()[k];
      const auto it = first_estimates_.find(b);
      if (it != first_estimates_.end()) {
        kept.emplace(b, it->second);
      } else {
        const bool pose = std::find(poses.begin(), poses.end(), b) != poses.end();
        kept.emplace(b, FirstEstimate{std::vector<double>(b, b + next.keptAmbientSizes()[k]), pose});
      }
    }
    first_estimates_ = std::move(kept);
  }
  marg_ = std::move(next);
  initial_prior_.reset();
  if (n0.frame) {
    for (auto it = landmarks_.begin(); it != landmarks_.end();)
      it = it->second.anchor_frame == n0.frame->frame_id ? landmarks_.erase(it) : std::next(it);
  }
  nodes_.pop_front();
  pre_.pop_front();
}

}  // namespace gvins
