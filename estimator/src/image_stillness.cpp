#include "gvins/estimator/image_stillness.h"

#include <algorithm>

namespace gvins {

void ImageStillness::addFrame(TimeNs t, const std::vector<FeatureObservation>& observations) {
  Frame f;
  f.t = t;
  f.pixels.reserve(observations.size());
  for (const FeatureObservation& o : observations) f.pixels.emplace(o.id, o.pixel);
  frames_.push_back(std::move(f));
  while (!frames_.empty() && frames_.front().t < t - keep_ns_) frames_.pop_front();
}

const ImageStillness::Frame* ImageStillness::lastAtOrBefore(TimeNs t) const {
  const auto it = std::upper_bound(frames_.begin(), frames_.end(), t, [](TimeNs x, const Frame& f) { return x < f.t; });
  return it == frames_.begin() ? nullptr : &*std::prev(it);
}

std::optional<double> ImageStillness::displacementQuantilePx(TimeNs t0, TimeNs t1, double quantile, double max_lag_s,
                                                             std::size_t min_features) const {
  const Frame* a = lastAtOrBefore(t0);
  const Frame* b = lastAtOrBefore(t1);
  if (a == nullptr || b == nullptr || a == b || t1 - b->t > secondsToNs(max_lag_s)) return std::nullopt;
  std::vector<double> d;
  d.reserve(std::min(a->pixels.size(), b->pixels.size()));
  for (const auto& [id, p] : a->pixels) {
    const auto it = b->pixels.find(id);
    if (it != b->pixels.end()) d.push_back((it->second - p).norm());
  }
  if (d.size() < std::max<std::size_t>(min_features, 1)) return std::nullopt;
  const double rank = std::clamp(quantile, 0.0, 1.0) * static_cast<double>(d.size());
  const auto k = d.begin() + static_cast<std::ptrdiff_t>(std::min(d.size() - 1, static_cast<std::size_t>(rank)));
  std::nth_element(d.begin(), k, d.end());
  return *k;
}

}  // namespace gvins
