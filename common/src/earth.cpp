#include "gvins/common/earth.h"

#include <cmath>

namespace gvins {

double meridianRadius(double lat) {
  const double s = std::sin(lat);
  const double d = 1.0 - wgs84::kE2 * s * s;
  return wgs84::kA * (1.0 - wgs84::kE2) / (d * std::sqrt(d));
}

double primeVerticalRadius(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s * s);
}

double normalGravity(double lat, double h) {
  const double s2 = std::sin(lat) * std::sin(lat);
  const double s4 = s2 * s2;
  return 9.7803267715 * (1.0 + 0.0052790414 * s2 + 0.0000232718 * s4) +
         h * (0.0000000043977311 * s2 - 0.0000030876910891) + 0.0000000000007211 * h * h;
}

Eigen::Vector3d earthRateNed(double lat) {
  return {wgs84::kOmegaIe * std::cos(lat), 0.0, -wgs84::kOmegaIe * std::sin(lat)};
}

Eigen::Vector3d transportRateNed(double lat, double h, const Eigen::Vector3d& v_ned) {
  const double rm = meridianRadius(lat);
  const double rn = primeVerticalRadius(lat);
  return {v_ned.y() / (rn + h), -v_ned.x() / (rm + h), -v_ned.y() * std::tan(lat) / (rn + h)};
}

Eigen::Vector3d geodeticToEcef(const Geodetic& g) {
  const double rn = primeVerticalRadius(g.lat);
  const double cl = std::cos(g.lat);
  return {(rn + g.h) * cl * std::cos(g.lon), (rn + g.h) * cl * std::sin(g.lon),
          (rn * (1.0 - wgs84::kE2) + g.h) * std::sin(g.lat)};
}

Geodetic ecefToGeodetic(const Eigen::Vector3d& r) {
  const double p = std::hypot(r.x(), r.y());
  Geodetic g;
  g.lon = std::atan2(r.y(), r.x());
  // Fixed-point iteration lat = atan2(z + e² N sin φ, p); converges in a few steps at every latitude.
  double lat = std::atan2(r.z(), p * (1.0 - wgs84::kE2));
  for (int i = 0; i < 20; ++i) {
    const double s = std::sin(lat);
    const double next = std::atan2(r.z() + wgs84::kE2 * primeVerticalRadius(lat) * s, p);
    const bool done = std::abs(next - lat) < 1e-15;
    lat = next;
    if (done) break;
  }
  g.lat = lat;
  // Height valid at every latitude (no division by cos φ).
  const double s = std::sin(lat);
  g.h = p * std::cos(lat) + r.z() * s - wgs84::kA * std::sqrt(1.0 - wgs84::kE2 * s * s);
  return g;
}

Eigen::Matrix3d rotationEcefFromNed(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d c;
  c << -sl * co, -so, -cl * co,  //
      -sl * so, co, -cl * so,    //
      cl, 0.0, -sl;
  return c;
}

LocalFrame::LocalFrame(const Geodetic& origin)
    : origin_(origin),
      r_e_origin_(geodeticToEcef(origin)),
      R_w_e_(rotationEcefFromNed(origin.lat, origin.lon).transpose()),
      omega_ie_w_(earthRateNed(origin.lat)) {}

Eigen::Vector3d LocalFrame::toLocal(const Geodetic& g) const { return ecefToLocal(geodeticToEcef(g)); }

Geodetic LocalFrame::toGeodetic(const Eigen::Vector3d& p_w) const { return ecefToGeodetic(localToEcef(p_w)); }

Eigen::Vector3d LocalFrame::ecefToLocal(const Eigen::Vector3d& r_e) const { return R_w_e_ * (r_e - r_e_origin_); }

Eigen::Vector3d LocalFrame::localToEcef(const Eigen::Vector3d& p_w) const {
  return r_e_origin_ + R_w_e_.transpose() * p_w;
}

Eigen::Matrix3d LocalFrame::rotationWFromNed(const Eigen::Vector3d& p_w) const {
  const Geodetic g = toGeodetic(p_w);
  return R_w_e_ * rotationEcefFromNed(g.lat, g.lon);
}

Eigen::Vector3d LocalFrame::gravityW(const Eigen::Vector3d& p_w) const {
  const Geodetic g = toGeodetic(p_w);
  const Eigen::Vector3d down_w = R_w_e_ * rotationEcefFromNed(g.lat, g.lon).col(2);
  return normalGravity(g.lat, g.h) * down_w;
}

}  // namespace gvins
