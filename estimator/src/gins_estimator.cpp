#include "gvins/estimator/gins_estimator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/zero_velocity_detector.h"

namespace gvins {

namespace {
std::string sow(TimeNs t) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(6) << toWeekSow(t).sow;
  return o.str();
}
constexpr TimeNs kSecond = kNsPerSecond;
TimeNs roundToSecond(TimeNs t) { return ((t + kSecond / 2) / kSecond) * kSecond - (t + kSecond / 2 < 0 ? kSecond : 0); }
}  // namespace

GinsEstimator::GinsEstimator(const GinsConfig& config, std::optional<Geodetic> frame_origin)
    : config_(config), fixed_origin_(frame_origin ? frame_origin : config.origin), initializer_(config), window_(config),
      imu_(ImuBufferOptions{1.0 / config.imu_rate_hz, config.imu_max_gap_s, config.imu_gap_min_specific_force}),
      plausibility_(ImuRange{config.imu_gyro_range, config.imu_accel_range}) {
  config_.validate();
  ins_prev_.dt = 0.0;
  if (fixed_origin_) {
    frame_.emplace(*fixed_origin_);
    InsOptions o;
    o.earth_rotation = config_.earth_rotation;
    ins_mech_ = std::make_unique<InsMechanization>(*frame_, o);
  }
}

PreintegrationParams GinsEstimator::preintegrationParams(const Eigen::Vector3d& p_start, bool odometer) const {
  PreintegrationParams p;
  p.noise = config_.imu_noise;
  p.gravity_w = frame_->gravityW(p_start);
  p.earth_rate_w = config_.earth_rotation ? frame_->earthRateW() : Eigen::Vector3d::Zero();
  p.use_odometer = odometer;
  p.odometer = config_.odometer;
  p.gyro_errors = config_.estimate_gyro_errors;
  return p;
}

std::optional<GinsOutput> GinsEstimator::addImu(const ImuSample& s_in) {
  // A logger that wrote a record twice: the same skip the file readers make (doc/dataset_io.md), so a stream
  // in-process and the same log read from disk give the same estimate.
  if (last_imu_t_ && s_in.t == *last_imu_t_ && s_in.dtheta == last_imu_dtheta_ && s_in.dvel == last_imu_dvel_) {
    ++counters_.imu_duplicates_skipped;
    return std::nullopt;
  }
  if (last_imu_t_ && s_in.t <= *last_imu_t_)
    throw InputError("IMU record at SOW " + sow(s_in.t) + ": time does not increase (previous " +
                     sow(*last_imu_t_) + ")");
  if (!(s_in.dt > 0.0) || !std::isfinite(s_in.dt))
    throw InputError("IMU record at SOW " + sow(s_in.t) + ": dt must be positive and finite");
  const std::optional<TimeNs> prev_t = last_imu_t_;
  last_imu_t_ = s_in.t;
  last_imu_dtheta_ = s_in.dtheta;
  last_imu_dvel_ = s_in.dvel;
  ImuSample s = s_in;
  // The odometer (imu.txt column 8 or odometer.txt) influences nothing, the ZUPT included, unless enabled.
  if (!config_.odometer_enabled) {
    s.odometer_speed.reset();
  } else if (s.odometer_speed && !plausibleOdometerSpeed(*s.odometer_speed)) {
    s.odometer_speed.reset();  // an IMU record's own speed column (imu.txt column 8): implausible, not used
    ++counters_.odometer_rejected;
  } else if (!s.odometer_speed && last_odo_ && nsToSeconds(s.t - last_odo_->t) <= config_.odometer_max_age_s)
    s.odometer_speed = last_odo_->speed;
  // The interval the increments belong to: the time since the previous sample, or after a gap whose increments
  // are lost only the sample's own nominal interval (see gapCoveredBySample).
  const double nominal_dt = 1.0 / config_.imu_rate_hz;
  double interval = s.dt;
  if (prev_t) {
    interval = nsToSeconds(s.t - *prev_t);
    if (isImuGap(*prev_t, s.t, nominal_dt) &&
        !gapCoveredBySample(s, *prev_t, nominal_dt, config_.imu_gap_min_specific_force))
      interval = std::min(s.dt, nominal_dt);
  }
  bool rejected = false;
  const std::optional<ImuSample> checked = plausibility_.filter(s, interval, &rejected);
  if (rejected) ++counters_.imu_samples_rejected;
  if (!checked) return std::nullopt;  // implausible before any plausible sample: dropped
  imu_.push(*checked);
  bool restart = false;
  for (; gaps_seen_ < imu_.gaps().size(); ++gaps_seen_) {
    const ImuGap& gap = imu_.gaps()[gaps_seen_];
    ++counters_.imu_gaps;
    if (gap.increments_lost) {
      counters_.imu_lost_s += gap.lost_s;
      // Saturating: a glitched stamp may claim years of lost samples.
      const double lost = std::min(std::round(gap.lost_s * config_.imu_rate_hz), 1e9);
      counters_.imu_lost_samples = static_cast<int>(std::min(1e9, counters_.imu_lost_samples + lost));
    }
    if (!gap.bridged) {
      ++counters_.imu_gaps_not_bridged;
      restart = true;
    }
  }
  if (restart) {
    // Nothing ties the state before an unbridged gap to the data after it: start again from GNSS.
    if (initialized_) {
      ++counters_.reinitializations;
      reinitialize();
    } else {
      initializer_ = GinsInitializer(config_);
      init_queue_.clear();
      init_gnss_.clear();
    }
  }
  if (imu_.empty()) return std::nullopt;
  if (!initialized_) {
    // Keep a bounded history before initialization: one epoch interval, and for a start from rest everything
    // back to the last static epoch (at most init.max_backtrack_s before the heading epoch).
    const TimeNs keep = secondsToNs(config_.init_max_backtrack_s) + 3 * kSecond;
    if (imu_.endTime() - imu_.startTime() > keep + 2 * kSecond) imu_.discardBefore(imu_.endTime() - keep);
    processInitEpochs();
    if (!initialized_) return std::nullopt;
  }
  // Mechanize every buffered sample after the INS time (a bridged gap adds several).
  const std::optional<ImuInterval> iv = imu_.extract(ins_.t, imu_.endTime());
  if (iv) {
    ImuSample prev = ins_prev_;
    for (const ImuSample& x : iv->samples) {
      ins_ = ins_mech_->propagate(ins_, forMechanization(prev), forMechanization(x), ins_bias_);
      if (frontend_) ins_poses_.add(ins_);
      prev = x;
    }
    ins_prev_ = prev;
  }
  createDueNodes();
  if (!initialized_) return std::nullopt;  // re-initializing after a disagreement with GNSS
  GinsOutput out;
  out.nav = ins_;
  out.bias = ins_bias_;
  return out;
}

