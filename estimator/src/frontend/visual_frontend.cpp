#include "gvins/estimator/frontend/visual_frontend.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>

#include "gvins/common/error.h"
#include "gvins/estimator/frontend/image_noise.h"

namespace gvins {

namespace {

/// CPU time of the calling thread: the per-stage figures stay meaningful on a loaded machine (wall time is
/// reported separately in total_wall_ms).
struct Clock {
  using time_point = double;  // ms
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
  }
};

double msSince(Clock::time_point start) { return Clock::now() - start; }

}  // namespace

VisualFrontend::VisualFrontend(const FrontendConfig& config, const CameraModel& camera,
                               const Eigen::Isometry3d& T_b_c, TimeNs td)
    : config_(config),
      camera_(camera),
      T_b_c_(T_b_c),
      td_(td),
      focal_px_(0.5 * (camera.intrinsics().fx + camera.intrinsics().fy)),
      detector_(config.detector),
      tracker_(config.tracker),
      selector_(config.keyframe),
      triangulator_(config.keyframe, focal_px_),
      refiner_(config.refine) {
  config_.validate();
  if (config_.tracker.use_clahe)
    clahe_ = cv::createCLAHE(config_.tracker.clahe_clip_limit,
                             cv::Size(config_.tracker.clahe_tile_px, config_.tracker.clahe_tile_px));
}

FrameResult VisualFrontend::processFrame(const ImageFrame& frame, const PoseSource& poses) {
  if (!frame.image) throw InputError(frame.path, 0, "image", "frame image not loaded");
  const GrayImage& img = *frame.image;
  if (img.width <= 0 || img.height <= 0 ||
      img.pixels.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height))
    throw InputError(frame.path, 0, "image", "pixel buffer does not match width x height");
  // Wraps the buffer without copying; processImage() never writes into its input.
  const cv::Mat gray(img.height, img.width, CV_8UC1, const_cast<uint8_t*>(img.pixels.data()));
  return processImage(frame.t, gray, poses);
}

bool VisualFrontend::histogramRejects(const cv::Mat& gray) {
  const double mean = cv::mean(gray)[0];
  if (reference_mean_intensity_ < 0.0 || skipped_in_row_ > 1) {
    // First frame, or more than one frame skipped in a row: the new brightness is the new normal.
    reference_mean_intensity_ = mean;
    skipped_in_row_ = 0;
    return false;
  }
  const double change = std::abs(mean - reference_mean_intensity_) / std::max(reference_mean_intensity_, 1.0);
  if (change > config_.tracker.histogram_change_ratio) {
    ++skipped_in_row_;
    return true;
  }
  reference_mean_intensity_ = mean;
  skipped_in_row_ = 0;
  return false;
}

