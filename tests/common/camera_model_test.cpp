#include "gvins/common/camera_model.h"

#include <gtest/gtest.h>

#include "gvins/common/error.h"

namespace gvins {
namespace {

// The IC-GVINS-like camera (1280x1024, fx ≈ 787) with realistic barrel distortion and tangential terms.
CameraIntrinsics realisticIntrinsics() {
  CameraIntrinsics k;
  k.width = 1280;
  k.height = 1024;
  k.fx = 787.0;
  k.fy = 785.5;
  k.cx = 640.3;
  k.cy = 511.2;
  k.k1 = -0.28;
  k.k2 = 0.09;
  k.p1 = 3e-4;
  k.p2 = -2e-4;
  k.k3 = -0.01;
  return k;
}

TEST(CameraModel, PinholeProjectsWithPixelCentreConvention) {
  CameraIntrinsics k;
  k.fx = 500.0;
  k.fy = 400.0;
  k.cx = 319.5;
  k.cy = 239.5;
  const CameraModel cam(k);
  Eigen::Vector2d uv;
  ASSERT_TRUE(cam.project(Eigen::Vector3d(0.0, 0.0, 3.0), &uv));
  EXPECT_DOUBLE_EQ(uv.x(), 319.5);
  EXPECT_DOUBLE_EQ(uv.y(), 239.5);
  ASSERT_TRUE(cam.project(Eigen::Vector3d(1.0, -0.5, 2.0), &uv));
  EXPECT_DOUBLE_EQ(uv.x(), 319.5 + 250.0);
  EXPECT_DOUBLE_EQ(uv.y(), 239.5 - 100.0);
  EXPECT_FALSE(cam.project(Eigen::Vector3d(1.0, 0.0, -1.0), &uv));
  EXPECT_TRUE(cam.inImage(Eigen::Vector2d(-0.4, 479.4)));
  EXPECT_FALSE(cam.inImage(Eigen::Vector2d(-0.6, 100.0)));
}

TEST(CameraModel, ProjectUnprojectRoundTripOverTheImage) {
  const CameraModel cam(realisticIntrinsics());
  for (double v = 0.0; v <= 1023.0; v += 73.0) {
    for (double u = 0.0; u <= 1279.0; u += 91.0) {
      const Eigen::Vector2d uv(u, v);
      const Eigen::Vector3d bearing = cam.unproject(uv);
      EXPECT_NEAR(bearing.norm(), 1.0, 1e-12);
      Eigen::Vector2d uv_back;
      ASSERT_TRUE(cam.project(7.3 * bearing, &uv_back));
      EXPECT_NEAR((uv_back - uv).norm(), 0.0, 1e-7) << "at " << u << ", " << v;
    }
  }
}

TEST(CameraModel, UndistortPixelInvertsDistortPixel) {
  const CameraModel cam(realisticIntrinsics());
  for (double v = -0.5; v <= 1023.5; v += 127.9) {
    for (double u = -0.5; u <= 1279.5; u += 159.9) {
      bool converged = false;
      const Eigen::Vector2d ideal = cam.undistortPixel(Eigen::Vector2d(u, v), &converged);
      EXPECT_TRUE(converged);
      EXPECT_NEAR((cam.distortPixel(ideal) - Eigen::Vector2d(u, v)).norm(), 0.0, 1e-8);
    }
  }
  // Barrel distortion: the corner's ideal pixel lies outside the image (hence the render margin).
  const Eigen::Vector2d corner = cam.undistortPixel(Eigen::Vector2d(-0.5, -0.5));
  EXPECT_LT(corner.x(), -10.0);
  EXPECT_LT(corner.y(), -10.0);
}

TEST(CameraModel, ProjectionJacobianMatchesCentralDifferences) {
  const CameraModel cam(realisticIntrinsics());
  const Eigen::Vector3d points[] = {{0.3, -0.2, 2.0}, {-1.5, 1.1, 3.0}, {4.0, 3.0, 5.5}, {0.0, 0.0, 1.0}};
  const double h = 1e-6;  // m; central differences, truncation error O(h²)
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector2d uv;
    Eigen::Matrix<double, 2, 3> J;
    ASSERT_TRUE(cam.project(p, &uv, &J));
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d dp = Eigen::Vector3d::Zero();
      dp(i) = h;
      Eigen::Vector2d plus;
      Eigen::Vector2d minus;
      ASSERT_TRUE(cam.project(p + dp, &plus));
      ASSERT_TRUE(cam.project(p - dp, &minus));
      const Eigen::Vector2d numeric = (plus - minus) / (2.0 * h);
      EXPECT_NEAR((numeric - J.col(i)).norm(), 0.0, 1e-5 * (1.0 + J.col(i).norm())) << "column " << i;
    }
  }
}

TEST(CameraModel, DistortionJacobianMatchesCentralDifferences) {
  const CameraModel cam(realisticIntrinsics());
  const Eigen::Vector2d xy(0.41, -0.37);
  Eigen::Matrix2d J;
  cam.distortNormalized(xy, &J);
  const double h = 1e-7;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    d(i) = h;
    const Eigen::Vector2d numeric = (cam.distortNormalized(xy + d) - cam.distortNormalized(xy - d)) / (2.0 * h);
    EXPECT_NEAR((numeric - J.col(i)).norm(), 0.0, 1e-7);
  }
}

TEST(CameraModel, InvalidIntrinsicsAreInputErrors) {
  CameraIntrinsics k;
  k.fx = 0.0;
  EXPECT_THROW(CameraModel{k}, InputError);
  k = CameraIntrinsics{};
  k.width = 0;
  EXPECT_THROW(CameraModel{k}, InputError);
  try {
    CameraIntrinsics bad;
    bad.fy = -1.0;
    bad.validate("sensors.yaml: cam0");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.yaml: cam0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gvins
