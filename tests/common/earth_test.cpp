#include "gvins/common/earth.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"

namespace gvins {
namespace {

TEST(NormalGravity, MatchesDesignCheckValues) {
  // DESIGN §3 check values (i2Nav normal gravity formula).
  EXPECT_NEAR(normalGravity(0.0, 0.0), 9.7803267715, 1e-10);
  EXPECT_NEAR(normalGravity(45.0 * kDegToRad, 0.0), 9.8061990479, 1e-10);
  EXPECT_NEAR(normalGravity(30.4604325443 * kDegToRad, 23.0), 9.7935394731, 1e-10);
}

TEST(EarthRadii, MatchWuhanReferenceValues) {
  const double lat = 30.4604325443 * kDegToRad;
  EXPECT_NEAR(meridianRadius(lat), 6351823.7750, 1e-3);
  EXPECT_NEAR(primeVerticalRadius(lat), 6383630.5572, 1e-3);
}

TEST(EarthRate, PointsAlongPolarAxisInNed) {
  const Eigen::Vector3d w = earthRateNed(30.0 * kDegToRad);
  EXPECT_NEAR(w.norm(), wgs84::kOmegaIe, 1e-18);
  EXPECT_NEAR(w.x(), wgs84::kOmegaIe * std::cos(30.0 * kDegToRad), 1e-18);
  EXPECT_DOUBLE_EQ(w.y(), 0.0);
  EXPECT_LT(w.z(), 0.0);  // north hemisphere: the rotation axis points up (negative down)
}

TEST(Geodetic, EcefRoundTripEverywhere) {
  const double lats_deg[] = {-89.9999, -60.0, -30.0, 0.0, 30.46, 45.0, 60.0, 89.9999, 90.0};
  const double lons_deg[] = {-180.0, -179.9999, -90.0, 0.0, 114.47, 179.9999, 180.0};
  const double heights[] = {-100.0, 0.0, 23.0, 5000.0, 20000.0};
  for (double lat : lats_deg) {
    for (double lon : lons_deg) {
      for (double h : heights) {
        const Geodetic g{lat * kDegToRad, lon * kDegToRad, h};
        const Geodetic back = ecefToGeodetic(geodeticToEcef(g));
        EXPECT_NEAR(back.lat, g.lat, 1e-9) << lat << " " << lon << " " << h;
        EXPECT_NEAR(back.h, g.h, 1e-4) << lat << " " << lon << " " << h;
        // Longitude is undefined at the poles and wraps at the date line: compare positions instead.
        EXPECT_LT((geodeticToEcef(back) - geodeticToEcef(g)).norm(), 1e-4) << lat << " " << lon << " " << h;
        if (std::abs(lat) < 89.0) {
          EXPECT_NEAR(std::abs(wrapToPi(back.lon - g.lon)), 0.0, 1e-9);
        }
      }
    }
  }
}

TEST(Geodetic, KnownEcefPoint) {
  // On the equator at the prime meridian the ECEF point is (a + h, 0, 0).
  const Eigen::Vector3d r = geodeticToEcef({0.0, 0.0, 100.0});
  EXPECT_NEAR(r.x(), wgs84::kA + 100.0, 1e-9);
  EXPECT_NEAR(r.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.z(), 0.0, 1e-9);
  // At the north pole the point is (0, 0, b + h).
  const Eigen::Vector3d pole = geodeticToEcef({kPi / 2, 0.0, 10.0});
  EXPECT_NEAR(pole.z(), wgs84::kB + 10.0, 1e-6);
}

TEST(LocalFrame, OriginIsZeroAndNedAxesAreRight) {
  const Geodetic origin{30.0 * kDegToRad, 114.0 * kDegToRad, 20.0};
  const LocalFrame frame(origin);
  EXPECT_LT(frame.toLocal(origin).norm(), 1e-9);
  // A point slightly north is at +x, slightly east at +y, higher up at -z.
  const Eigen::Vector3d north = frame.toLocal({origin.lat + 1e-5, origin.lon, origin.h});
  EXPECT_NEAR(north.x(), 1e-5 * meridianRadius(origin.lat), 1e-3);
  EXPECT_NEAR(north.y(), 0.0, 1e-6);
  const Eigen::Vector3d east = frame.toLocal({origin.lat, origin.lon + 1e-5, origin.h});
  EXPECT_GT(east.y(), 0.0);
  const Eigen::Vector3d up = frame.toLocal({origin.lat, origin.lon, origin.h + 10.0});
  EXPECT_NEAR(up.z(), -10.0, 1e-9);
}

TEST(LocalFrame, RoundTripFarFromOrigin) {
  const LocalFrame frame({30.46 * kDegToRad, 114.47 * kDegToRad, 23.0});
  const Eigen::Vector3d p_w(12000.0, -8000.0, -150.0);
  EXPECT_LT((frame.toLocal(frame.toGeodetic(p_w)) - p_w).norm(), 1e-6);
}

TEST(LocalFrame, GravityFollowsLocalVerticalAwayFromOrigin) {
  const Geodetic origin{30.0 * kDegToRad, 114.0 * kDegToRad, 0.0};
  const LocalFrame frame(origin);
  const Eigen::Vector3d g0 = frame.gravityW(Eigen::Vector3d::Zero());
  EXPECT_NEAR(g0.x(), 0.0, 1e-12);
  EXPECT_NEAR(g0.z(), normalGravity(origin.lat, 0.0), 1e-12);
  // 2 km north the vertical has tilted by about 2000 / R backwards (the down vector gains a -x part).
  const Eigen::Vector3d p(2000.0, 0.0, 0.0);
  const Eigen::Vector3d g = frame.gravityW(p);
  const double tilt = 2000.0 / (meridianRadius(origin.lat));
  EXPECT_NEAR(g.x() / g.norm(), -tilt, 1e-6);
  // And its magnitude is the normal gravity at that point's own latitude and height.
  const Geodetic at = frame.toGeodetic(p);
  EXPECT_NEAR(g.norm(), normalGravity(at.lat, at.h), 1e-12);
}

TEST(LocalFrame, EarthRateInWIsTheOriginEarthRate) {
  const Geodetic origin{60.0 * kDegToRad, 10.0 * kDegToRad, 0.0};
  const LocalFrame frame(origin);
  const Eigen::Vector3d expected = frame.rotationWFromEcef() * Eigen::Vector3d(0, 0, wgs84::kOmegaIe);
  EXPECT_LT((frame.earthRateW() - expected).norm(), 1e-18);
  EXPECT_LT((frame.earthRateW() - earthRateNed(origin.lat)).norm(), 1e-18);
}

}  // namespace
}  // namespace gvins
