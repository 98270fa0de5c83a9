// The camera part of the sliding window (IC-GVINS paper §III.D–E): keyframe nodes with their features,
// landmarks as inverse depths in their anchor keyframe, reprojection factors (eq. 6), the chi-square test
// between the two passes, culling after them, the online extrinsic / time offset and the landmarks'
// part of the marginalization. The GNSS/INS part is in gins_window.cpp.
#include <algorithm>
#include <cmath>
#include <iterator>

#include <ceres/problem.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"
#include "gvins/estimator/gins_window.h"
#include "gvins/estimator/reprojection_factor.h"

namespace gvins {

namespace {
ReprojectionMeasurement measurementOf(const NodeFrame& anchor, const NodeFrame& target, uint64_t id) {
  const FeatureMeasurement& a = anchor.features.at(id);
  const FeatureMeasurement& b = target.features.at(id);
  ReprojectionMeasurement m;
  m.bearing_i = a.bearing;
  m.velocity_i = a.velocity;
  m.td_i = anchor.td_s;
  m.bearing_j = b.bearing;
  m.velocity_j = b.velocity;
  m.td_j = target.td_s;
  return m;
}

Eigen::Isometry3d isometryOf(const std::array<double, 7>& x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(x[6], x[3], x[4], x[5]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
  return T;
}

void setPoseBlock(const Eigen::Isometry3d& T, std::array<double, 7>* x) {
  const Eigen::Quaterniond q(T.linear());
  (*x)[0] = T.translation().x();
  (*x)[1] = T.translation().y();
  (*x)[2] = T.translation().z();
  (*x)[3] = q.x();
  (*x)[4] = q.y();
  (*x)[5] = q.z();
  (*x)[6] = q.w();
}

/// Camera pose T_w_c of a node from its body pose and the extrinsic.
Eigen::Isometry3d cameraPose(const WindowNode& n, const std::array<double, 7>& ext) {
  return isometryOf(n.pose) * isometryOf(ext);
}
}  // namespace

void GinsWindow::enableCamera(const WindowCameraSetup& setup) {
  setup.config.validate("camera window");
  GVINS_ASSERT(setup.focal_px > 0.0, "camera focal length must be positive");
  camera_ = setup;
  setPoseBlock(setup.T_b_c, &ext_);
  td_[0] = setup.td_s;
  estimating_calibration_ = false;
}

Eigen::Isometry3d GinsWindow::extrinsic() const { return isometryOf(ext_); }

size_t GinsWindow::keyframeCount() const {
  size_t k = 0;
  for (const auto& n : nodes_) k += n->frame.has_value() && !n->frame->observation;
  return k;
}

size_t GinsWindow::observationNodeCount() const {
  size_t k = 0;
  for (const auto& n : nodes_) k += n->frame.has_value() && n->frame->observation;
  return k;
}

const WindowNode* GinsWindow::nodeOfFrame(uint64_t frame_id) const {
  for (const auto& n : nodes_)
    if (n->frame && n->frame->frame_id == frame_id) return n.get();
  return nullptr;
}

Eigen::Vector3d GinsWindow::landmarkInWorld(const WindowLandmark& l, uint64_t id) const {
  const WindowNode* a = nodeOfFrame(l.anchor_frame);
  GVINS_ASSERT(a != nullptr, "landmark anchored outside the window");
  const FeatureMeasurement& f = a->frame->features.at(id);
  // The anchor ray at the node time (td compensation as in the factor), at depth 1/rho along z.
  const Eigen::Vector2d m = f.bearing.head<2>() / f.bearing.z() - (td_[0] - a->frame->td_s) * f.velocity;
  const Eigen::Vector3d p_c = Eigen::Vector3d(m.x(), m.y(), 1.0) / l.rho[0];
  return cameraPose(*a, ext_) * p_c;
}

std::vector<std::pair<uint64_t, Eigen::Vector3d>> GinsWindow::landmarkPositions() const {
  std::vector<std::pair<uint64_t, Eigen::Vector3d>> out;
  out.reserve(landmarks_.size());
  for (const auto& [id, l] : landmarks_) out.emplace_back(id, landmarkInWorld(l, id));
  return out;
}

void GinsWindow::attachFrame(NodeFrame frame, const std::vector<std::pair<uint64_t, Eigen::Vector3d>>& new_landmarks) {
  GVINS_ASSERT(camera_.has_value(), "attachFrame without a camera");
  GVINS_ASSERT(!nodes_.empty(), "attachFrame before start");
  GVINS_ASSERT(std::isfinite(frame.td_s), "keyframe placed with a non-finite time offset");
  // Features the reprojection factor cannot take are dropped here, at the window's boundary: a non-finite bearing
  // or velocity, or a bearing not in front of the camera (no normalized point x/z, y/z). ReprojectionFactor's
  // constructor throws on them, which would abort every later optimize() while the keyframe is in the window.
  for (auto it = frame.features.begin(); it != frame.features.end();) {
    const FeatureMeasurement& m = it->second;
    const bool usable = m.bearing.allFinite() && m.bearing.z() > 0.0 && m.velocity.allFinite();
    it = usable ? std::next(it) : frame.features.erase(it);
  }
  nodes_.back()->frame = std::move(frame);
  const VisualConfig& vc = camera_->config;
  for (const auto& [id, p_w] : new_landmarks) {
    if (landmarks_.count(id) > 0 || !p_w.allFinite()) continue;
    // Anchor: the oldest keyframe of the window that saw the feature (the front-end's anchor may be gone); an
    // observation frame is never an anchor (it is about to leave the window).
    for (const auto& n : nodes_) {
      if (!n->frame || n->frame->observation || n->frame->features.count(id) == 0) continue;
      const Eigen::Vector3d p_c = cameraPose(*n, ext_).inverse() * p_w;
      if (p_c.z() >= vc.min_depth_m && p_c.z() <= vc.max_depth_m) {
        WindowLandmark l;
        l.anchor_frame = n->frame->frame_id;
        l.rho[0] = 1.0 / p_c.z();
        landmarks_.emplace(id, l);
      }
      break;
    }
  }
}

void GinsWindow::addVisualFactors(size_t i, std::vector<WindowFactor>* out) const {
  WindowNode& n = *nodes_[i];
  const VisualConfig& vc = camera_->config;
  double* ext = const_cast<double*>(ext_.data());
  double* td = const_cast<double*>(td_.data());
  if (i == 0 && initial_prior_) {
    const double sr = vc.extrinsic_prior_rotation_std_rad;
    const Eigen::Isometry3d& T = camera_->T_b_c;
    out->push_back({WindowFactor::Kind::kExtrinsicPrior,
                    std::shared_ptr<ceres::CostFunction>(makePosePriorFactor(
                        T.translation(), Eigen::Quaterniond(T.linear()),
                        Eigen::Vector3d::Constant(vc.extrinsic_prior_position_std_m), Eigen::Vector3d::Constant(sr))),
                    {ext}, i});
    out->push_back({WindowFactor::Kind::kTimeOffsetPrior,
                    std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(camera_->td_s, vc.td_prior_std_s)),
                    {td}, i});
  }
  if (!n.frame) return;
  const double sigma = vc.pixel_std / camera_->focal_px;
  for (const auto& [id, l] : landmarks_) {
    if (l.anchor_frame != n.frame->frame_id) continue;
    if (!(l.rho[0] > 0.0) || !std::isfinite(l.rho[0])) continue;
    for (size_t j = i + 1; j < nodes_.size(); ++j) {
      WindowNode& nj = *nodes_[j];
      if (!nj.frame || nj.frame->features.count(id) == 0 || l.outlier_frames.count(nj.frame->frame_id) > 0) continue;
      WindowFactor f;
      f.kind = WindowFactor::Kind::kReprojection;
      f.cost = std::make_shared<ReprojectionFactor>(measurementOf(*n.frame, *nj.frame, id), sigma);
      f.blocks = {n.pose.data(), nj.pose.data(), ext, const_cast<double*>(l.rho.data()), td};
      f.node = i;
      f.landmark = id;
      f.frame = nj.frame->frame_id;
      out->push_back(std::move(f));
    }
  }
}

void GinsWindow::testReprojections(ceres::Problem& problem, const std::vector<WindowFactor>& factors,
                                   const std::vector<std::pair<size_t, ceres::ResidualBlockId>>& ids,
                                   OptimizationStats* st) {
  st->visual_factors = static_cast<int>(ids.size());
  for (const auto& [k, id] : ids) {
    double cost = 0.0;
    Eigen::Vector2d r;
    const bool ok = problem.EvaluateResidualBlockAssumingParametersUnchanged(id, false, &cost, r.data(), nullptr);
    const bool kept = ok && r.squaredNorm() <= camera_->config.chi2_threshold;
    if (config_.record_reprojections) recordReprojection(factors[k], kept, r.squaredNorm(), st);
    if (kept) continue;
    chi2_rejected_.insert({factors[k].landmark, factors[k].frame});
    ++st->visual_rejected_chi2;
  }
}

void GinsWindow::recordReprojection(const WindowFactor& f, bool kept, double chi2, OptimizationStats* st) const {
  const WindowNode& anchor = *nodes_[f.node];
  for (size_t j = f.node + 1; j < nodes_.size(); ++j) {
    const WindowNode& n = *nodes_[j];
    if (!n.frame || n.frame->frame_id != f.frame) continue;
    ReprojectionRecord rec;
    rec.landmark = f.landmark;
    rec.anchor_stamp = anchor.t - secondsToNs(anchor.frame->td_s);
    rec.frame_stamp = n.t - secondsToNs(n.frame->td_s);
    rec.anchor_bearing = anchor.frame->features.at(f.landmark).bearing;
    rec.frame_bearing = n.frame->features.at(f.landmark).bearing;
    rec.in_second_pass = kept;
    rec.chi2 = chi2;
    st->reprojections.push_back(rec);
    return;
  }
}

void GinsWindow::guardCalibration(const std::array<double, 7>& before) {
  const Eigen::Isometry3d a = isometryOf(before), b = isometryOf(ext_);
  const double dp = (b.translation() - a.translation()).norm();
  const double dr = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  const VisualConfig& vc = camera_->config;
  if (!(dp <= vc.extrinsic_max_jump_m) || !(dr <= vc.extrinsic_max_jump_rad)) ext_ = before;
}

void GinsWindow::cullLandmarks(OptimizationStats* st) {
  const VisualConfig& vc = camera_->config;
  const double f = camera_->focal_px;
  double sum2 = 0.0;
  int count = 0;
  for (auto it = landmarks_.begin(); it != landmarks_.end();) {
    const uint64_t id = it->first;
    WindowLandmark& l = it->second;
    const WindowNode* a = nodeOfFrame(l.anchor_frame);
    bool remove = a == nullptr || !(l.rho[0] > 0.0) || !std::isfinite(l.rho[0]) || 1.0 / l.rho[0] < vc.min_depth_m ||
                  1.0 / l.rho[0] > vc.max_depth_m;
    double sum = 0.0;
    int n = 0;
    if (!remove) {
      for (const auto& nj : nodes_) {
        if (nj.get() == a || !nj->frame || nj->t < a->t || nj->frame->features.count(id) == 0 ||
            l.outlier_frames.count(nj->frame->frame_id) > 0)
          continue;
        const ReprojectionMeasurement m = measurementOf(*a->frame, *nj->frame, id);
        const Eigen::Vector3d p_c = landmarkInCamera(a->pose.data(), nj->pose.data(), ext_.data(), l.rho[0], td_[0], m);
        const double err = reprojectionErrorPx(a->pose.data(), nj->pose.data(), ext_.data(), l.rho[0], td_[0], m, f).norm();
        if (!(p_c.z() >= vc.min_depth_m && p_c.z() <= vc.max_depth_m) || !(err <= vc.max_observation_error_px)) {
          l.outlier_frames.insert(nj->frame->frame_id);
          ++st->observations_culled;
          continue;
        }
        sum += err;
        sum2 += err * err;
        ++n;
        ++count;
      }
      // Too large a mean error, or every observation culled (nothing left that supports it).
      remove = n > 0 ? sum / n > vc.max_landmark_mean_error_px : !l.outlier_frames.empty();
    }
    if (remove) {
      st->landmarks_removed.push_back(id);
      it = landmarks_.erase(it);
    } else {
      ++it;
    }
  }
  st->reprojection_rms_px = count > 0 ? std::sqrt(sum2 / count) : 0.0;
}

bool GinsWindow::windowOverfull() const {
  if (nodes_.size() > static_cast<size_t>(config_.window_size)) return true;
  return camera_ && nodes_.size() >= 2 && keyframeCount() > static_cast<size_t>(camera_->config.window_keyframes);
}

std::set<uint64_t> GinsWindow::reanchorLandmarksOfOldest() {
  std::set<uint64_t> stay;
  const WindowNode& n0 = *nodes_[0];
  if (!n0.frame) return stay;
  for (auto& [id, l] : landmarks_) {
    if (l.anchor_frame != n0.frame->frame_id) continue;
    // The later keyframes with a valid observation: the first becomes the anchor if at least one more follows.
    // Observation frames neither become anchors nor count (one may be merged away at the next node).
    std::vector<const WindowNode*> seen;
    for (size_t j = 1; j < nodes_.size(); ++j) {
      const WindowNode& nj = *nodes_[j];
      if (nj.frame && !nj.frame->observation && nj.frame->features.count(id) > 0 &&
          l.outlier_frames.count(nj.frame->frame_id) == 0)
        seen.push_back(&nj);
    }
    const Eigen::Vector3d p_w = landmarkInWorld(l, id);
    bool moved = false;
    if (seen.size() >= 2 && p_w.allFinite()) {
      const Eigen::Vector3d p_c = cameraPose(*seen.front(), ext_).inverse() * p_w;
      if (p_c.z() >= camera_->config.min_depth_m && p_c.z() <= camera_->config.max_depth_m) {
        l.anchor_frame = seen.front()->frame->frame_id;
        l.rho[0] = 1.0 / p_c.z();
        moved = true;
      }
    }
    if (!moved) stay.insert(id);
  }
  return stay;
}

bool GinsWindow::removeObservationNode(size_t k) {
  if (k == 0 || k + 1 >= nodes_.size()) return false;
  const WindowNode& n = *nodes_[k];
  if (!n.frame || !n.frame->observation || n.gnss || n.at_rest) return false;
  // A block the marginalization prior keeps cannot go without marginalizing it: the node stays.
  const std::vector<double*>& kept = marg_.keptBlocks();
  for (const double* b : {n.pose.data(), n.sb.data(), n.scale.data()})
    if (std::find(kept.begin(), kept.end(), b) != kept.end()) return false;
  std::optional<Preintegration> merged = Preintegration::merge(*pre_[k - 1], *pre_[k]);
  if (!merged) return false;
  // Every other factor of the node is built from it when the problem is built (nodeFactors): the reprojection
  // factors targeting it, the preintegration and scale random walk on both sides (one merged interval now, whose
  // random walk σ √(Δt₁ + Δt₂) is the exact marginal of the two). It anchors no landmark.
  pre_[k - 1] = std::make_shared<Preintegration>(std::move(*merged));
  pre_.erase(pre_.begin() + static_cast<std::ptrdiff_t>(k));
  for (auto& [id, l] : landmarks_) l.outlier_frames.erase(n.frame->frame_id);
  nodes_.erase(nodes_.begin() + static_cast<std::ptrdiff_t>(k));
  ++observation_nodes_removed_;
  return true;
}

}  // namespace gvins