void GinsEstimator::addOdometer(const OdometerSample& s) {
  if (last_odo_t_ && s.t <= *last_odo_t_)
    throw InputError("odometer record at SOW " + sow(s.t) + ": time does not increase");
  last_odo_t_ = s.t;
  ++counters_.odometer_received;
  if (!plausibleOdometerSpeed(s.speed)) {
    ++counters_.odometer_rejected;  // the previous speed stays in use (within odometer.max_age_s)
    return;
  }
  last_odo_ = s;
}

bool GinsEstimator::plausibleOdometerSpeed(double speed) const {
  return std::isfinite(speed) && std::abs(speed) <= config_.odometer_max_speed;
}

void GinsEstimator::addGnss(const GnssFix& fix) {
  if (last_gnss_t_ && fix.t <= *last_gnss_t_)
    throw InputError("GNSS record at SOW " + sow(fix.t) + ": time does not increase (previous " +
                     sow(*last_gnss_t_) + ")");
  last_gnss_t_ = fix.t;
  ++counters_.gnss_received;
  if (!config_.gnss_enabled) return;  // switched off by the configuration: received, never used
  // Mode vins: GNSS sets up the w frame and the heading, then the camera and the IMU go on alone.
  if (config_.mode == EstimatorMode::kVins && initialized_ &&
      fix.t > init_t_ + secondsToNs(config_.visual.vins_gnss_s)) {
    ++counters_.gnss_unused_vins;
    return;
  }
  const bool finite = std::isfinite(fix.position.lat) && std::isfinite(fix.position.lon) &&
                      std::isfinite(fix.position.h) && fix.std_ned.allFinite();
  if (!finite) {
    ++counters_.gnss_rejected_not_finite;
    return;
  }
  if ((fix.std_ned.array() == 0.0).any() || (fix.std_ned.array() < 0.0).any()) {
    ++counters_.gnss_rejected_sigma_zero;
    return;
  }
  if ((fix.std_ned.array() > config_.gnss_max_std_m).any()) {
    ++counters_.gnss_rejected_std;
    return;
  }
  // A receiver's σ of 1e-10 (or a denormal) would give the factor an unbounded weight: floor it before use.
  Eigen::Vector3d std_ned = fix.std_ned;
  if ((std_ned.array() < config_.gnss_min_std_m).any()) {
    std_ned = std_ned.cwiseMax(config_.gnss_min_std_m);
    ++counters_.gnss_sigma_floored;
  }
  const TimeNs t_node = roundToSecond(fix.t);
  const double offset = nsToSeconds(t_node - fix.t);
  if (std::abs(offset) > config_.gnss_snap_s) {
    ++counters_.gnss_rejected_off_grid;
    return;
  }
  if (!frame_) {
    frame_.emplace(fix.position);
    InsOptions o;
    o.earth_rotation = config_.earth_rotation;
    ins_mech_ = std::make_unique<InsMechanization>(*frame_, o);
  }
  NodeGnss g;
  g.p_ant_w = frame_->toLocal(fix.position);
  g.std_w = std_ned;
  std::optional<Eigen::Vector3d> v_w;
  if (fix.velocity_ned) v_w = frame_->rotationWFromNed(g.p_ant_w) * *fix.velocity_ned;
  if (offset != 0.0) {
    // Snapped to the integer second: move along the current velocity and inflate σ (as IC-GVINS does).
    const Eigen::Vector3d v = initialized_ ? ins_.v_w_b : v_w.value_or(Eigen::Vector3d::Zero());
    g.p_ant_w += v * offset;
    g.std_w *= 1.2;
  }
  if (!initialized_) {
    init_queue_[t_node] = InitEpoch{g, v_w};
    processInitEpochs();
    return;
  }
  if (t_node < next_node_t_) {
    ++counters_.gnss_rejected_late;
    return;
  }
  if (!passesOutlierGate(t_node, g)) {
    ++counters_.gnss_rejected_outlier;
    return;
  }
  pending_gnss_[t_node] = g;
  createDueNodes();
}