FrameResult VisualFrontend::processImage(TimeNs t, const cv::Mat& gray, const PoseSource& poses) {
  GVINS_ASSERT(gray.type() == CV_8UC1, "front-end needs an 8-bit gray image");
  if (gray.cols != camera_.width() || gray.rows != camera_.height())
    throw InputError("image", 0, "size", "image size differs from the camera resolution");
  if (has_prev_ && t <= prev_t_) throw InputError("image", 0, "t", "image times must increase");
  const Clock::time_point start = Clock::now();
  const std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  FrameResult result;
  result.frame_id = next_frame_id_++;
  result.t = t;

  std::optional<Eigen::Isometry3d> T_w_c;
  if (const std::optional<Eigen::Isometry3d> T_w_b = poses.poseAt(t + td_)) T_w_c = *T_w_b * T_b_c_;
  result.has_pose = T_w_c.has_value();

  Clock::time_point stage = Clock::now();
  if (config_.tracker.check_histogram && histogramRejects(gray)) {
    result.skipped = true;
    result.timing.total_ms = msSince(start);
    return result;
  }
  cv::Mat image = gray;
  if (clahe_) clahe_->apply(gray, image);
  result.timing.preprocess_ms = msSince(stage);

  stage = Clock::now();
  const ImagePyramid pyramid = tracker_.buildPyramid(image);
  result.timing.pyramid_ms = msSince(stage);

  // The refiner's tests look past the pixel noise, which auto-exposure's gain raises in the dark.
  noise_sigma_ =
      config_.refine.on() && config_.refine.account_for_noise ? estimateImageNoiseSigma(image) : 0.0;

  const bool had_tracks = !tracks_.empty();
  if (has_prev_ && had_tracks) trackFeatures(pyramid, image, T_w_c, t, result);
  if (had_tracks && tracks_.empty()) {
    // Everything lost (e.g. a black frame): restart cleanly; the next frame with a pose and corners becomes
    // the first keyframe of a new track set.
    result.reset = true;
    keyframes_.clear();
    frames_.clear();
    selector_.reset();
  }

  if (T_w_c) {
    frames_.push_back({result.frame_id, t, *T_w_c});
    for (Track& tr : tracks_) tr.frame_obs.push_back({result.frame_id, tr.bearing});
    if (keyframes_.empty()) {
      // First keyframe (start, or after a reset): only if corners can be found at all.
      insertKeyframe(result.frame_id, t, *T_w_c, image, result);
      if (tracks_.empty()) {
        keyframes_.clear();
        frames_.clear();
      } else {
        result.type = selector_.decide(t, 0.0);
        GVINS_ASSERT(result.type == FrameType::kKeyframe, "first decision after a reset is a keyframe");
      }
    } else {
      result.parallax_px = meanParallax(*T_w_c);
      result.type = selector_.decide(t, result.parallax_px);
      if (result.type == FrameType::kKeyframe) insertKeyframe(result.frame_id, t, *T_w_c, image, result);
    }
  }

  result.observations.reserve(tracks_.size());
  for (const Track& tr : tracks_) {
    FeatureObservation o;
    o.id = tr.id;
    o.pixel = Eigen::Vector2d(tr.pixel.x, tr.pixel.y);
    o.bearing = tr.bearing;
    o.normalized = tr.normalized;
    o.velocity = tr.velocity;
    o.pixel_velocity = tr.pixel_velocity;
    o.has_landmark = tr.has_landmark;
    o.dissimilarity = tr.dissimilarity;
    result.landmarks += tr.has_landmark;
    result.observations.push_back(o);
  }

  prev_pyramid_ = pyramid;
  prev_T_w_c_ = T_w_c;
  prev_t_ = t;
  has_prev_ = true;
  result.timing.total_ms = msSince(start);
  result.timing.total_wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

cv::Point2f VisualFrontend::predict(const Track& track, const std::optional<Eigen::Isometry3d>& T_w_c) const {
  if (!config_.tracker.use_ins_prediction || !T_w_c || !prev_T_w_c_) return track.pixel;
  Eigen::Vector2d uv;
  if (track.has_landmark) {
    // Features with depth: project the landmark with the INS pose.
    const Eigen::Vector3d p_c = T_w_c->inverse() * track.p_w;
    if (camera_.project(p_c, &uv) && camera_.inImage(uv)) return {static_cast<float>(uv.x()), static_cast<float>(uv.y())};
  }
  // Features without depth: rotate the previous bearing by the INS relative rotation (infinite depth).
  const Eigen::Matrix3d R_cur_prev = T_w_c->linear().transpose() * prev_T_w_c_->linear();
  if (camera_.project(R_cur_prev * track.bearing, &uv) && camera_.inImage(uv))
    return {static_cast<float>(uv.x()), static_cast<float>(uv.y())};
  return track.pixel;
}

bool VisualFrontend::setBearing(Track& track) const {
  const Eigen::Vector3d b = camera_.unproject(Eigen::Vector2d(track.pixel.x, track.pixel.y));
  if (!b.allFinite() || b.z() <= 1e-6) return false;
  track.bearing = b;
  track.normalized = b.head<2>() / b.z();
  return true;
}

void VisualFrontend::trackFeatures(const ImagePyramid& pyramid, const cv::Mat& image,
                                   const std::optional<Eigen::Isometry3d>& T_w_c, TimeNs t, FrameResult& result) {
  Clock::time_point stage = Clock::now();
  std::vector<cv::Point2f> prev_px, guess_px, cur_px;
  prev_px.reserve(tracks_.size());
  guess_px.reserve(tracks_.size());
  for (const Track& tr : tracks_) {
    prev_px.push_back(tr.pixel);
    guess_px.push_back(predict(tr, T_w_c));
  }
  std::vector<TrackStatus> status = tracker_.track(prev_pyramid_, pyramid, prev_px, guess_px, cur_px);

  // Drift-free tracks: re-align every LK result against the feature's reference patch (first detection), and
  // drop those whose appearance no longer matches it (Shi & Tomasi 1994). The LK step only initializes.
  std::vector<Eigen::Matrix2d> affine(tracks_.size(), Eigen::Matrix2d::Identity());
  std::vector<double> dissimilarity(tracks_.size(), 0.0);
  if (config_.refine.on()) {
    const Clock::time_point refine_start = Clock::now();
    for (size_t i = 0; i < tracks_.size(); ++i) {
      affine[i] = tracks_[i].affine;
      if (status[i] != TrackStatus::kOk || !tracks_[i].reference) continue;
      AffineWarp initial;
      initial.A = tracks_[i].affine;
      initial.t = Eigen::Vector2d(cur_px[i].x, cur_px[i].y);
      const RefineResult rr = refiner_.refine(*tracks_[i].reference, image, initial, noise_sigma_);
      const bool warp_failed = rr.status == RefineStatus::kDiverged || rr.status == RefineStatus::kDegenerate;
      if (warp_failed && config_.refine.renew_at_keyframes) continue;  // LK until the next keyframe's patch
      if (rr.rejected()) {
        status[i] = TrackStatus::kLost;
        ++result.rejected_appearance;
        continue;
      }
      if (rr.status != RefineStatus::kOk) continue;  // window outside the image: keep the LK result
      const cv::Point2f refined(static_cast<float>(rr.warp.t.x()), static_cast<float>(rr.warp.t.y()));
      if (!tracker_.insideBorder(refined, image.size())) {
        status[i] = TrackStatus::kBorder;
        continue;
      }
      cur_px[i] = refined;
      affine[i] = rr.warp.A;
      dissimilarity[i] = rr.dissimilarity;
    }
    result.timing.refine_ms = msSince(refine_start);
  }

  if (oracle_ != nullptr) {
    // Perfect tracking (the ablation of track_oracle.h): the track lives as long as the images let it, at the
    // true pixel.
    for (size_t i = 0; i < tracks_.size(); ++i) {
      if (status[i] != TrackStatus::kOk) continue;
      const std::optional<Eigen::Vector2d> truth = oracle_->truePixel(tracks_[i].id, t);
      const cv::Point2f p = truth ? cv::Point2f(static_cast<float>(truth->x()), static_cast<float>(truth->y()))
                                  : cv::Point2f(NAN, NAN);
      if (tracker_.insideBorder(p, image.size())) {
        cur_px[i] = p;
      } else {
        status[i] = TrackStatus::kLost;
      }
    }
  }

  const double dt = nsToSeconds(t - prev_t_);
  std::vector<Track> survivors;
  survivors.reserve(tracks_.size());
  std::vector<size_t> source;  // index into tracks_ of each survivor
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (status[i] != TrackStatus::kOk) {
      result.rejected_backward += status[i] == TrackStatus::kBackward;
      continue;
    }
    Track tr = tracks_[i];
    tr.pixel = cur_px[i];
    tr.affine = affine[i];
    tr.dissimilarity = dissimilarity[i];
    if (!setBearing(tr)) continue;
    tr.velocity = (tr.normalized - tracks_[i].normalized) / dt;
    tr.pixel_velocity = Eigen::Vector2d(cur_px[i].x - prev_px[i].x, cur_px[i].y - prev_px[i].y) / dt;
    survivors.push_back(std::move(tr));
    source.push_back(i);
  }
  result.timing.tracking_ms = msSince(stage);

  // Fundamental-matrix RANSAC over all surviving tracks (more points make the model better determined); on
  // undistorted pixels so the threshold is in pixels.
  stage = Clock::now();
  const CameraIntrinsics& k = camera_.intrinsics();
  std::vector<cv::Point2f> a, b;
  a.reserve(survivors.size());
  b.reserve(survivors.size());
  for (size_t j = 0; j < survivors.size(); ++j) {
    const Track& before = tracks_[source[j]];
    a.emplace_back(static_cast<float>(k.fx * before.normalized.x() + k.cx),
                   static_cast<float>(k.fy * before.normalized.y() + k.cy));
    b.emplace_back(static_cast<float>(k.fx * survivors[j].normalized.x() + k.cx),
                   static_cast<float>(k.fy * survivors[j].normalized.y() + k.cy));
  }
  const std::vector<bool> inlier = tracker_.ransacInliers(a, b);
  std::vector<Track> kept;
  kept.reserve(survivors.size());
  for (size_t j = 0; j < survivors.size(); ++j) {
    if (inlier[j]) {
      kept.push_back(std::move(survivors[j]));
    } else {
      ++result.rejected_ransac;
    }
  }
  result.timing.ransac_ms = msSince(stage);

  result.tracked = static_cast<int>(kept.size());
  result.lost = static_cast<int>(tracks_.size()) - result.tracked;
  tracks_ = std::move(kept);
}

