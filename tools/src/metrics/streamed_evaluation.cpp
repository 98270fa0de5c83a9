#include "gvins/tools/streamed_evaluation.h"

#include <cmath>
#include <string>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/tools/trajectory_alignment.h"

namespace gvins::tools {

namespace {

// The statistics of `values`, whose memory is given back (the next series' statistics reuse it).
ErrorStatistics consume(std::deque<double>& values) {
  const ErrorStatistics s = computeStatisticsInPlace(values);
  std::deque<double>().swap(values);
  return s;
}

}  // namespace

StreamedEvaluation::StreamedEvaluation(std::vector<double> distances_m) {
  for (double d : distances_m) {
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--distances: distances must be positive");
    relative_.push_back({d, {}, {}});
  }
}

void StreamedEvaluation::addPose(const StampedPose& truth, const StampedPose& est) {
  ++poses_;
  // evaluateTrajectories: the absolute errors of the estimate after the alignment (none: the identity transform,
  // applied as it applies it), the horizontal and vertical ones of the estimate as it is.
  const StampedPose aligned = Sim3Transform{}.apply(est);
  ate_.push_back(translationError(truth, aligned));
  are_.push_back(rotationErrorDeg(truth, aligned));
  const Eigen::Vector3d rpy = attitudeAxisError(truth, aligned);
  roll_.push_back(rpy.x());
  pitch_.push_back(rpy.y());
  yaw_.push_back(rpy.z());
  horizontal_.push_back(horizontalError(truth, est));
  vertical_.push_back(verticalError(truth, est));
}

void StreamedEvaluation::addPair(std::size_t k, const RelativePairError& e) {
  GVINS_ASSERT(k < relative_.size(), "relative distance index out of range");
  // trans_percent is trans_m's image by relativeTranslationPercent: made again at the end, not kept.
  relative_[k].trans_m.push_back(e.trans_m);
  relative_[k].rot_deg.push_back(e.rot_deg);
}

std::vector<double> StreamedEvaluation::distances() const {
  std::vector<double> d;
  for (const Relative& r : relative_) d.push_back(r.distance_m);
  return d;
}

std::size_t StreamedEvaluation::heldValues() const {
  std::size_t n = ate_.size() + are_.size() + roll_.size() + pitch_.size() + yaw_.size() + horizontal_.size() +
                  vertical_.size();
  for (const Relative& r : relative_) n += r.trans_m.size() + r.rot_deg.size();
  return n;
}

EvalResult StreamedEvaluation::finish() {
  EvalResult r;
  r.n_truth = r.n_est = r.n_matched = poses_;
  r.alignment = AlignmentMode::kNone;
  if (poses_ < 2) {
    throw InputError("--est: only " + std::to_string(poses_) +
                     " poses associate with the truth (need 2; check the time stamps and --max-dt)");
  }
  r.ate_m = consume(ate_);
  r.are_deg = consume(are_);
  r.attitude.roll = consume(roll_);
  r.attitude.pitch = consume(pitch_);
  r.attitude.yaw = consume(yaw_);
  r.position_unaligned.horizontal = consume(horizontal_);
  r.position_unaligned.vertical = consume(vertical_);
  const RelativeErrorOptions options;
  for (Relative& rel : relative_) {
    RelativeErrorAtDistance out;
    out.distance_m = rel.distance_m;
    // relativeErrors: fewer than min_pairs pairs give no pair at all (zero statistics).
    if (rel.trans_m.size() < options.min_pairs) {
      rel.trans_m.clear();
      rel.rot_deg.clear();
    }
    std::deque<double> percent;
    for (double t : rel.trans_m) percent.push_back(relativeTranslationPercent(t, rel.distance_m));
    out.rte_percent = consume(percent);
    out.rre_deg = consume(rel.rot_deg);
    out.trans_stats_m = consume(rel.trans_m);
    r.relative.push_back(std::move(out));
  }
  r.outages = std::move(outages_);
  return r;
}

}  // namespace gvins::tools