void GinsEstimator::processInitEpochs() {
  while (!initialized_ && !init_queue_.empty() && !imu_.empty() && imu_.endTime() >= init_queue_.begin()->first) {
    const TimeNs t_node = init_queue_.begin()->first;
    const InitEpoch e = init_queue_.begin()->second;
    init_queue_.erase(init_queue_.begin());
    const std::optional<GinsInitialState> init =
        initializer_.addEpoch(t_node, e.gnss.p_ant_w, e.gnss.std_w, e.v_w, *frame_, imu_);
    if (initializer_.lastFixRejected()) {
      ++counters_.gnss_rejected_outlier;
      continue;
    }
    if (initializer_.restarted()) init_gnss_.clear();  // the fixes before this one are no longer trusted
    init_gnss_[t_node] = e.gnss;
    const TimeNs keep = secondsToNs(config_.init_max_backtrack_s) + 2 * kSecond;
    init_gnss_.erase(init_gnss_.begin(), init_gnss_.lower_bound(t_node - keep));
    if (!init) continue;
    // The first node is at t_node, or at the last static epoch before it: then the fixes seen since become
    // the GNSS of the nodes created (and optimized one by one) up to the newest IMU sample.
    const TimeNs t0 = init->state.t;
    const auto it0 = init_gnss_.find(t0);
    GVINS_ASSERT(it0 != init_gnss_.end(), "initial node at an epoch without a stored fix");
    window_.start(t0, init->state, init->bias, init->prior, it0->second);
    // Mode vins's GNSS period runs from here, the epoch that gave the heading, not from t0: a start from rest
    // puts t0 at the last static epoch, up to init.max_backtrack_s earlier, and counted from there the period
    // could end before the vehicle had moved far enough to pin the heading (ci_corridor_tunnel_world seed 15:
    // GNSS float, the heading epoch 7 s after t0, no fix used after it, yaw off by 30 degrees).
    init_t_ = t_node;
    last_fix_second_ = t0;
    initialized_ = true;
    ++counters_.gnss_used;
    ++counters_.nodes;
    next_node_t_ = t0 + kSecond;
    for (auto it = std::next(it0); it != init_gnss_.end(); ++it) pending_gnss_[it->first] = it->second;
    // Fixes received but not yet reached by the IMU data become node GNSS too.
    for (const auto& [t, q] : init_queue_) pending_gnss_[t] = q.gnss;
    init_gnss_.clear();
    init_queue_.clear();
    ins_prev_.dt = 0.0;
    disagreeing_fixes_ = 0;
    remechanizeFrom(init->state, init->bias);
    imu_.discardBefore(t0);
    createDueNodes();
  }
}

void GinsEstimator::reinitialize() {
  initialized_ = false;
  window_ = GinsWindow(config_);
  if (camera_setup_) window_.enableCamera(*camera_setup_);
  frames_.clear();
  ins_poses_.clear();
  GinsConfig restart = config_;
  restart.init_min_static_s = 0.0;  // the vehicle may well be moving now
  initializer_ = GinsInitializer(restart);
  init_queue_.clear();
  init_gnss_.clear();
  // Fixes not yet attached to a node and still covered by the IMU buffer go to the initializer.
  for (const auto& [t, g] : pending_gnss_) {
    if (imu_.empty() || t < imu_.startTime()) continue;
    init_queue_[t] = InitEpoch{g, std::nullopt};
  }
  pending_gnss_.clear();
  last_interval_static_ = false;
  previous_interval_static_ = false;
  last_interval_across_gap_ = false;
  disagreeing_fixes_ = 0;
  ins_prev_.dt = 0.0;
  last_fix_second_.reset();
}