double VisualFrontend::meanParallax(const Eigen::Isometry3d& T_w_c) const {
  const KeyframeRecord& last = keyframes_.back();
  const Eigen::Matrix3d R_cur_kf = T_w_c.linear().transpose() * last.T_w_c.linear();
  double sum = 0.0;
  int n = 0;
  for (const Track& tr : tracks_) {
    if (tr.keyframe_obs.empty() || tr.keyframe_obs.back().frame_id != last.frame_id) continue;
    const double p = rotationCompensatedParallaxPx(R_cur_kf, tr.keyframe_obs.back().bearing, tr.bearing, focal_px_);
    if (!std::isfinite(p)) continue;
    sum += p;
    ++n;
  }
  // No feature in common with the last keyframe: nothing ties this frame to it, so it must become one.
  return n > 0 ? sum / n : std::numeric_limits<double>::infinity();
}

const VisualFrontend::KeyframeRecord* VisualFrontend::findFrame(uint64_t frame_id) const {
  // frames_ is sorted by id: binary search.
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), frame_id,
                                   [](const KeyframeRecord& r, uint64_t id) { return r.frame_id < id; });
  return it != frames_.end() && it->frame_id == frame_id ? &*it : nullptr;
}

const VisualFrontend::KeyframeRecord* VisualFrontend::findKeyframe(uint64_t frame_id) const {
  for (const KeyframeRecord& k : keyframes_)
    if (k.frame_id == frame_id) return &k;
  return nullptr;
}

