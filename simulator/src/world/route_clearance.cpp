// world::checkRouteClear: a fixed scene whose static meshes the route drives through is refused, naming the place.
// Each static triangle is tested against the body's footprint box (an oriented box) with the separating-axis
// test of Akenine-Möller, "Fast 3D triangle-box overlap testing" (JGT 2001): 13 axes.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "gvins/common/error.h"
#include "gvins/simulator/world/world_generator.h"

namespace gvins::sim::world {

namespace {

using V3 = Eigen::Vector3d;

// Triangle (in the box frame) against the axis-aligned box [-h, h].
bool triangleBoxOverlap(const V3& a, const V3& b, const V3& c, const V3& h) {
  const V3 v[3] = {a, b, c};
  const V3 e[3] = {b - a, c - b, a - c};
  auto separated = [&](const V3& axis) {
    if (axis.squaredNorm() < 1e-24) return false;
    double lo = 1e300, hi = -1e300;
    for (const V3& p : v) {
      const double d = p.dot(axis);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double r = h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
    return lo > r || hi < -r;
  };
  for (int i = 0; i < 3; ++i) {
    if (separated(V3::Unit(i))) return false;
    for (int j = 0; j < 3; ++j) {
      if (separated(V3::Unit(i).cross(e[j]))) return false;
    }
  }
  return !separated(e[0].cross(e[1]));
}

struct Triangle {
  V3 a, b, c;
  size_t instance = 0;
};

}  // namespace

void checkRouteClear(const Scenario& sc, const TruthTrajectory& truth, const render::Scene& scene) {
  // Static triangles in the scene frame, hashed by their horizontal bounding boxes (4 m cells).
  constexpr double kCell = 4.0;
  std::vector<Triangle> tris;
  std::map<std::pair<int, int>, std::vector<size_t>> cells;
  for (size_t i = 0; i < scene.statics.size(); ++i) {
    const render::StaticInstance& inst = scene.statics[i];
    for (const render::MeshGeometry& m : inst.model->meshes) {
      for (size_t k = 0; k + 2 < m.indices.size(); k += 3) {
        Triangle t;
        t.a = inst.T_w_m * m.positions[m.indices[k]].cast<double>();
        t.b = inst.T_w_m * m.positions[m.indices[k + 1]].cast<double>();
        t.c = inst.T_w_m * m.positions[m.indices[k + 2]].cast<double>();
        t.instance = i;
        const V3 lo = t.a.cwiseMin(t.b).cwiseMin(t.c), hi = t.a.cwiseMax(t.b).cwiseMax(t.c);
        for (int x = static_cast<int>(std::floor(lo.x() / kCell)); x <= static_cast<int>(std::floor(hi.x() / kCell)); ++x) {
          for (int y = static_cast<int>(std::floor(lo.y() / kCell)); y <= static_cast<int>(std::floor(hi.y() / kCell)); ++y) {
            cells[{x, y}].push_back(tris.size());
          }
        }
        tris.push_back(t);
      }
    }
  }
  // The footprint: wheelbase x track (plus 5 cm), from 10 cm above the ground to kCorridorClearance, in the body frame
  // (FRD; the IMU is imu_height above the ground).
  const double H = sc.vehicle.imu_height;
  const V3 half(sc.vehicle.wheelbase / 2 + 0.05, sc.vehicle.track / 2 + 0.05, (kCorridorClearance - 0.1) / 2);
  const V3 centre_b(0.0, 0.0, H - 0.1 - half.z());
  const V3 offset(0.0, 0.0, -H);  // scene = w + (0, 0, -imu_height)
  for (double t = 0.0; t <= truth.duration(); t += 0.1) {
    const TruthState st = truth.at(t);
    const Eigen::Matrix3d& R = st.R_w_b;
    const V3 centre = st.p_w + offset + R * centre_b;
    const double reach = half.norm();
    std::vector<size_t> seen;
    for (int x = static_cast<int>(std::floor((centre.x() - reach) / kCell)); x <= static_cast<int>(std::floor((centre.x() + reach) / kCell)); ++x) {
      for (int y = static_cast<int>(std::floor((centre.y() - reach) / kCell)); y <= static_cast<int>(std::floor((centre.y() + reach) / kCell)); ++y) {
        const auto it = cells.find({x, y});
        if (it == cells.end()) continue;
        for (size_t i : it->second) {
          const Triangle& tri = tris[i];
          if (triangleBoxOverlap(R.transpose() * (tri.a - centre), R.transpose() * (tri.b - centre),
                                 R.transpose() * (tri.c - centre), half)) {
            char where[160];
            std::snprintf(where, sizeof(where), "t = %.1f s, s = %.1f m, scene position (%.2f, %.2f, %.2f) m", t, st.s,
                          centre.x(), centre.y(), st.p_w.z() + offset.z() + H);
            throw InputError(sc.file, sc.lineOf("scene"), "scene",
                             std::string("the route drives through the static mesh ") +
                                 scene.statics[tri.instance].model->source + " at " + where +
                                 " (the vehicle's footprint meets its triangles; move the route or the mesh)");
          }
        }
      }
    }
  }
}

}  // namespace gvins::sim::world