bool GinsEstimator::disagreesWithGnss(const NodeGnss& g) const {
  const WindowNode& n = window_.newest();
  const NavState x = n.nav();
  const Eigen::Vector3d r = x.p_w_b + x.q_w_b * config_.gnss_lever_b - g.p_ant_w;
  const Eigen::Vector3d sigma = g.std_reported.value_or(g.std_w);
  const double chi2 = r.cwiseQuotient(sigma).squaredNorm();
  return chi2 > config_.chi2_threshold * config_.reinit_chi2_factor && r.norm() > config_.reinit_min_error_m;
}

bool GinsEstimator::passesOutlierGate(TimeNs t_node, const NodeGnss& g) {
  const GnssPoint fix{t_node, g.p_ant_w, g.std_w};
  // Consecutive-fix test against the fixes received before, accepted or not: after a refused outlier the next
  // fix is judged by the INS, and two consistent fixes in a row support a third even when the INS is off (after
  // an outage or an IMU fault), so the gate never locks GNSS out for good.
  const std::optional<double> chi2_neighbours =
      consecutiveFixChi2(recent_gnss_, fix, config_.gnss_outlier_max_accel_m_per_s2);
  recent_gnss_.push_back(fix);
  while (recent_gnss_.size() > 2) recent_gnss_.pop_front();
  if (!config_.gnss_outlier_rejection) return true;
  if (chi2_neighbours && *chi2_neighbours <= config_.gnss_outlier_chi2) return true;
  // INS prediction of the antenna at the node time (the INS is at the newest IMU sample, within a sample of it).
  const double dt = nsToSeconds(t_node - ins_.t);
  const Eigen::Vector3d p_pred = ins_.p_w_b + ins_.v_w_b * dt + ins_.q_w_b * config_.gnss_lever_b;
  return predictionChi2(fix, p_pred, config_.gnss_outlier_prediction_std_m) <= config_.gnss_outlier_chi2;
}

void GinsEstimator::createDueNodes() {
  processFrames(next_node_t_);
  while (initialized_ && !imu_.empty() && imu_.endTime() >= next_node_t_) {
    const auto fix = pending_gnss_.find(next_node_t_);
    const bool has_gnss = fix != pending_gnss_.end();
    const TimeNs latency = secondsToNs(config_.node_latency_s);
    if (!has_gnss && imu_.endTime() < next_node_t_ + latency) break;
    if (frontend_) {
      // No two nodes closer than node_min_spacing_s around a second: two nodes a few milliseconds apart make the
      // preintegration between them all but rigid (position information ~1e18 /m² over 4 ms), and the
      // marginalization's Schur complement then loses the small information of the unobservable directions to
      // rounding (on ci_camera mode vins one marginalization cut the newest node's east σ from 0.23 m to 0.013 m
      // at the same estimate). The frames exposed up to min(node_min_spacing_s, node_latency_s) after the second
      // are processed first to know; looking no further ahead than the latency keeps them from waiting longer for
      // the decision than they do for the latency.
      const TimeNs spacing = secondsToNs(config_.node_min_spacing_s);
      const TimeNs ahead = std::min(spacing, latency);
      if (has_gnss) {
        // A fix within the spacing of a keyframe goes to that keyframe, as IC-GVINS attaches it (MINMUM_SYNC_
        // INTERVAL, 25 ms); before, a keyframe at the second itself found the second's node there and was dropped.
        // Looking ahead only while the fixes are continuous: the first fix after seconds without one can carry a
        // large correction (an outage's drift: ci_darkness 0.5 m), and waiting for the frames within `ahead`
        // would leave up to 25 ms of output uncorrected (horizontal RMS 0.016 -> 0.037 m on its seed 1); that
        // fix goes to a keyframe just before the second, else to a node of its own at once, and a keyframe within
        // the spacing after that node is dropped (frameMakesNode), once per gap.
        const bool continuous = last_fix_second_ && *last_fix_second_ == next_node_t_ - kSecond;
        const TimeNs look = continuous ? ahead : 0;
        if (imu_.endTime() < next_node_t_ + look) break;  // the frames within `look` need the IMU there
        const NodeGnss g = fix->second;
        pending_gnss_.erase(pending_gnss_.begin(), std::next(fix));
        last_fix_second_ = next_node_t_;
        if (!placeFixNearCameraNode(next_node_t_, g, look)) createNode(next_node_t_, nullptr, g);
        if (!initialized_) break;
        next_node_t_ += kSecond;
        processFrames(next_node_t_);
        continue;
      }
      // A second without a fix needs no node of its own when a camera node lies within the spacing before it or
      // among the frames exposed within `ahead` after it. A larger spacing (0.49 s: every second the camera's
      // nodes cover) makes mode vins's window leaner and faster (ci_camera seed 11: 18 -> 11 nodes, FGO median
      // 11.8 -> 7.9 ms) but drifted more on the full-length open field (doc/visual_estimator.md, "Seconds the
      // camera covers").
      processFrames(next_node_t_ + ahead);
      if (!initialized_) break;
      if (window_.newest().t > next_node_t_ - spacing) {
        ++counters_.second_nodes_skipped;
        next_node_t_ += kSecond;
        processFrames(next_node_t_);
        continue;
      }
    }
    createSecondNode(next_node_t_);
    next_node_t_ += kSecond;
    processFrames(next_node_t_);
  }
}