void VisualFrontend::insertKeyframe(uint64_t frame_id, TimeNs t, const Eigen::Isometry3d& T_w_c,
                                    const cv::Mat& image, FrameResult& result) {
  keyframes_.push_back({frame_id, t, T_w_c});
  while (static_cast<int>(keyframes_.size()) > config_.keyframe.max_keyframe_history) keyframes_.pop_front();
  const uint64_t oldest = keyframes_.front().frame_id;
  while (!frames_.empty() && frames_.front().frame_id < oldest) frames_.pop_front();

  // Record this keyframe's observation of every track, forget keyframes that left the history; a feature
  // without a landmark whose anchor left can no longer be triangulated from its anchor and is dropped.
  Clock::time_point stage = Clock::now();
  std::vector<Track> kept;
  kept.reserve(tracks_.size());
  for (Track& tr : tracks_) {
    tr.keyframe_obs.push_back({frame_id, tr.bearing});
    if (!tr.has_landmark && tr.keyframe_obs.front().frame_id < oldest) continue;
    std::erase_if(tr.keyframe_obs, [oldest](const KeyframeObservation& o) { return o.frame_id < oldest; });
    if (tr.has_landmark) {
      tr.frame_obs.clear();  // only needed until triangulation
    } else if (static_cast<int>(tr.keyframe_obs.size()) >= config_.keyframe.min_triangulation_keyframes) {
      std::vector<TriangulationView> views;
      const std::vector<KeyframeObservation>& obs = config_.keyframe.use_all_frames ? tr.frame_obs : tr.keyframe_obs;
      views.reserve(obs.size());
      for (const KeyframeObservation& o : obs) {
        const KeyframeRecord* rec = findFrame(o.frame_id);
        GVINS_ASSERT(rec != nullptr, "every observation of an untriangulated feature has its frame pose");
        views.push_back({rec->T_w_c, o.bearing});
      }
      const Triangulation tri = triangulator_.triangulate(views);
      if (tri.status == TriangulationStatus::kOk) {
        tr.has_landmark = true;
        tr.p_w = tri.p_w;
        const KeyframeRecord* anchor = findKeyframe(tr.keyframe_obs.front().frame_id);
        LandmarkInit l;
        l.id = tr.id;
        l.anchor_frame_id = anchor->frame_id;
        l.anchor_time = anchor->t;
        l.anchor_bearing = tr.keyframe_obs.front().bearing;
        l.inverse_depth = 1.0 / tri.anchor_depth;
        l.p_w = tri.p_w;
        result.new_landmarks.push_back(l);
      } else if (tri.status != TriangulationStatus::kLowParallax) {
        ++result.rejected_triangulation;
        result.removed_ids.push_back(tr.id);
        continue;
      }
    }
    // Only the tracks that stay get a new reference patch (RefineConfig::renew_at_keyframes).
    if (config_.refine.on() && config_.refine.renew_at_keyframes) {
      tr.reference = refiner_.makeTemplate(image, Eigen::Vector2d(tr.pixel.x, tr.pixel.y), noise_sigma_);
      tr.affine = Eigen::Matrix2d::Identity();
    }
    kept.push_back(std::move(tr));
  }
  tracks_ = std::move(kept);
  result.timing.triangulation_ms = msSince(stage);

  stage = Clock::now();
  std::vector<cv::Point2f> existing;
  existing.reserve(tracks_.size());
  for (const Track& tr : tracks_) existing.push_back(tr.pixel);
  const std::vector<cv::Point2f> corners = detector_.detect(image, existing);
  for (const cv::Point2f& c : corners) {
    Track tr;
    tr.id = next_feature_id_++;
    tr.pixel = c;
    if (!setBearing(tr)) continue;
    if (oracle_ != nullptr) oracle_->born(tr.id, t, Eigen::Vector2d(c.x, c.y));
    if (config_.refine.on())
      tr.reference = refiner_.makeTemplate(image, Eigen::Vector2d(c.x, c.y), noise_sigma_);
    tr.keyframe_obs.push_back({frame_id, tr.bearing});
    tr.frame_obs.push_back({frame_id, tr.bearing});
    tracks_.push_back(std::move(tr));
    ++result.new_features;
  }
  result.timing.detection_ms += msSince(stage);
}

