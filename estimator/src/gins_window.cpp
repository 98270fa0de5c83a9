#include "gvins/estimator/gins_window.h"

#include <chrono>
#include <ctime>
#include <cmath>

#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"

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

void GinsWindow::addNode(std::shared_ptr<Preintegration> pre, std::optional<NodeGnss> gnss) {
  GVINS_ASSERT(!nodes_.empty(), "addNode before start");
  GVINS_ASSERT(pre->startTime() == nodes_.back()->t, "preintegration does not start at the newest node");
  auto n = std::make_unique<WindowNode>();
  n->set(pre->predict(nodes_.back()->nav(), nodes_.back()->bias(), odoScale()), nodes_.back()->bias());
  n->t = pre->endTime();
  n->scale = nodes_.back()->scale;
  n->gnss = gnss;
  nodes_.push_back(std::move(n));
  pre_.push_back(std::move(pre));
}

void GinsWindow::markPreviousAtRest() {
  GVINS_ASSERT(nodes_.size() >= 2, "markPreviousAtRest needs two nodes");
  nodes_[nodes_.size() - 2]->at_rest = true;
}

void GinsWindow::buildProblem(ceres::Problem* problem, bool first_pass,
                              std::vector<std::pair<WindowNode*, ceres::ResidualBlockId>>* gnss_blocks) {
  const bool odo = config_.odometer_enabled;
  for (auto& n : nodes_) {
    problem->AddParameterBlock(n->pose.data(), 7, &manifold_);
    problem->AddParameterBlock(n->sb.data(), 9);
    problem->AddParameterBlock(n->scale.data(), 1);
    if (!odo) problem->SetParameterBlockConstant(n->scale.data());
  }
  // Marginalization prior.
  if (!marg_.empty()) problem->AddResidualBlock(marg_.makeCostFunction(), nullptr, marg_.keptBlocks());
  // Initial priors.
  if (initial_prior_) {
    WindowNode& n0 = *nodes_.front();
    problem->AddResidualBlock(makePosePriorFactor(prior_state_.p_w_b, prior_state_.q_w_b, initial_prior_->pos_std,
                                                  initial_prior_->att_std),
                              nullptr, n0.pose.data());
    Eigen::Matrix<double, 9, 1> x0, sd;
    x0 << prior_state_.v_w_b, prior_bias_.gyro, prior_bias_.accel;
    sd << initial_prior_->vel_std, initial_prior_->gyro_bias_std, initial_prior_->accel_bias_std;
    problem->AddResidualBlock(makeSpeedBiasPriorFactor(x0, sd), nullptr, n0.sb.data());
    if (odo)
      problem->AddResidualBlock(makeScalarPriorFactor(initial_scale_, config_.odometer_scale_prior_std), nullptr,
                                n0.scale.data());
  }
  // Preintegration factors.
  for (size_t i = 0; i < pre_.size(); ++i) {
    std::vector<double*> blocks = {nodes_[i]->pose.data(), nodes_[i]->sb.data(), nodes_[i + 1]->pose.data(),
                                   nodes_[i + 1]->sb.data()};
    if (pre_[i]->params().use_odometer) blocks.push_back(nodes_[i]->scale.data());
    problem->AddResidualBlock(new PreintegrationFactor(pre_[i]), nullptr, blocks);
    if (odo)
      problem->AddResidualBlock(
          makeScalarRandomWalkFactor(config_.odometer_scale_random_walk * std::sqrt(pre_[i]->deltaTime())), nullptr,
          nodes_[i]->scale.data(), nodes_[i + 1]->scale.data());
  }
  // Zero-velocity and zero-rotation factors of nodes at rest.
  if (config_.zupt_enabled) {
    for (size_t i = 0; i < nodes_.size(); ++i) {
      if (!nodes_[i]->at_rest) continue;
      problem->AddResidualBlock(makeZeroVelocityFactor(config_.zupt_velocity_std), nullptr, nodes_[i]->sb.data());
      if (i > 0 && config_.zupt_zero_rotation)
        problem->AddResidualBlock(makeZeroRotationFactor(config_.zupt_rotation_std), nullptr,
                                  nodes_[i - 1]->pose.data(), nodes_[i]->pose.data());
    }
  }
  // GNSS factors.
  for (auto& n : nodes_) {
    if (!n->gnss) continue;
    ceres::LossFunction* loss = first_pass ? new ceres::HuberLoss(config_.huber_delta) : nullptr;
    ceres::ResidualBlockId id = problem->AddResidualBlock(
        makeGnssFactor(n->gnss->p_ant_w, n->gnss->std_w, config_.gnss_lever_b), loss, n->pose.data());
    if (gnss_blocks != nullptr) gnss_blocks->emplace_back(n.get(), id);
  }
  // Weak absolute bias bound on the newest node.
  problem->AddResidualBlock(makeBiasErrorFactor(config_.bias_bound_gyro_deg_per_hr * kDegToRad / 3600.0,
                                                config_.bias_bound_accel_mgal * 1e-5),
                            nullptr, nodes_.back()->sb.data());
}

namespace {
ceres::Solver::Options solverOptions(int iterations) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)
                             ? ceres::SPARSE_NORMAL_CHOLESKY
                             : ceres::DENSE_NORMAL_CHOLESKY;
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