bool GinsEstimator::placeFixNearCameraNode(TimeNs t, const NodeGnss& g, TimeNs ahead) {
  const TimeNs spacing = secondsToNs(config_.node_min_spacing_s);
  const WindowNode& newest = window_.newest();
  // An observation-frame node is merged away after its optimization and would take the fix with it; one just
  // before t is merged when the second's node is appended, so the pair does not last.
  if (newest.t > t - spacing && newest.frame && !newest.frame->observation && !newest.gnss) {
    window_.mutableNode(window_.size() - 1).gnss = fixAtNodeTime(g, t, newest.t);
    ++counters_.gnss_used;
    ++counters_.gnss_attached;
    optimizeAndFeedBack(window_.newest().gnss, t);
    return true;
  }
  while (frontend_ && initialized_ && !frames_.empty()) {
    const TimeNs t_imu = frames_.front().t + td_ns_;
    if (t_imu >= t + ahead || imu_.endTime() < t_imu) break;
    const ImageFrame frame = frames_.front();
    frames_.pop_front();
    // createDueNodes processed every frame before t (td has not moved since), so this one is at or after t.
    GVINS_ASSERT(t_imu >= t, "a frame before the second left for the look-ahead");
    const FrameResult r = trackFrame(frame);
    if (!frameMakesNode(r, t_imu)) continue;
    if (r.type == FrameType::kKeyframe) {
      ++counters_.gnss_attached;
      createNode(t_imu, &r, fixAtNodeTime(g, t, t_imu), t);
      return true;
    }
    // An observation frame within the spacing after the second: the second's node first, then the frame's; the
    // frame's node is merged away after its one optimization, so the near pair lasts for one solve only. One at
    // the second itself has no node (no two nodes at one time), as before.
    createNode(t, nullptr, g);
    if (!initialized_) return true;
    if (t_imu > window_.newest().t)
      createNode(t_imu, &r, std::nullopt);
    else
      ++counters_.keyframes_dropped;
    return true;
  }
  return false;
}

NodeGnss GinsEstimator::fixAtNodeTime(const NodeGnss& g, TimeNs t_fix, TimeNs t_node) const {
  NodeGnss moved = g;
  if (t_node == t_fix) return moved;
  moved.p_ant_w += ins_.v_w_b * nsToSeconds(t_node - t_fix);
  moved.std_w *= 1.2;
  return moved;
}

void GinsEstimator::createSecondNode(TimeNs t) {
  std::optional<NodeGnss> g;
  if (auto it = pending_gnss_.find(t); it != pending_gnss_.end()) g = it->second;
  pending_gnss_.erase(pending_gnss_.begin(), pending_gnss_.upper_bound(t));
  createNode(t, nullptr, g);
}

bool GinsEstimator::intervalAtRest(const ImuInterval& iv, const WindowNode& last, const std::optional<NodeGnss>& g,
                                   TimeNs t) const {
  // Static by the IMU test, and not moving by GNSS (fixes at both ends), by the camera (the tracked features stood
  // still) or by the odometer.
  ZeroVelocityOptions zopt;
  zopt.gyro_std_threshold = config_.zero_velocity_gyro_std;
  zopt.accel_std_threshold = config_.zero_velocity_accel_std;
  if (!detectZeroVelocity(iv.samples, zopt).is_static) return false;
  const double dt = nsToSeconds(t - last.t);
  if (g && last.gnss && (g->p_ant_w - last.gnss->p_ant_w).head<2>().norm() / dt < config_.zupt_still_speed)
    return true;
  if (frontend_) {
    // The newest frame within 0.3 s of t (a camera that stopped delivering says nothing), 20 common features.
    const std::optional<double> moved_px =
        image_stillness_.displacementQuantilePx(last.t, t, config_.zupt_still_quantile, 0.3, 20);
    if (moved_px && *moved_px < config_.zupt_still_pixels) return true;
  }
  if (iv.samples.empty()) return false;
  for (const ImuSample& s : iv.samples)
    if (!s.odometer_speed || std::abs(*s.odometer_speed) > config_.zupt_still_speed) return false;
  return true;
}

