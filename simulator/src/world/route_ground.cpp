#include "gvins/simulator/world/route_ground.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/earth.h"
#include "gvins/common/error.h"
#include "../route_profile.h"

namespace gvins::sim::world {

namespace {
constexpr double kMaxSpacing = 1.0;       // m between stations on straight, level ground
constexpr double kHeightTolerance = 3e-4; // m, linear-ribbon height error allowed between stations
constexpr double kSideTolerance = 2e-3;   // m, chord error of the centre line in turns
constexpr double kMinSpacing = 2e-3;      // m, refinement stops here
constexpr double kMinWindowS = 1.0;       // s, the shortest window asked of a streamed truth (25.6 kB of grid)
constexpr double kWindowMarginS = 0.1;    // s, beyond a coarse interval's span (the Hermite's grid samples)
}  // namespace

void terrainTrackHeights(const TerrainConfig& terrain, double s, double* z_left, double* z_right, bool slopes_only) {
  if (!slopes_only) {
    detail::Terrain(terrain).heights(s, z_left, z_right);
    return;
  }
  TerrainConfig slopes;
  for (const TerrainFeature& f : terrain.features) {
    if (f.kind == TerrainFeature::Kind::kSlope) slopes.features.push_back(f);
  }
  detail::Terrain(slopes).heights(s, z_left, z_right);
}

namespace {
// Coarse stations: every kMaxSpacing (at most) over the route's `total` m and at every terrain feature's ends.
std::vector<double> coarseDistances(const Scenario& sc, double total) {
  std::vector<double> coarse;
  const int n = static_cast<int>(std::ceil(total / kMaxSpacing));
  for (int i = 0; i <= n; ++i) coarse.push_back(std::min(total, i * total / n));
  for (const TerrainFeature& f : sc.terrain.features) {
    for (double e : {f.at, f.at + f.length, f.at + f.length + f.hold, f.at + 2 * f.length + f.hold}) {
      if (e > 0.0 && e < total) coarse.push_back(e);
    }
  }
  std::sort(coarse.begin(), coarse.end());
  coarse.erase(std::unique(coarse.begin(), coarse.end(), [](double a, double b) { return b - a < kMinSpacing; }),
               coarse.end());
  return coarse;
}

// The table walk leaves a streamed truth at its end: the refinement then needs another (routeGroundOf).
RouteDistanceTable tableOfWholeTruth(const TruthTrajectory& truth) {
  GVINS_ASSERT(truth.storage() == TruthStorage::kWhole,
               "RouteGround: a streamed truth walked for the table cannot be walked again (routeGroundOf)");
  return RouteDistanceTable(truth);
}
}  // namespace

RouteGround::RouteGround(const Scenario& scenario, const TruthTrajectory& truth)
    : RouteGround(scenario, tableOfWholeTruth(truth), truth) {}

double RouteGround::windowNeeded(const Scenario& scenario, const RouteDistanceTable& table) {
  if (table.total() < 1.0) return kMinWindowS;  // the constructor refuses such a route
  // The refinement of the coarse interval (a, b] asks the station at b first, then stations at s in (a, b): the
  // earliest table step it asks is the one bracketing the first s beyond a. A stop inside the interval counts whole.
  const std::vector<double> coarse = coarseDistances(scenario, table.total());
  const size_t last = table.size() - 1;
  double span = 0.0;
  for (size_t i = 1; i < coarse.size(); ++i) {
    const size_t first = table.firstBeyond(coarse[i - 1]);
    const double t_lo = first == 0 ? 0.0 : table.times()[first - 1];
    const double t_hi = table.times()[std::min(table.firstAtOrBeyond(coarse[i]), last)];
    span = std::max(span, t_hi - t_lo);
  }
  return std::max(kMinWindowS, span + kWindowMarginS);
}

RouteGround::RouteGround(const Scenario& scenario, const RouteDistanceTable& table, const TruthTrajectory& truth)
    : sc_(scenario), frame_(truth.frame()), ground_h_(scenario.origin.h - scenario.vehicle.imu_height) {
  // s(t) is non-decreasing (the vehicle never reverses): the table brackets t(s), bisection solves it.
  const double total = table.total();
  if (total < 1.0) throw InputError(sc_.file, sc_.lineOf("world"), "world", "the route does not move: no world to build");
  GVINS_ASSERT(truth.storage() == TruthStorage::kWhole || truth.windowS() >= windowNeeded(scenario, table),
               "RouteGround: the streamed truth's window is shorter than a coarse interval of the route");
  const std::vector<double>& table_t = table.times();
  auto at = [&](double s) {
    const size_t i = table.firstAtOrBeyond(s);
    const double hi = table_t[std::min(i, table_t.size() - 1)];
    const double lo = i == 0 ? 0.0 : table_t[i - 1];
    return station(truth, s, lo, hi);
  };
  const std::vector<double> coarse = coarseDistances(sc_, total);
  auto centre = [&](const GroundStation& g) {
    return frame_.ecefToLocal(geodeticToEcef(Geodetic{g.lat, g.lon, ground_h_}));
  };
  // Linear interpolation of the terrain between a and b must stay within kHeightTolerance (checked at 15 interior
  // points: a 0.5 m bump inside a 1 m interval is always seen), and the centre line within kSideTolerance of its chord.
  auto fine = [&](const GroundStation& a, const GroundStation& b, const GroundStation& mid) {
    for (int k = 1; k < 16; ++k) {
      const double w = k / 16.0;
      double zl, zr;
      terrainTrackHeights(sc_.terrain, a.s + w * (b.s - a.s), &zl, &zr);
      if (std::abs(zl - (a.z_left + w * (b.z_left - a.z_left))) > kHeightTolerance) return false;
      if (std::abs(zr - (a.z_right + w * (b.z_right - a.z_right))) > kHeightTolerance) return false;
    }
    const Eigen::Vector3d pa = centre(a), pb = centre(b), pm = centre(mid);
    return (pm - 0.5 * (pa + pb)).head<2>().norm() <= kSideTolerance;
  };
  // Depth-first refinement keeps the stations in order; the coarse intervals go forward, so a streamed truth is
  // asked within one coarse interval behind the newest time asked (windowNeeded).
  struct Interval {
    GroundStation a, b;
  };
  stations_.push_back(at(coarse.front()));
  for (size_t i = 1; i < coarse.size(); ++i) {
    std::vector<Interval> stack{{stations_.back(), at(coarse[i])}};
    while (!stack.empty()) {
      Interval iv = stack.back();
      stack.pop_back();
      const GroundStation mid = at(0.5 * (iv.a.s + iv.b.s));
      if (iv.b.s - iv.a.s > kMinSpacing && !fine(iv.a, iv.b, mid)) {
        stack.push_back({mid, iv.b});
        stack.push_back({iv.a, mid});
      } else {
        stations_.push_back(iv.b);
      }
    }
  }
  for (const GroundStation& g : stations_) centre_.push_back(centre(g) + Eigen::Vector3d(0, 0, -sc_.vehicle.imu_height));
}

GroundStation RouteGround::station(const TruthTrajectory& truth, double s, double t_lo, double t_hi) const {
  // The first instant with s(t) >= s (stops keep s constant: their first instant).
  for (int i = 0; i < 60 && t_hi - t_lo > 1e-9; ++i) {
    const double t = 0.5 * (t_lo + t_hi);
    (truth.at(t).s < s ? t_lo : t_hi) = t;
  }
  const TruthState st = truth.at(t_hi);
  GroundStation g;
  g.s = s;
  g.time = t_hi;
  g.lat = st.geo.lat;
  g.lon = st.geo.lon;
  g.heading = st.rpy.z();
  terrainTrackHeights(sc_.terrain, s, &g.z_left, &g.z_right);
  return g;
}

RouteGround routeGroundOf(const Scenario& scenario) {
  // Two truths of their own, each integrated twice (streamed, truth_trajectory.h) and kept nowhere: the first walk
  // makes the table, which tells how far back the refinement goes; the second truth keeps that much.
  const RouteDistanceTable table(TruthTrajectory(scenario, nullptr, nullptr, TruthStorage::kStreamed, kMinWindowS));
  const TruthTrajectory route(scenario, nullptr, nullptr, TruthStorage::kStreamed,
                              RouteGround::windowNeeded(scenario, table));
  return RouteGround(scenario, table, route);
}

Eigen::Vector3d RouteGround::point(size_t k, double u, double drop) const {
  const GroundStation& g = stations_[k];
  const double half = sc_.vehicle.track / 2.0;
  const double w = std::clamp((u + half) / (2.0 * half), 0.0, 1.0);
  const double z = g.z_left + w * (g.z_right - g.z_left) - drop;
  const Eigen::Vector3d right_n(-std::sin(g.heading), std::cos(g.heading), 0.0);
  const Eigen::Vector3d r_e =
      geodeticToEcef(Geodetic{g.lat, g.lon, ground_h_ + z}) + rotationEcefFromNed(g.lat, g.lon) * (u * right_n);
  return frame_.ecefToLocal(r_e) + Eigen::Vector3d(0, 0, -sc_.vehicle.imu_height);
}

double RouteGround::sceneZ(double x, double y, double z) const {
  // Find the w point above (x, y) at geodetic height ground_h_ + z: w's down is the local down within 0.4 mrad
  // at 2.5 km, so two corrections along w's z converge far below a micrometre.
  Eigen::Vector3d p_w(x, y, sc_.vehicle.imu_height - z);
  for (int i = 0; i < 3; ++i) p_w.z() += frame_.toGeodetic(p_w).h - (ground_h_ + z);
  return p_w.z() - sc_.vehicle.imu_height;
}

Eigen::Vector2d RouteGround::forward(size_t k) const {
  const size_t a = k == 0 ? 0 : k - 1;
  const size_t b = std::min(k + 1, centre_.size() - 1);
  const Eigen::Vector2d d = (centre_[b] - centre_[a]).head<2>();
  const GroundStation& g = stations_[k];
  // The heading in w (tangent-plane north differs from local north by under a mrad): from the neighbours.
  return d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(std::cos(g.heading), std::sin(g.heading));
}

size_t RouteGround::indexAt(double s) const {
  const auto it = std::upper_bound(stations_.begin(), stations_.end(), s,
                                   [](double v, const GroundStation& g) { return v < g.s; });
  return it == stations_.begin() ? 0 : static_cast<size_t>(it - stations_.begin()) - 1;
}

}  // namespace gvins::sim::world
