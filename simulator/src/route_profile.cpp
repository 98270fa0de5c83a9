#include "route_profile.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/random_stream.h"

namespace gvins::sim::detail {

double smoothStep(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  const double u4 = u * u * u * u;
  return u4 * (35.0 + u * (-84.0 + u * (70.0 - 20.0 * u)));
}

double smoothStepD1(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double u3 = u * u * u;
  return u3 * (140.0 + u * (-420.0 + u * (420.0 - 140.0 * u)));
}

double smoothStepD2(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double u2 = u * u;
  return u2 * (420.0 + u * (-1680.0 + u * (2100.0 - 840.0 * u)));
}

double smoothStepIntegral(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 0.5;
  const double u5 = u * u * u * u * u;
  return u5 * (7.0 + u * (-14.0 + u * (10.0 - 2.5 * u)));
}

void RampSum::setInitial(double v0) {
  v0_ = v0;
  finished_.assign(1, v0_);
  for (const Ramp& r : ramps_) finished_.push_back(finished_.back() + (r.to - r.from));
}

void RampSum::add(const Ramp& r) {
  if (!ramps_.empty()) ordered_ = ordered_ && r.x0 >= ramps_.back().x0 && r.x1 >= ramps_.back().x1;
  ordered_ = ordered_ && r.x1 > r.x0;
  ramps_.push_back(r);
  finished_.push_back(finished_.back() + (r.to - r.from));
}

void RampSum::activeRange(double x, size_t* first, size_t* last) const {
  if (!ordered_) {
    *first = 0;
    *last = ramps_.size();
    return;
  }
  // Finished: x1 <= x, so (x - x0) / (x1 - x0) >= 1 in floating point too (rounding is monotone) and the step is
  // exactly 1. To come: x0 >= x, the step exactly 0.
  *first = static_cast<size_t>(
      std::partition_point(ramps_.begin(), ramps_.end(), [x](const Ramp& r) { return r.x1 <= x; }) - ramps_.begin());
  *last = static_cast<size_t>(
      std::partition_point(ramps_.begin(), ramps_.end(), [x](const Ramp& r) { return r.x0 < x; }) - ramps_.begin());
}

double RampSum::sum(double x, int order, size_t first, size_t last, double start) const {
  double v = start;
  for (size_t i = first; i < last; ++i) {
    const Ramp& r = ramps_[i];
    const double w = r.x1 - r.x0, u = (x - r.x0) / w;
    if (order == 0) v += (r.to - r.from) * smoothStep(u);
    if (order == 1) v += (r.to - r.from) * smoothStepD1(u) / w;
    if (order == 2) v += (r.to - r.from) * smoothStepD2(u) / (w * w);
  }
  return v;
}

double RampSum::value(double x) const {
  size_t first = 0, last = 0;
  activeRange(x, &first, &last);
  // The plain sum adds delta * 1 for each finished ramp, in order (finished_), and delta * 0 = ±0 for each ramp to
  // come, which leaves the sum as it is.
  return sum(x, 0, first, last, ordered_ ? finished_[first] : v0_);
}

double RampSum::derivative(double x) const {
  size_t first = 0, last = 0;
  activeRange(x, &first, &last);
  return sum(x, 1, first, last, 0.0);  // finished ramps and ramps to come add ±0
}

double RampSum::secondDerivative(double x) const {
  size_t first = 0, last = 0;
  activeRange(x, &first, &last);
  return sum(x, 2, first, last, 0.0);
}

double RampSum::valueAllRamps(double x) const { return sum(x, 0, 0, ramps_.size(), v0_); }
double RampSum::derivativeAllRamps(double x) const { return sum(x, 1, 0, ramps_.size(), 0.0); }
double RampSum::secondDerivativeAllRamps(double x) const { return sum(x, 2, 0, ramps_.size(), 0.0); }

namespace {

// Peak |S''| of the smoothstep (at u = (5 - √5)/10 ... found numerically once).
double maxSecondDerivative() {
  static const double kMax = [] {
    double m = 0.0;
    for (int i = 0; i <= 10000; ++i) m = std::max(m, std::abs(smoothStepD2(i / 10000.0)));
    return m;
  }();
  return kMax;
}
constexpr double kMaxFirstDerivative = 35.0 / 16.0;

// Duration of a speed change of size dv within the acceleration and jerk limits.
double transitionTime(double dv, const RouteLimits& lim) {
  const double adv = std::abs(dv);
  if (adv == 0.0) return 0.0;
  return std::max(adv * kMaxFirstDerivative / lim.max_accel, std::sqrt(adv * maxSecondDerivative() / lim.max_jerk));
}

// The speed cycles of one straight's cruise at vc, from t0 for `duration` s (RouteSpeedVariation): each eases to
// vc + a and back, then to vc − a and back (or the reverse), with equal transitions and holds, so that it adds no
// distance (∫ of a smoothstep ramp over its width τ is half the step, the same up and down). Cycles whose
// transitions do not fit their half period within the limits are skipped.
void addSpeedVariation(const RouteConfig& route, double vc, double t0, double duration, RandomStream* rng,
                       SegmentPlan* plan) {
  const RouteSpeedVariation& var = route.speed_variation;
  if (!(var.fraction > 0.0)) return;
  const double period = var.period;
  const int cycles = static_cast<int>(std::floor(duration / period));
  for (int k = 0; k < cycles; ++k) {
    const double amplitude = vc * var.fraction * (0.5 + 0.5 * rng->uniform());
    const double sign = rng->uniform() < 0.5 ? 1.0 : -1.0;
    const double tau = transitionTime(amplitude, route.limits);
    const double hold = 0.5 * period - 2.0 * tau;
    if (hold < 0.0) continue;
    const double c0 = t0 + k * period;
    for (int half = 0; half < 2; ++half) {
      const double a = (half == 0 ? sign : -sign) * amplitude;
      const double h0 = c0 + half * 0.5 * period;
      plan->speed.add({h0, h0 + tau, vc, vc + a});
      plan->speed.add({h0 + tau + hold, h0 + 2.0 * tau + hold, vc + a, vc});
    }
  }
}

}  // namespace

SegmentPlan planSegments(const Scenario& sc) {
  const RouteConfig& route = sc.route;
  SegmentPlan plan;
  const RouteLimits& lim = route.limits;
  const size_t n = route.segments.size();
  // Cruise speed of each segment (arcs slowed to the yaw-rate and lateral-acceleration limits).
  std::vector<double> cruise(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const RouteSegment& seg = route.segments[i];
    if (seg.kind == RouteSegment::Kind::kStop) continue;
    double v = seg.speed;
    if (seg.kind == RouteSegment::Kind::kArc) {
      v = std::min({v, lim.max_yaw_rate * seg.radius, std::sqrt(lim.max_lateral_accel * seg.radius)});
    }
    cruise[i] = v;
  }
  double t = route.static_start;
  double s = 0.0;
  double v = 0.0;
  RandomStream variation(sc.world_seed, "route.speed_variation");
  for (size_t i = 0; i < n; ++i) {
    const RouteSegment& seg = route.segments[i];
    const std::string where = "route.segments[" + std::to_string(i) + "]";
    if (seg.kind == RouteSegment::Kind::kStop) {
      t += seg.duration;
      continue;
    }
    const double vc = cruise[i];
    const double v_exit = (i + 1 < n) ? std::min(vc, cruise[i + 1]) : 0.0;
    double length = seg.length;
    if (seg.kind == RouteSegment::Kind::kArc) {
      const double k0 = (seg.angle > 0 ? 1.0 : -1.0) / seg.radius;
      const double core = std::abs(seg.angle) * seg.radius;
      double lt = std::max(0.2, vc * vc * std::abs(k0) * kMaxFirstDerivative / lim.max_yaw_accel);
      lt = std::min(lt, core);
      length = core + lt;
      plan.curvature.add({s, s + lt, 0.0, k0});
      plan.curvature.add({s + length - lt, s + length, k0, 0.0});
    }
    const double t_up = transitionTime(vc - v, lim);
    const double d_up = t_up * (v + vc) / 2.0;
    const double t_dn = transitionTime(vc - v_exit, lim);
    const double d_dn = t_dn * (vc + v_exit) / 2.0;
    if (d_up + d_dn > length + 1e-9) {
      throw InputError(sc.file, sc.lineOf(where), where,
                       "too short (" + std::to_string(length) + " m) for its speed changes within the limits (needs " +
                           std::to_string(d_up + d_dn) + " m)");
    }
    if (t_up > 0) plan.speed.add({t, t + t_up, v, vc});
    const double t_cruise = (length - d_up - d_dn) / vc;
    if (seg.kind == RouteSegment::Kind::kStraight) addSpeedVariation(route, vc, t + t_up, t_cruise, &variation, &plan);
    const double t_dn_start = t + t_up + t_cruise;
    if (t_dn > 0) plan.speed.add({t_dn_start, t_dn_start + t_dn, vc, v_exit});
    t = t_dn_start + t_dn;
    s += length;
    v = v_exit;
  }
  plan.end_time = t + route.static_end;
  return plan;
}

namespace {
// Height contribution of one feature at distance s (m) and its first derivative.
void featureHeight(const TerrainFeature& f, double s, double* z, double* dz) {
  switch (f.kind) {
    case TerrainFeature::Kind::kSlope: {
      const double lt = f.length;
      auto F = [](double u) { return u <= 1.0 ? smoothStepIntegral(u) : 0.5 + (u - 1.0); };
      const double u1 = (s - f.at) / lt;
      *z = f.grade * lt * F(u1);
      *dz = f.grade * smoothStep(u1);
      if (f.hold > 0.0) {
        const double u2 = (s - f.at - lt - f.hold) / lt;
        *z -= f.grade * lt * F(u2);
        *dz -= f.grade * smoothStep(u2);
      }
      return;
    }
    case TerrainFeature::Kind::kBump:
    case TerrainFeature::Kind::kPothole: {
      const double u = (s - f.at) / f.length;
      *z = 0.0;
      *dz = 0.0;
      if (u <= 0.0 || u >= 1.0) return;
      const double sign = f.kind == TerrainFeature::Kind::kBump ? 1.0 : -1.0;
      const double sn = std::sin(kPi * u), cs = std::cos(kPi * u);
      // sin⁴ profile: C³ at both ends, so pitch rate and pitch acceleration stay continuous.
      *z = sign * f.height * sn * sn * sn * sn;
      *dz = sign * f.height * 4.0 * sn * sn * sn * cs * kPi / f.length;
      return;
    }
  }
}
}  // namespace

void Terrain::heights(double s, double* z_left, double* z_right, double* dz_left, double* dz_right) const {
  double zl = 0.0, zr = 0.0, dl = 0.0, dr = 0.0;
  for (const TerrainFeature& f : config_.features) {
    double z = 0.0, dz = 0.0;
    featureHeight(f, s, &z, &dz);
    const bool is_slope = f.kind == TerrainFeature::Kind::kSlope;
    if (is_slope || f.side != TerrainFeature::Side::kRight) {
      zl += z;
      dl += dz;
    }
    if (is_slope || f.side != TerrainFeature::Side::kLeft) {
      zr += z;
      dr += dz;
    }
  }
  *z_left = zl;
  *z_right = zr;
  if (dz_left) *dz_left = dl;
  if (dz_right) *dz_right = dr;
}

Polyline::Polyline(std::vector<Eigen::Vector2d> points) : pts_(std::move(points)) {
  arc_.resize(pts_.size(), 0.0);
  for (size_t i = 1; i < pts_.size(); ++i) arc_[i] = arc_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
}

Eigen::Vector2d Polyline::pointAt(double sigma) const {
  if (pts_.size() == 1 || sigma <= 0.0) return pts_.front();
  if (sigma >= arc_.back()) {
    // Extends the last segment so the lookahead point keeps moving beyond the end.
    const Eigen::Vector2d d = (pts_.back() - pts_[pts_.size() - 2]).normalized();
    return pts_.back() + d * (sigma - arc_.back());
  }
  const size_t i = static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), sigma) - arc_.begin()) - 1;
  const double w = (sigma - arc_[i]) / (arc_[i + 1] - arc_[i]);
  return pts_[i] + w * (pts_[i + 1] - pts_[i]);
}

double Polyline::project(const Eigen::Vector2d& p, size_t* hint) const {
  const size_t lo = *hint > 20 ? *hint - 20 : 0;
  const size_t hi = std::min(pts_.size() - 1, *hint + 60);
  double best_d = 1e300, best_sigma = 0.0;
  size_t best_i = *hint;
  for (size_t i = lo; i < hi; ++i) {
    const Eigen::Vector2d a = pts_[i], b = pts_[i + 1];
    const double len2 = (b - a).squaredNorm();
    const double w = len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + w * (b - a) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_sigma = arc_[i] + w * (arc_[i + 1] - arc_[i]);
      best_i = i;
    }
  }
  *hint = best_i;
  return best_sigma;
}

std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& pts, double step) {
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = (pts[i + 1] - pts[i]).norm();
    const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int j = 0; j < k; ++j) out.push_back(pts[i] + (pts[i + 1] - pts[i]) * (static_cast<double>(j) / k));
  }
  out.push_back(pts.back());
  return out;
}

}  // namespace gvins::sim::detail