OptimizationStats GinsWindow::optimize() {
  const double cpu0 = threadCpuMs();
  OptimizationStats st;
  st.t = nodes_.back()->t;
  st.nodes = static_cast<int>(nodes_.size());
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  {
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Problem problem(po);
    std::vector<std::pair<WindowNode*, ceres::ResidualBlockId>> gnss_blocks;
    buildProblem(&problem, true, &gnss_blocks);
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
    st.ms_first = msSince(t0);
  }
  if (config_.second_pass_iterations > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Problem problem(po);
    buildProblem(&problem, false, nullptr);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(config_.second_pass_iterations), &problem, &summary);
    st.iterations_second = static_cast<int>(summary.iterations.size()) - 1;
    st.final_cost = summary.final_cost;
    st.converged = summary.termination_type == ceres::CONVERGENCE;
    st.ms_second = msSince(t0);
    if (config_.compute_covariance) {
      ceres::Covariance::Options co;
      // Sparse QR: the window's Jacobian is full rank (priors, marginalization prior and bias bound), and a
      // dense SVD of the whole window costs ~100x more.
      co.algorithm_type = ceres::SPARSE_QR;
      co.sparse_linear_algebra_library_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)
                                                  ? ceres::SUITE_SPARSE
                                                  : ceres::EIGEN_SPARSE;
      ceres::Covariance cov(co);
      double* pose = nodes_.back()->pose.data();
      const std::vector<std::pair<const double*, const double*>> blocks = {{pose, pose}};
      if (cov.Compute(blocks, &problem)) {
        Eigen::Matrix<double, 6, 6, Eigen::RowMajor> c;
        if (cov.GetCovarianceBlockInTangentSpace(pose, pose, c.data())) st.newest_pose_covariance = c;
      }
    }
  }
  // Re-integrate where a bias estimate moved far from its linearization point.
  const double thr_g = config_.reintegration_sigmas * config_.imu_noise.gyro_bias_std;
  const double thr_a = config_.reintegration_sigmas * config_.imu_noise.accel_bias_std;
  for (size_t i = 0; i < pre_.size(); ++i) {
    const ImuBias b = nodes_[i]->bias();
    const ImuBias& lin = pre_[i]->linearizationBias();
    if ((b.gyro - lin.gyro).cwiseAbs().maxCoeff() > thr_g || (b.accel - lin.accel).cwiseAbs().maxCoeff() > thr_a) {
      auto copy = std::make_shared<Preintegration>(*pre_[i]);
      copy->reintegrate(b, nodes_[i]->scale[0], nodes_[i]->nav().q_w_b);
      pre_[i] = std::move(copy);
      ++st.reintegrations;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (nodes_.size() > static_cast<size_t>(config_.window_size)) marginalizeOldest();
  st.ms_marginalization = msSince(t0);
  st.cpu_ms_total = threadCpuMs() - cpu0;
  return st;
}

void GinsWindow::marginalizeOldest() {
  GVINS_ASSERT(nodes_.size() >= 2 && !pre_.empty(), "marginalization needs two nodes");
  WindowNode& n0 = *nodes_[0];
  WindowNode& n1 = *nodes_[1];
  std::vector<MarginalizationResidual> res;
  if (!marg_.empty()) res.push_back({std::shared_ptr<ceres::CostFunction>(marg_.makeCostFunction()), marg_.keptBlocks()});
  if (initial_prior_) {
    res.push_back({std::shared_ptr<ceres::CostFunction>(makePosePriorFactor(
                       prior_state_.p_w_b, prior_state_.q_w_b, initial_prior_->pos_std, initial_prior_->att_std)),
                   {n0.pose.data()}});
    Eigen::Matrix<double, 9, 1> x0, sd;
    x0 << prior_state_.v_w_b, prior_bias_.gyro, prior_bias_.accel;
    sd << initial_prior_->vel_std, initial_prior_->gyro_bias_std, initial_prior_->accel_bias_std;
    res.push_back({std::shared_ptr<ceres::CostFunction>(makeSpeedBiasPriorFactor(x0, sd)), {n0.sb.data()}});
    if (config_.odometer_enabled)
      res.push_back({std::shared_ptr<ceres::CostFunction>(
                         makeScalarPriorFactor(initial_scale_, config_.odometer_scale_prior_std)),
                     {n0.scale.data()}});
  }
  if (n0.gnss)
    res.push_back({std::shared_ptr<ceres::CostFunction>(makeGnssFactor(n0.gnss->p_ant_w, n0.gnss->std_w,
                                                                       config_.gnss_lever_b)),
                   {n0.pose.data()}});
  if (config_.zupt_enabled && n0.at_rest)
    res.push_back({std::shared_ptr<ceres::CostFunction>(makeZeroVelocityFactor(config_.zupt_velocity_std)),
                   {n0.sb.data()}});
  if (config_.zupt_enabled && config_.zupt_zero_rotation && n1.at_rest)
    res.push_back({std::shared_ptr<ceres::CostFunction>(makeZeroRotationFactor(config_.zupt_rotation_std)),
                   {n0.pose.data(), n1.pose.data()}});
  std::vector<double*> blocks = {n0.pose.data(), n0.sb.data(), n1.pose.data(), n1.sb.data()};
  if (pre_[0]->params().use_odometer) blocks.push_back(n0.scale.data());
  res.push_back({std::make_shared<PreintegrationFactor>(pre_[0]), blocks});
  std::vector<double*> drop = {n0.pose.data(), n0.sb.data()};
  if (config_.odometer_enabled) {
    res.push_back({std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(
                       config_.odometer_scale_random_walk * std::sqrt(pre_[0]->deltaTime()))),
                   {n0.scale.data(), n1.scale.data()}});
    drop.push_back(n0.scale.data());
  }
  std::vector<double*> poses;
  for (auto& n : nodes_) poses.push_back(n->pose.data());
  MarginalizationPrior next;
  const bool ok = next.compute(res, drop, poses);
  GVINS_ASSERT(ok, "marginalization failed to evaluate a residual");
  marg_ = std::move(next);
  initial_prior_.reset();
  nodes_.pop_front();
  pre_.pop_front();
}

}  // namespace gvins
