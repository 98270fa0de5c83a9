#include "gvins/tools/trajectory_alignment.h"

#include <Eigen/SVD>
#include <cmath>

#include "gvins/common/error.h"

namespace gvins::tools {

const char* alignmentModeName(AlignmentMode mode) {
  switch (mode) {
    case AlignmentMode::kNone:
      return "none";
    case AlignmentMode::kSe3:
      return "se3";
    case AlignmentMode::kSim3:
      return "sim3";
    case AlignmentMode::kPosYaw:
      return "posyaw";
    case AlignmentMode::kOrigin:
      return "origin";
  }
  return "?";
}

AlignmentMode parseAlignmentMode(const std::string& name) {
  for (AlignmentMode m : {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3, AlignmentMode::kPosYaw,
                          AlignmentMode::kOrigin}) {
    if (name == alignmentModeName(m)) return m;
  }
  throw InputError("--align: unknown alignment '" + name + "' (none, se3, sim3, posyaw, origin)");
}

StampedPose Sim3Transform::apply(const StampedPose& pose) const {
  StampedPose out = pose;
  out.p = R * (scale * pose.p) + t;
  const Eigen::Matrix3d R_w_b = R * pose.q.toRotationMatrix();
  out.q = Eigen::Quaterniond(R_w_b).normalized();
  return out;
}

Sim3Transform umeyamaAlignment(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& truth,
                               bool with_scale) {
  GVINS_ASSERT(est.size() == truth.size(), "Umeyama needs paired point sets");
  if (est.size() < 2) throw InputError("--align: Umeyama alignment needs at least 2 associated poses");
  const double n = static_cast<double>(est.size());
  Eigen::Vector3d mean_x = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_y = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < est.size(); ++k) {
    mean_x += est[k];
    mean_y += truth[k];
  }
  mean_x /= n;
  mean_y /= n;
  // Umeyama 1991, eqs. 36-42: sigma_x² of the source (estimate), cov = (1/n) Σ (y − ȳ)(x − x̄)ᵀ.
  double sigma_x = 0.0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < est.size(); ++k) {
    const Eigen::Vector3d dx = est[k] - mean_x;
    const Eigen::Vector3d dy = truth[k] - mean_y;
    sigma_x += dx.squaredNorm();
    cov += dy * dx.transpose();
  }
  sigma_x /= n;
  cov /= n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  // evo raises when fewer than m−1 singular values are non-zero; a relative threshold keeps the test
  // independent of the units and of rounding noise in exactly collinear data.
  int rank = 0;
  for (int k = 0; k < 3; ++k) rank += d(k) > 1e-12 * std::max(d(0), 1e-300) ? 1 : 0;
  if (d(0) <= 0.0 || rank < 2) {
    throw InputError("--align: degenerate covariance rank (positions collinear), Umeyama alignment is not possible");
  }
  const Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (U.determinant() * V.determinant() < 0.0) S(2, 2) = -1.0;
  Sim3Transform T;
  T.R = U * S * V.transpose();
  T.scale = with_scale ? (d.asDiagonal() * S).trace() / sigma_x : 1.0;
  T.t = mean_y - T.scale * T.R * mean_x;
  return T;
}

Sim3Transform posYawAlignment(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& truth) {
  GVINS_ASSERT(est.size() == truth.size(), "posyaw alignment needs paired point sets");
  return posYawAlignment(est.size(), [&](const auto& visit) {
    for (std::size_t k = 0; k < est.size(); ++k) visit(est[k], truth[k]);
  });
}

Sim3Transform posYawAlignment(std::size_t count, const PositionPairSource& pairs) {
  if (count == 0) throw InputError("--align: posyaw alignment needs at least 1 associated pose");
  const double n = static_cast<double>(count);
  Eigen::Vector3d mean_x = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_y = Eigen::Vector3d::Zero();
  pairs([&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    mean_x += x;
    mean_y += y;
  });
  mean_x /= n;
  mean_y /= n;
  // Maximize Σ g_cᵀ Rz(θ) e_c (= trace(Rz C), C = Σ e_c g_cᵀ; rpg get_best_yaw).
  double s = 0.0;
  double c = 0.0;
  pairs([&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    const Eigen::Vector3d e = x - mean_x;
    const Eigen::Vector3d g = y - mean_y;
    s += e.x() * g.y() - e.y() * g.x();
    c += e.x() * g.x() + e.y() * g.y();
  });
  const double theta = std::atan2(s, c);
  Sim3Transform T;
  T.R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.t = mean_y - T.R * mean_x;
  return T;
}

Sim3Transform originAlignment(const StampedPose& est0, const StampedPose& truth0) {
  Sim3Transform T;
  T.R = truth0.q.toRotationMatrix() * est0.q.toRotationMatrix().transpose();
  T.t = truth0.p - T.R * est0.p;
  return T;
}

Sim3Transform computeAlignment(const std::vector<StampedPose>& est, const std::vector<StampedPose>& truth,
                               AlignmentMode mode) {
  GVINS_ASSERT(est.size() == truth.size() && !est.empty(), "alignment needs non-empty paired trajectories");
  std::vector<Eigen::Vector3d> x, y;
  x.reserve(est.size());
  y.reserve(truth.size());
  for (std::size_t k = 0; k < est.size(); ++k) {
    x.push_back(est[k].p);
    y.push_back(truth[k].p);
  }
  switch (mode) {
    case AlignmentMode::kNone:
      return Sim3Transform{};
    case AlignmentMode::kSe3:
      return umeyamaAlignment(x, y, false);
    case AlignmentMode::kSim3:
      return umeyamaAlignment(x, y, true);
    case AlignmentMode::kPosYaw:
      return posYawAlignment(x, y);
    case AlignmentMode::kOrigin:
      return originAlignment(est.front(), truth.front());
  }
  GVINS_ASSERT(false, "unhandled alignment mode");
  return Sim3Transform{};
}

std::vector<StampedPose> applyAlignment(const Sim3Transform& transform, const std::vector<StampedPose>& poses) {
  std::vector<StampedPose> out;
  out.reserve(poses.size());
  for (const StampedPose& p : poses) out.push_back(transform.apply(p));
  return out;
}

}  // namespace gvins::tools