void GinsEstimator::createNode(TimeNs t, const FrameResult* frame, std::optional<NodeGnss> g,
                               std::optional<TimeNs> g_second) {
  const WindowNode& last = window_.newest();
  const std::optional<ImuInterval> iv = imu_.extract(last.t, t);
  GVINS_ASSERT(iv.has_value(), "IMU buffer does not cover the node interval");
  bool odo = config_.odometer_enabled;
  for (const ImuSample& s : iv->samples)
    if (!s.odometer_speed) odo = false;  // without speed over the whole interval the term is left out
  auto pre = std::make_shared<Preintegration>(preintegrationParams(last.nav().p_w_b, odo), last.nav(), last.bias(),
                                              window_.odoScale(), iv->previous.dt > 0.0 ? &iv->previous : nullptr,
                                              window_.gyroErrors());
  for (const ImuSample& s : iv->samples) pre->integrate(s, s.odometer_speed);
  // An interval across a bridged IMU gap is de-weighted by what the bridge does not know (see gapUncertainty).
  const bool across_gap = addGapUncertainty(pre.get(), last.t, t);
  // Unmodelled gyro scale factor and misalignment: a rotation error proportional to the interval's rotation.
  const ImuNoiseModel& noise = config_.imu_noise;
  const double k2 = noise.gyro_scale_std * noise.gyro_scale_std + noise.gyro_misalignment_std * noise.gyro_misalignment_std;
  if (k2 > 0.0 && !config_.estimate_gyro_errors) {
    const double angle = so3Log(pre->deltaQ().toRotationMatrix()).norm();
    pre->addUncertainty(0.0, 0.0, k2 * angle * angle);
  }
  const bool observation = frame != nullptr && frame->type == FrameType::kObservation;
  GVINS_ASSERT(!(observation && g), "a fix on an observation-frame node would be merged away with it");
  if (frame != nullptr) ++(observation ? counters_.observation_nodes : counters_.keyframes);
  if (g)
    ++counters_.gnss_used;
  else if (frame == nullptr)
    ++counters_.nodes_without_gnss;
  const bool interval_static = config_.zupt_enabled && !across_gap && intervalAtRest(*iv, last, g, t);
  // The node between two static intervals is at rest (a static interval alone may hold a motion onset or the
  // end of a deceleration at one of its ends). Marked before the next node is appended: addNode does not merge
  // away an observation-frame node at rest.
  if (interval_static && last_interval_static_) window_.markAtRest(window_.size() - 1);
  const bool merged = window_.addNode(pre, g);
  bool newest_static = interval_static;
  if (merged) {
    ++counters_.observation_nodes_removed;
    // The observation node's two intervals are one now, tested as one: a part shorter than the static test's
    // minimum of samples (an observation frame a few ms after a GNSS second) never passes alone, and would
    // otherwise cost the nodes on both sides their ZUPT for the whole stop. The node before it, between a static
    // interval and this one, is at rest after all.
    const size_t before = window_.size() - 2;
    ImuInterval whole;
    whole.samples = window_.interval(before).samples();
    newest_static = config_.zupt_enabled && !across_gap && !last_interval_across_gap_ &&
                    intervalAtRest(whole, window_.node(before), g, t);
    if (newest_static && previous_interval_static_) window_.markAtRest(before);
  } else {
    previous_interval_static_ = last_interval_static_;
  }
  if (frame != nullptr) {
    NodeFrame nf;
    nf.frame_id = frame->frame_id;
    nf.td_s = nsToSeconds(td_ns_);
    nf.observation = observation;
    for (const FeatureObservation& o : frame->observations) nf.features[o.id] = FeatureMeasurement{o.bearing, o.velocity};
    std::vector<std::pair<uint64_t, Eigen::Vector3d>> born;
    born.reserve(frame->new_landmarks.size());
    for (const LandmarkInit& l : frame->new_landmarks) born.emplace_back(l.id, l.p_w);
    window_.attachFrame(std::move(nf), born);
  }
  last_interval_static_ = newest_static;
  last_interval_across_gap_ = across_gap || (merged && last_interval_across_gap_);
  ++counters_.nodes;
  if (frame == nullptr) g_second = t;
  optimizeAndFeedBack(g, g_second);
  imu_.discardBefore(t);
}

