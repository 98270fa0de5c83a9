#include "gvins/tools/gins_run_scorer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/common/units.h"
#include "gvins/tools/absolute_errors.h"
#include "gvins/tools/pose_nees.h"
#include "gvins/tools/trajectory_alignment.h"

namespace gvins::tools {

GinsRunScorer::GinsRunScorer(const sim::Simulator& sim, double skip_s, EstimatorMode mode)
    : sim_(sim), skip_until_(sim.scenario().start_time + secondsToNs(skip_s)) {
  if (mode == EstimatorMode::kVins) aligned_poses_ = std::make_unique<PosePairSpill>();
  camera_ = trueCameraCalibration(sim);
  const RelativeErrorOptions relative;  // the options scoreGinsRun's evaluation uses
  for (double d : kRelativeDistancesM) finders_.emplace_back(d, relative.max_diff_ratio * d);
  f_.rte_percent.fill(std::numeric_limits<double>::quiet_NaN());
  f_.rre_deg.fill(std::numeric_limits<double>::quiet_NaN());
}

void GinsRunScorer::addPose(const StampedPose& pose) {
  const Scored p{truthPoseAt(sim_, pose.t), pose};
  if (table_ != nullptr) table_->addPose(p.truth, p.est);
  if (first_) {
    first_ = false;
    // outagesInside: an outage counts if it starts at or after the first pose and before the end of the truth
    // (and before the last pose: decided in score()); its duration clipped to the truth.
    const sim::Scenario& sc = sim_.scenario();
    const TimeNs end = sim_.truth().endTime();
    for (const sim::TimeWindow& w : sc.gnss.outages) {
      const TimeNs start = sc.start_time + secondsToNs(w.start);
      if (start < pose.t || start >= end) continue;
      const TimeNs duration = std::min(secondsToNs(w.length), end - start);
      Outage o{start, start + duration, {}};
      o.drift.interval = {start, duration};
      outages_.push_back(o);
    }
  }
  if (pending_) score(*pending_, false);
  pending_ = p;
}

void GinsRunScorer::score(const Scored& p, bool last) {
  const TimeNs t = p.est.t;
  const double e = (p.est.p - p.truth.p).norm();
  // A NaN compares false with everything: the finite flag, not the maximum, reports it.
  if (!std::isfinite(e) || !p.est.q.coeffs().allFinite()) finite_ = false;
  else max_position_error_m_ = std::max(max_position_error_m_, e);
  // The outages this pose lies in; the last pose does not open one (outagesInside: start before the last pose).
  bool in_outage = false;
  for (Outage& o : outages_) {
    if (t < o.start || t > o.end || (last && o.start == t)) continue;
    in_outage = true;
    // outageDrift's rules: the first largest error and its time, the last error.
    OutageDrift& d = o.drift;
    const double h = horizontalError(p.truth, p.est);
    if (d.n == 0 || h > d.max_horizontal_m) {
      d.max_horizontal_m = h;
      d.t_max = t;
    }
    d.final_horizontal_m = h;
    ++d.n;
  }
  if (t < skip_until_) return;
  addRelative(p);
  if (in_outage) return;
  horizontal_.add(horizontalError(p.truth, p.est));
  // The attitude components are unaligned in every mode (scoreGinsRun), and so are ATE and ARE but in mode vins,
  // whose pairs wait in the spill for the alignment over all of them: the identity transform, applied as
  // evaluateTrajectories applies it.
  const StampedPose unaligned = Sim3Transform{}.apply(p.est);
  if (aligned_poses_) {
    aligned_poses_->add(p.truth, p.est);
  } else {
    ate_.add(translationError(p.truth, unaligned));
    are_.add(rotationErrorDeg(p.truth, unaligned));
  }
  const Eigen::Vector3d rpy = attitudeAxisError(p.truth, unaligned);
  roll_.add(rpy.x());
  pitch_.add(rpy.y());
  yaw_.add(rpy.z());
}

void GinsRunScorer::addRelative(const Scored& p) {
  // cumulativeDistances along the truth of the poses after skip_s.
  if (after_skip_ > 0) path_m_ += (p.truth.p - window_.back().truth.p).norm();
  window_.push_back(p);
  ++after_skip_;
  std::size_t first_needed = after_skip_;
  for (std::size_t k = 0; k < finders_.size(); ++k) {
    settled_.clear();
    finders_[k].add(path_m_, &settled_);
    scoreSettledPairs(k);
    first_needed = std::min(first_needed, finders_[k].firstNeeded());
  }
  // Keep the newest pose whatever the finders say: the next pose's path length starts from it.
  first_needed = std::min(first_needed, after_skip_ - 1);
  while (window_base_ < first_needed) {
    window_.pop_front();
    ++window_base_;
  }
}

void GinsRunScorer::scoreSettledPairs(std::size_t k) {
  for (const IndexPair& pr : settled_) {
    const Scored& a = window_[pr.i - window_base_];
    const Scored& b = window_[pr.j - window_base_];
    const RelativePairError e = relativePairError(a.truth, b.truth, a.est, b.est, 1.0, kRelativeDistancesM[k]);
    rte_[k].add(e.trans_percent);
    rre_[k].add(e.rot_deg);
    if (table_ != nullptr) table_->addPair(k, e);
  }
}

void GinsRunScorer::recordTableInto(StreamedEvaluation* table) {
  GVINS_ASSERT(skip_until_ == sim_.scenario().start_time && first_, "the table covers every pose from the first");
  GVINS_ASSERT(!aligned_poses_, "the table's errors are unaligned");
  GVINS_ASSERT(table->distances() == std::vector<double>(kRelativeDistancesM.begin(), kRelativeDistancesM.end()),
               "the table's relative distances are the scorer's");
  table_ = table;
}

void GinsRunScorer::addOptimization(const OptimizationStats& st, const NavState& node) {
  if (!node.p_w_b.allFinite() || !node.v_w_b.allFinite() || !node.q_w_b.coeffs().allFinite()) finite_ = false;
  scoreOptimization(st, node, sim_, camera_, &f_);
}

GinsSeedFigures GinsRunScorer::finish(GinsRunResult run) {
  GinsSeedFigures f = std::move(f_);
  f.run = std::move(run);
  TimeNs back = 0;
  if (pending_) {
    back = pending_->est.t;
    score(*pending_, true);
    pending_.reset();
  }
  for (std::size_t k = 0; k < finders_.size(); ++k) {
    settled_.clear();
    finders_[k].finish(&settled_);
    scoreSettledPairs(k);
  }
  window_.clear();
  f.finite = finite_;
  f.max_position_error_m = max_position_error_m_;
  if (aligned_poses_ && aligned_poses_->size() >= 2) {
    // evaluateTrajectories with posyaw over the scored poses: the transform, then the errors of the aligned poses.
    const Sim3Transform T = posYawAlignment(aligned_poses_->size(), [&](const auto& visit) {
      aligned_poses_->forEach([&](const StampedPose& truth, const StampedPose& est) { visit(est.p, truth.p); });
    });
    aligned_poses_->forEach([&](const StampedPose& truth, const StampedPose& est) {
      const StampedPose aligned = T.apply(est);
      ate_.add(translationError(truth, aligned));
      are_.add(rotationErrorDeg(truth, aligned));
    });
  }
  if (horizontal_.n() >= 2) {
    f.horiz_rms_m = horizontal_.rmse();
    f.roll_rms_deg = roll_.rmse();
    f.pitch_rms_deg = pitch_.rmse();
    f.yaw_rms_deg = yaw_.rmse();
    f.ate_m = ate_.rmse();
    f.are_deg = are_.rmse();
  }
  if (f.finite && after_skip_ >= 2) {
    const RelativeErrorOptions relative;
    for (std::size_t k = 0; k < kRelativeDistancesM.size(); ++k) {
      if (rte_[k].n() < relative.min_pairs) continue;  // too few pairs: no relative error at this distance
      f.rte_percent[k] = rte_[k].mean();
      f.rre_deg[k] = rre_[k].mean();
    }
  }
  // outageDrift over the outages inside the output, in scenario order.
  OutageReport drift;
  double sum_sq = 0.0;
  for (const Outage& o : outages_) {
    if (o.start >= back) continue;
    if (o.drift.n == 0) {
      throw InputError("outage " + std::to_string(drift.outages.size() + 1) +
                       ": no associated pose inside the outage interval");
    }
    sum_sq += o.drift.max_horizontal_m * o.drift.max_horizontal_m;
    drift.outages.push_back(o.drift);
  }
  if (!drift.outages.empty()) {
    drift.rms_max_horizontal_m = std::sqrt(sum_sq / static_cast<double>(drift.outages.size()));
    f.outage_drift_rms_m = drift.rms_max_horizontal_m;
    f.outages = static_cast<int>(drift.outages.size());
  }
  if (table_ != nullptr) table_->setOutages(std::move(drift));
  f.real_time_factor = f.run.wall_seconds > 0 ? f.run.data_seconds / f.run.wall_seconds : 0.0;
  return f;
}

}  // namespace gvins::tools
