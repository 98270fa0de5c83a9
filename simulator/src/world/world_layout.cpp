#include "world_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "gvins/simulator/world/textures.h"
#include "gvins/simulator/world/world_generator.h"

namespace gvins::sim::world {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;
using Env = WorldEnvironment::Type;

namespace {
constexpr double kHashCell = 16.0;    // m, route-point hash cell
constexpr double kFootprintStep = 0.25;  // m, footprint sampling of the corridor test

std::pair<int, int> cellOf(const V2& p) {
  return {static_cast<int>(std::floor(p.x() / kHashCell)), static_cast<int>(std::floor(p.y() / kHashCell))};
}
std::string f2(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}
}  // namespace

WorldLayout::WorldLayout(const RouteGround& ground, const WorldConfig& config, double field_drop)
    : g_(ground), config_(config), field_drop_(field_drop), cell_(config.field_cell) {
  const auto& st = ground.stations();
  V2 lo = V2::Constant(1e30), hi = V2::Constant(-1e30);
  for (size_t k = 0; k < st.size(); ++k) {
    const V2 p = ground.point(k, 0.0).head<2>();
    if (k > 0) {
      const V2 q = route_.back();
      const int n = static_cast<int>(std::ceil((p - q).norm() / 0.25));
      for (int i = 1; i < n; ++i) route_.push_back(q + (p - q) * (static_cast<double>(i) / n));
    }
    route_.push_back(p);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (size_t i = 0; i < route_.size(); ++i) cells_[cellOf(route_[i])].push_back(i);
  x0_ = std::floor((lo.x() - config.margin) / cell_) * cell_;
  y0_ = std::floor((lo.y() - config.margin) / cell_) * cell_;
  nx_ = static_cast<int>(std::ceil((hi.x() + config.margin - x0_) / cell_));
  ny_ = static_cast<int>(std::ceil((hi.y() + config.margin - y0_) / cell_));
  // Field node heights: the slope-only terrain of the nearest station (decimated to ~2 m), field_drop below.
  std::vector<size_t> coarse;
  for (size_t k = 0; k < st.size(); ++k) {
    if (coarse.empty() || st[k].s - st[coarse.back()].s >= 2.0 || k + 1 == st.size()) coarse.push_back(k);
  }
  std::vector<V2> coarse_xy;
  for (size_t k : coarse) coarse_xy.push_back(ground.point(k, 0.0).head<2>());
  auto slopeHeight = [&](double s) {
    double zl, zr;
    terrainTrackHeights(ground.scenario().terrain, s, &zl, &zr, true);
    return 0.5 * (zl + zr);
  };
  field_z_.resize(static_cast<size_t>((nx_ + 1) * (ny_ + 1)));
  for (int j = 0; j <= ny_; ++j) {
    for (int i = 0; i <= nx_; ++i) {
      const V2 p(x0_ + i * cell_, y0_ + j * cell_);
      size_t best = 0;
      double best_d = 1e300;
      for (size_t c = 0; c < coarse_xy.size(); ++c) {
        const double d = (coarse_xy[c] - p).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = c;
        }
      }
      // The travelled distance of p's foot on the route (the segments beside the nearest station).
      double s_foot = st[coarse[best]].s, foot_d = 1e300;
      for (size_t a : {best == 0 ? best : best - 1, best}) {
        const size_t b = std::min(a + 1, coarse_xy.size() - 1);
        const V2 ab = coarse_xy[b] - coarse_xy[a];
        const double w = ab.squaredNorm() > 0 ? std::clamp((p - coarse_xy[a]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (coarse_xy[a] + w * ab - p).squaredNorm();
        if (d < foot_d) {
          foot_d = d;
          s_foot = st[coarse[a]].s + w * (st[coarse[b]].s - st[coarse[a]].s);
        }
      }
      field_z_[static_cast<size_t>(j * (nx_ + 1) + i)] = ground.sceneZ(p.x(), p.y(), slopeHeight(s_foot) - field_drop_);
    }
  }
}

double WorldLayout::groundZ(const V2& xy) const {
  const double fx = std::clamp((xy.x() - x0_) / cell_, 0.0, static_cast<double>(nx_) - 1e-9);
  const double fy = std::clamp((xy.y() - y0_) / cell_, 0.0, static_cast<double>(ny_) - 1e-9);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double a = fx - i, c = fy - j;
  auto z = [&](int ii, int jj) { return field_z_[static_cast<size_t>(jj * (nx_ + 1) + ii)]; };
  // The height field's triangles split each cell along its (i, j)-(i+1, j+1) diagonal (mesh_builder.cpp).
  if (a >= c) return z(i, j) + a * (z(i + 1, j) - z(i, j)) + c * (z(i + 1, j + 1) - z(i + 1, j));
  return z(i, j) + c * (z(i, j + 1) - z(i, j)) + a * (z(i + 1, j + 1) - z(i, j + 1));
}

void WorldLayout::addField(MeshPart& part) const {
  part.addHeightField(x0_, x0_ + nx_ * cell_, y0_, y0_ + ny_ * cell_, nx_, ny_,
                      [this](double x, double y) { return groundZ(V2(x, y)); }, 10.0);
}

double WorldLayout::routeDistance(const V2& xy, double reach) const {
  const auto [cx, cy] = cellOf(xy);
  const int n = std::max(1, static_cast<int>(std::ceil(reach / kHashCell)));
  double best = 1e300;
  // Every route point closer than `reach` lies in these cells; farther ones may be missed (reported as far).
  for (int dx = -n; dx <= n; ++dx) {
    for (int dy = -n; dy <= n; ++dy) {
      const auto it = cells_.find({cx + dx, cy + dy});
      if (it == cells_.end()) continue;
      for (size_t i : it->second) best = std::min(best, (route_[i] - xy).squaredNorm());
    }
  }
  return best >= 1e299 ? 1e300 : std::sqrt(best);
}

bool WorldLayout::clearCircle(const V2& c, double r) const {
  // Route points lie 0.25 m apart: the true distance is at most 0.125 m below the sampled one.
  const double need = config_.clear_corridor + r + 0.13;
  return routeDistance(c, need) >= need;
}

bool WorldLayout::clearRect(const Slot& p, double half_length, double half_depth) const {
  const V2 f = p.forward, r(-p.forward.y(), p.forward.x());
  const int nl = static_cast<int>(std::ceil(2 * half_length / kFootprintStep));
  const int nd = static_cast<int>(std::ceil(2 * half_depth / kFootprintStep));
  // Route points lie 0.25 m apart: a footprint point's true distance is at most 0.125 m below the sampled one.
  const double need = config_.clear_corridor + 0.13;
  for (int i = 0; i <= nl; ++i) {
    for (int j = 0; j <= nd; ++j) {
      const V2 q = p.xy + f * (-half_length + 2 * half_length * i / nl) + r * (-half_depth + 2 * half_depth * j / nd);
      if (routeDistance(q, need) < need) return false;
    }
  }
  return true;
}

WorldLayout::Slot WorldLayout::slot(double s, double u) const {
  const size_t k = g_.indexAt(s);
  Slot p;
  p.forward = g_.forward(k);
  const V2 right(-p.forward.y(), p.forward.x());
  p.xy = g_.point(k, 0.0).head<2>() + right * u + p.forward * (s - g_.stations()[k].s);
  p.z = groundZ(p.xy);
  return p;
}

bool WorldLayout::box(MeshPart& part, const Slot& p, double half_length, double half_depth, double height,
                      double uv_per_m, double sink, bool check, bool bottom) {
  if (check && !clearRect(p, half_length, half_depth)) return false;
  MeshPart piece;
  piece.material = part.material;
  piece.addBox(V3(-half_length, -half_depth, -height), V3(half_length, half_depth, sink), uv_per_m, bottom);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(std::atan2(p.forward.y(), p.forward.x()), V3::UnitZ()).toRotationMatrix();
  T.translation() = V3(p.xy.x(), p.xy.y(), p.z);
  piece.transform(T);
  part.append(piece);
  return true;
}

void WorldLayout::treeAt(Builder& b, double s, double u, double height) {
  const Slot p = slot(s, u);
  if (!clearCircle(p.xy, 0.3 * height + 0.2)) return;
  tree(b, V3(p.xy.x(), p.xy.y(), p.z + 0.3), height);
}

void WorldLayout::addEnvironment(const WorldEnvironment& env, Builder& b, MovingList& moving, std::string* zones) {
  const double from = env.from, to = std::min(env.to, g_.length());
  covered_.emplace_back(from, to);
  if (to <= from) return;
  const double c = config_.clear_corridor, d = env.density;
  auto sides = {-1.0, 1.0};
  switch (env.type) {
    case Env::kOpen:
      for (double s = from; s < to; s += 25.0 / std::max(d, 0.05)) {
        treeAt(b, s, (b.uniform(0, 1) < 0.5 ? -1 : 1) * b.uniform(c + 15, c + 45), b.uniform(6, 11));
      }
      return;
    case Env::kPlayground: {
      // A mound beside the route at the stretch's middle, on the side that has room.
      for (double side : sides) {
        const double r = b.uniform(8, 12);
        const Slot p = slot(0.5 * (from + to), side * (c + r + 3.0));
        if (!clearCircle(p.xy, r)) continue;
        b.part("ground").addEllipsoid(V3(p.xy.x(), p.xy.y(), p.z + 0.5), V3(r, r, 0.4 * r), 3, 0.25);
        break;
      }
      for (double s = from; s < to; s += 2.0 / std::max(d, 0.05)) {  // crates
        const double side = b.uniform(0, 1) < 0.5 ? -1 : 1;
        const double hl = b.uniform(0.4, 1.4), hd = b.uniform(0.4, 1.4), h = b.uniform(0.6, 2.5);
        box(b.part("crate"), slot(s, side * b.uniform(c + 1 + hd, c + 25)), hl, hd, h, 0.0);
      }
      for (double s = from; s < to; s += 5.0 / std::max(d, 0.05)) {  // posts
        const Slot p = slot(s, (b.uniform(0, 1) < 0.5 ? -1 : 1) * b.uniform(c + 0.5, c + 15));
        if (clearCircle(p.xy, 0.12)) b.part("crate").addCylinder(V3(p.xy.x(), p.xy.y(), p.z + 0.2), 0.12, b.uniform(1.5, 3.5), 6, 1.0);
      }
      return;
    }
    case Env::kCampus: {
      for (double side : sides) {
        for (double s = from; s < to;) {  // buildings set back from the road
          const double hl = b.uniform(9, 17), hd = b.uniform(6, 11), h = b.uniform(9, 30);
          const double back = b.uniform(c + 7, c + 12);
          box(b.part(b.rng().uniform() < 0.5 ? "facade_a" : "facade_b"), slot(s + hl, side * (back + hd)), hl, hd, h,
              1.0 / 14.0);
          s += 2 * hl + b.uniform(6, 16) / std::max(d, 0.05);
        }
        if (env.canopy) {
          for (double s = from + 4; s < to; s += 12.0 / std::max(d, 0.05)) {
            const double h = b.uniform(6, 10);
            treeAt(b, s, side * (c + 0.3 * h + 0.4), h);
          }
        }
        for (double s = from + (side > 0 ? 0 : 12.5); s < to; s += 25.0) {  // lamp posts
          const Slot p = slot(s, side * (c + 0.6));
          if (!clearCircle(p.xy, 0.3)) continue;
          b.part("curb").addCylinder(V3(p.xy.x(), p.xy.y(), p.z + 0.2), 0.09, 5.2, 6, 1.0);
          box(b.part("lamp"), slot(s, side * (c + 0.6)), 0.25, 0.25, 5.4, 0.0, -5.0, false, true);
        }
        for (double s = from + 6; s < to; s += 15.0 / std::max(d, 0.05)) {  // parked cars
          if (b.uniform(0, 1) < 0.35) continue;
          box(b.part("car_body"), slot(s, side * (c + 2.0)), 2.2, 0.9, 1.45, 0.0, 0.05);
        }
        for (double s = from; s < to; s += 2.0) {  // fence: thin rails in 2 m pieces
          box(b.part("curb"), slot(s + 1.0, side * (c + 4.2)), 0.95, 0.04, 1.1, 0.5);
        }
      }
      // Moving cars on a lane beyond the parked ones (left side), in runs where the lane is clear of the route.
      std::vector<V3> run;
      int car = 0;
      auto flush = [&]() {
        if (run.size() >= 4) {
          moving.add("car" + std::to_string(covered_.size()) + "_" + std::to_string(car), "vehicle", level(car),
                     "segment", b.uniform(5, 10), b.uniform(0, 20), run, "");
          ++car;
        }
        run.clear();
      };
      for (double s = from; s <= to; s += 5.0) {
        const Slot p = slot(s, -(c + 5.5));
        if (routeDistance(p.xy, c + 1.2) < c + 1.2) {
          flush();
          continue;
        }
        run.emplace_back(p.xy.x(), p.xy.y(), p.z);
      }
      flush();
      return;
    }
    case Env::kCorridor:
    case Env::kTextureless: {
      const bool plain = env.type == Env::kTextureless;
      for (double side : sides) {
        for (double s = from; s < to; s += 4.0) {
          box(b.part(plain ? "wall" : "facade_rep"), slot(s + 2.0, side * (c + 0.7)), 2.0, 0.5, 12.0,
              plain ? 0.0 : 1.0 / 12.0);
        }
      }
      return;
    }
    case Env::kTunnel: {
      const double ceiling = kCorridorClearance + 1.0;
      std::vector<Slot> centre;  // the tunnel's centre line every 2 m, for its light zones
      for (double s = from; s < to; s += 2.0) {
        for (double side : {-1.0, 1.0}) box(b.part("concrete"), slot(s + 1.0, side * (c + 0.7)), 1.0, 0.5, ceiling + 0.6, 1.0 / 8.0);
        // Ceiling slab above the clearance (not an obstacle for the corridor test).
        const Slot mid = slot(s + 1.0, 0.0);
        box(b.part("concrete"), mid, 1.05, c + 1.2, ceiling + 0.6, 1.0 / 8.0, -ceiling, false, true);
        if (std::fmod(s - from, 10.0) < 1e-9) box(b.part("lamp"), mid, 0.75, 0.4, ceiling, 0.0, -(ceiling - 0.06), false, true);
        centre.push_back(mid);
      }
      *zones += tunnelLightZones(centre, c + 6.0, ceiling);
      return;
    }
  }
}

std::string WorldLayout::tunnelLightZones(const std::vector<Slot>& centre, double half_width, double ceiling) {
  // A chain of segment zones (render/scene.h) along the centre line: each covers the points it is a chord of
  // within kChordTolerance sideways, so the chain follows a turn instead of darkening a box around it. The chain's
  // ends reach half_width beyond the tunnel (as far as its sides: the soft edge lies outside the portals). Inner
  // joints overlap by the soft edge plus the outer corner's gap (half_width tan(turn / 2)): the darkest zone applies
  // in an overlap, so a joint is as dark as the pieces. The tolerance doubles until the chain has at most 16 pieces.
  constexpr double kChordTolerance = 0.25;  // m
  constexpr double kSoftEdge = 4.0;         // m
  if (centre.empty()) return "";
  std::vector<size_t> knots;
  for (double tol = kChordTolerance;; tol *= 2.0) {
    knots = {0};
    for (size_t k = 1; k < centre.size(); ++k) {
      const size_t i = knots.back();
      bool fits = true;
      for (size_t j = i + 1; j < k && fits; ++j) {
        const V2 d = centre[k].xy - centre[i].xy, e = centre[j].xy - centre[i].xy;
        fits = std::abs(d.x() * e.y() - d.y() * e.x()) / d.norm() <= tol;
      }
      if (!fits) knots.push_back(k - 1);
    }
    if (knots.back() != centre.size() - 1) knots.push_back(centre.size() - 1);
    if (knots.size() <= 17) break;
  }
  if (knots.size() == 1) knots.push_back(0);  // a tunnel shorter than 2 m: one zone around its one point
  std::string out;
  for (size_t n = 0; n + 1 < knots.size(); ++n) {
    const Slot& p = centre[knots[n]];
    const Slot& q = centre[knots[n + 1]];
    V2 dir = q.xy - p.xy;
    dir = dir.norm() > 1e-9 ? V2(dir.normalized()) : p.forward;
    auto turn = [&](size_t other_from, size_t other_to) {  // angle to the neighbouring chord
      const V2 e = centre[other_to].xy - centre[other_from].xy;
      return e.norm() > 1e-9 ? std::acos(std::clamp(dir.dot(e.normalized()), -1.0, 1.0)) : 0.0;
    };
    const double back = n == 0 ? half_width : kSoftEdge + half_width * std::tan(0.5 * std::min(turn(knots[n - 1], knots[n]), 1.5));
    const double ahead = n + 2 == knots.size() ? half_width
                                               : kSoftEdge + half_width * std::tan(0.5 * std::min(turn(knots[n + 1], knots[n + 2]), 1.5));
    double zmin = 1e30, zmax = -1e30;
    for (size_t j = knots[n]; j <= knots[n + 1]; ++j) {
      zmin = std::min(zmin, centre[j].z);
      zmax = std::max(zmax, centre[j].z);
    }
    const V2 a = p.xy - back * dir, e = q.xy + ahead * dir;
    out += "  - {from: [" + f2(a.x()) + ", " + f2(a.y()) + "], to: [" + f2(e.x()) + ", " + f2(e.y()) +
           "], half_width: " + f2(half_width) + ", z: [" + f2(zmin - ceiling - 6) + ", " + f2(zmax + 6) +
           "], factor: 0.06, soft_edge: " + f2(kSoftEdge) + "}\n";
  }
  return out;
}

void WorldLayout::addOpenStretches(Builder& b) {
  std::sort(covered_.begin(), covered_.end());
  double s = 0.0;
  const double c = config_.clear_corridor;
  auto open = [&](double from, double to) {
    for (double x = from; x < to; x += 25.0) {
      treeAt(b, x, (b.uniform(0, 1) < 0.5 ? -1 : 1) * b.uniform(c + 15, c + 45), b.uniform(6, 11));
    }
  };
  for (const auto& [from, to] : covered_) {
    if (from > s) open(s, from);
    s = std::max(s, to);
  }
  if (s < g_.length()) open(s, g_.length());
}

void writeCarMesh(const std::filesystem::path& dir, uint64_t seed) {
  Builder b(dir, "car", seed);
  b.material("car_body", 1.0, [](RandomStream& r) { return vehicleTexture(256, r); });
  b.part("car_body").addBox(V3(-2.2, -0.9, -1.1), V3(2.2, 0.9, -0.3), 0.0, true);
  b.part("car_body").addBox(V3(-1.3, -0.8, -1.5), V3(1.0, 0.8, -1.1), 0.0);
  b.plainMaterial("tyre", 0.08);
  for (double x : {-1.4, 1.4}) {
    for (double y : {-0.75, 0.75}) b.part("tyre").addBox(V3(x - 0.35, y - 0.12, -0.7), V3(x + 0.35, y + 0.12, 0.0), 0.0);
  }
  b.write("car.gltf", "gvins-world-car");
}

}  // namespace gvins::sim::world