void GinsEstimator::optimizeAndFeedBack(const std::optional<NodeGnss>& g, std::optional<TimeNs> second) {
  OptimizationStats st = window_.optimize();
  st.gnss_second = second;
  ++counters_.optimizations;
  counters_.gnss_downweighted += st.gnss_downweighted;
  const WindowNode& newest = window_.newest();
  if (on_optimization) on_optimization(st, newest);
  // Feedback: the newest node state into the INS, re-mechanized to the newest IMU sample.
  remechanizeFrom(newest.nav(), newest.bias());
  if (frontend_) feedBackToFrontend(st);
  // Persistent disagreement with GNSS (a corrupted increment that got through, a bad start): the window cannot
  // recover on its own, because the chi-square test keeps down-weighting the fixes that would correct it.
  if (config_.reinit_enabled && g) {
    disagreeing_fixes_ = disagreesWithGnss(*g) ? disagreeing_fixes_ + 1 : 0;
    if (disagreeing_fixes_ >= config_.reinit_fixes) {
      ++counters_.reinitializations;
      ++counters_.reinit_gnss_disagreement;
      reinitialize();
    }
  }
}

bool GinsEstimator::addGapUncertainty(Preintegration* pre, TimeNs t0, TimeNs t1) const {
  bool across = false;
  const double g = pre->params().gravity_w.norm();
  const double sf = config_.imu_gap_accel_std, sw = config_.imu_gap_gyro_std;
  const std::vector<ImuGap>& gaps = imu_.gaps();
  for (auto it = gaps.rbegin(); it != gaps.rend() && it->t_end > t0; ++it) {
    if (!it->bridged || it->t_begin >= t1) continue;
    across = true;
    // The part of the gap's hole (lost) or of the whole gap (covered) inside (t0, t1].
    const TimeNs hole_end = it->increments_lost ? it->t_begin + secondsToNs(it->lost_s) : it->t_end;
    const double T = nsToSeconds(std::min(hole_end, t1) - std::max(it->t_begin, t0));
    if (T <= 0.0) continue;
    const double after = nsToSeconds(t1 - std::min(hole_end, t1));  // time from the hole's end to t1
    // Lost: the bridged line misses the specific force by σ_f and the rate by σ_w over T; the rotation error
    // tilts gravity into the velocity. Errors taken as fully correlated (σ add), the velocity error carried to t1.
    double s_th = sw * T;
    double s_v = sf * T + g * sw * T * T / 2.0;
    double s_p = sf * T * T / 2.0 + g * sw * T * T * T / 6.0 + s_v * after;
    if (!it->increments_lost) {
      // Covered: the totals over the gap are measured, only their distribution inside it is not.
      s_th *= 0.25;
      s_v *= 0.25;
      s_p *= 0.25;
    }
    pre->addUncertainty(s_p * s_p, s_v * s_v, s_th * s_th);
  }
  return across;
}

void GinsEstimator::enableCamera(const CameraModel& camera, const Eigen::Isometry3d& T_b_c, double td_s,
                                 const FrontendConfig& frontend) {
  GVINS_ASSERT(!initialized_ && !last_imu_t_, "enableCamera after the first measurement");
  if (config_.mode == EstimatorMode::kGins) return;  // mode gins ignores the camera
  config_.visual.validate("estimator.visual");
  td_ns_ = secondsToNs(td_s);
  FrontendConfig resolved = frontend;
  // Without GNSS the window's corrections at each solve are large, and a triangulation with the INS poses recorded
  // before and after them admits no landmark: the window starves and diverges (open_sky_loop_world, ATE 2094 m; with
  // the back-end's poses 38 m). With GNSS the corrections are small, and closing the loop estimate -> admitted
  // landmarks -> estimate let the camera outvote the fixed RTK solution for 40 s on campus_1535_world seed 2 (ATE
  // 0.043 -> 0.107 m; doc/visual_estimator.md, "Starving windows").
  if (!resolved.keyframe.use_backend_poses) resolved.keyframe.use_backend_poses = config_.mode == EstimatorMode::kVins;
  // Without GNSS the lag of LK tracks along the image flow reads as a scale error that nothing corrects; the
  // affine refinement against each track's reference patch takes it out (RefineConfig::enabled).
  if (!resolved.refine.enabled) resolved.refine.enabled = config_.mode == EstimatorMode::kVins;
  frontend_ = std::make_unique<VisualFrontend>(resolved, camera, T_b_c, td_ns_);
  WindowCameraSetup setup;
  setup.config = config_.visual;
  setup.T_b_c = T_b_c;
  setup.td_s = td_s;
  setup.focal_px = 0.5 * (camera.intrinsics().fx + camera.intrinsics().fy);
  camera_setup_ = setup;
  window_.enableCamera(setup);
}

void GinsEstimator::addImage(const ImageFrame& frame) {
  if (!frontend_) return;
  ++counters_.frames_received;
  if (!initialized_) {
    ++counters_.frames_before_init;  // no pose prior yet: IC-GVINS also starts vision after the GNSS/INS init
    return;
  }
  if (!frames_.empty() && frame.t <= frames_.back().t)
    throw InputError("camera frame at SOW " + sow(frame.t) + ": time does not increase");
  frames_.push_back(frame);
  processFrames(next_node_t_);
}