void VisualFrontend::updateLandmark(uint64_t id, const Eigen::Vector3d& p_w) {
  for (Track& tr : tracks_)
    if (tr.id == id && tr.has_landmark) tr.p_w = p_w;
}

void VisualFrontend::removeFeature(uint64_t id) {
  std::erase_if(tracks_, [id](const Track& tr) { return tr.id == id; });
}

void VisualFrontend::correctPoses(std::vector<std::pair<uint64_t, Eigen::Isometry3d>> T_w_b_of_frames) {
  // The recorded poses are the INS's at each frame time, and the INS is reset to the newest node after every
  // optimization: without this, a triangulation mixes poses from before and after corrections of the whole
  // trajectory, and once the corrections exceed the reprojection test's 1 px (2.5 cm at 10 m with f = 400 px)
  // no new landmark passes it. The window then starves and drifts (open_sky_loop_world in vins, session 14).
  std::sort(T_w_b_of_frames.begin(), T_w_b_of_frames.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // Nodes among the recorded frames: index into frames_, and the corrected camera pose.
  std::vector<std::pair<size_t, Eigen::Isometry3d>> nodes;
  size_t k = 0;
  for (size_t i = 0; i < frames_.size() && k < T_w_b_of_frames.size(); ++i) {
    while (k < T_w_b_of_frames.size() && T_w_b_of_frames[k].first < frames_[i].frame_id) ++k;
    if (k < T_w_b_of_frames.size() && T_w_b_of_frames[k].first == frames_[i].frame_id)
      nodes.emplace_back(i, T_w_b_of_frames[k].second * T_b_c_);
  }
  if (nodes.empty()) return;

  // A frame keeps its INS motion relative to a node (short, so the INS's relative error is small) and moves with
  // that node. Between two nodes the two such poses are blended by time, so that each node keeps its own pose
  // and the correction grows smoothly, as a velocity correction does. Before the first node and after the last
  // the frames follow that node rigidly.
  const auto attached = [&](size_t node, const Eigen::Isometry3d& T_old) {
    return nodes[node].second * (frames_[nodes[node].first].T_w_c.inverse() * T_old);
  };
  std::vector<Eigen::Isometry3d> corrected(frames_.size());
  size_t next = 0;  // first node at or after frame i
  for (size_t i = 0; i < frames_.size(); ++i) {
    while (next < nodes.size() && nodes[next].first < i) ++next;
    const Eigen::Isometry3d& T_old = frames_[i].T_w_c;
    if (next < nodes.size() && nodes[next].first == i) {
      corrected[i] = nodes[next].second;
    } else if (next == 0) {
      corrected[i] = attached(0, T_old);
    } else if (next == nodes.size()) {
      corrected[i] = attached(nodes.size() - 1, T_old);
    } else {
      const Eigen::Isometry3d a = attached(next - 1, T_old), b = attached(next, T_old);
      const double ta = static_cast<double>(frames_[nodes[next - 1].first].t);
      const double tb = static_cast<double>(frames_[nodes[next].first].t);
      const double s = (static_cast<double>(frames_[i].t) - ta) / (tb - ta);
      corrected[i] = interpolatePose(Eigen::Quaterniond(a.linear()), a.translation(), Eigen::Quaterniond(b.linear()),
                                     b.translation(), s);
    }
  }
  const bool prev_recorded = has_prev_ && prev_T_w_c_ && frames_.back().frame_id + 1 == next_frame_id_;
  for (size_t i = 0; i < frames_.size(); ++i) frames_[i].T_w_c = corrected[i];
  for (KeyframeRecord& kf : keyframes_)
    if (const KeyframeRecord* rec = findFrame(kf.frame_id)) kf.T_w_c = rec->T_w_c;
  // The next frame's rotation prediction compares its (corrected) INS pose with this one.
  if (prev_recorded) prev_T_w_c_ = frames_.back().T_w_c;
}

}  // namespace gvins