void GinsEstimator::processFrames(TimeNs before) {
  while (frontend_ && initialized_ && !frames_.empty()) {
    const TimeNs t_imu = frames_.front().t + td_ns_;
    if (imu_.empty() || imu_.endTime() < t_imu) break;  // the INS has not reached the exposure yet
    if (t_imu >= before) break;                         // the GNSS-second node before it comes first
    const ImageFrame frame = frames_.front();
    frames_.pop_front();
    processFrame(frame);
    if (!initialized_) break;  // the optimization re-initialized the estimator
  }
}

void GinsEstimator::processFrame(const ImageFrame& frame) {
  const FrameResult r = trackFrame(frame);
  const TimeNs t = frame.t + td_ns_;
  if (frameMakesNode(r, t)) createNode(t, &r, std::nullopt);
}

FrameResult GinsEstimator::trackFrame(const ImageFrame& frame) {
  FrameResult r = frontend_->processFrame(frame, ins_poses_);
  ++counters_.frames_processed;
  if (on_frame) on_frame(r);
  if (r.observations.size() < kFewFeatures) ++counters_.frames_few_features;
  image_stillness_.addFrame(frame.t + td_ns_, r.observations);
  if (r.type == FrameType::kObservation) ++counters_.observation_frames;
  return r;
}

bool GinsEstimator::frameMakesNode(const FrameResult& r, TimeNs t) {
  // Keyframes and observation frames with a pose become nodes; an observation-frame node is merged away again
  // after its optimization (GinsWindow::addNode).
  if ((r.type != FrameType::kKeyframe && r.type != FrameType::kObservation) || !r.has_pose) return false;
  const WindowNode& newest = window_.newest();
  // Not at or before the newest node, and not within node_min_spacing_s after a second's node (a fix after a
  // gap gets its node at once, without looking ahead for a keyframe: createDueNodes): a node milliseconds after
  // another makes the near-rigid pair the spacing rule is there to avoid (corridor_tunnel_camera, the first fix
  // after its tunnel: position ANEES 3.6 -> 9.3 over 10 seeds with the pair kept).
  if (t <= newest.t || (!newest.frame && t - newest.t < secondsToNs(config_.node_min_spacing_s))) {
    ++counters_.keyframes_dropped;
    return false;
  }
  return true;
}

void GinsEstimator::feedBackToFrontend(const OptimizationStats& st) {
  for (uint64_t id : st.landmarks_removed) frontend_->removeFeature(id);
  for (uint64_t id : st.landmarks_marginalized) frontend_->removeFeature(id);
  if (!initialized_) return;
  for (const auto& [id, p_w] : window_.landmarkPositions()) frontend_->updateLandmark(id, p_w);
  if (window_.estimatingCalibration()) {
    frontend_->setExtrinsic(window_.extrinsic());
    td_ns_ = secondsToNs(window_.timeOffset());
    frontend_->setTimeOffset(td_ns_);
  }
  if (frontend_->config().keyframe.use_backend_poses.value_or(false)) {  // resolved by enableCamera
    std::vector<std::pair<uint64_t, Eigen::Isometry3d>> poses;
    for (size_t i = 0; i < window_.size(); ++i) {
      const WindowNode& n = window_.node(i);
      if (!n.frame) continue;
      poses.emplace_back(n.frame->frame_id, n.nav().pose());
    }
    frontend_->correctPoses(std::move(poses));
  }
}

ImuSample GinsEstimator::forMechanization(const ImuSample& x) const {
  if (!config_.estimate_gyro_errors || !(x.dt > 0.0)) return x;
  ImuSample y = x;
  const Eigen::Vector3d bias_part = x.dt * ins_bias_.gyro;
  y.dtheta = (Eigen::Matrix3d::Identity() - gyroErrorMatrix(window_.gyroErrors())) * (x.dtheta - bias_part) + bias_part;
  return y;
}

void GinsEstimator::remechanizeFrom(const NavState& s, const ImuBias& b) {
  ins_ = s;
  ins_bias_ = b;
  const std::optional<ImuInterval> iv = imu_.empty() || imu_.endTime() <= s.t
                                            ? std::nullopt
                                            : imu_.extract(s.t, imu_.endTime());
  ImuSample prev;
  prev.dt = 0.0;
  if (iv) {
    prev = iv->previous;
    for (const ImuSample& x : iv->samples) {
      ins_ = ins_mech_->propagate(ins_, forMechanization(prev), forMechanization(x), ins_bias_);
      prev = x;
    }
    if (frontend_) ins_poses_.add(ins_);  // replaces the pose of the newest sample with the corrected one
  } else if (!imu_.empty()) {
    // Node at the newest IMU time: the sample ending there is the coning reference.
    prev = imu_.samples().back();
  }
  ins_prev_ = prev;
}

}  // namespace gvins
