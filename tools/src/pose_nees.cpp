#include "gvins/tools/pose_nees.h"

#include <Eigen/Cholesky>

#include "gvins/common/rotation.h"

namespace gvins::tools {

PoseNees poseNees(const StampedPose& est, const StampedPose& truth, const Eigen::Matrix<double, 6, 6>& cov) {
  const Eigen::Matrix3d R_est = est.q.toRotationMatrix();
  const Eigen::Vector3d ep = est.p - truth.p;
  const Eigen::Vector3d et = so3Log(truth.q.toRotationMatrix().transpose() * R_est);
  PoseNees n;
  n.position = ep.dot(cov.topLeftCorner<3, 3>().ldlt().solve(ep));
  const Eigen::Matrix3d C = cov.bottomRightCorner<3, 3>();
  n.attitude = et.dot(C.ldlt().solve(et));
  // Right perturbation in body: the w-frame rotation error is R_est δθ; its vertical part is the heading.
  const Eigen::Vector3d up_b = R_est.transpose().col(2);
  const double e_yaw = up_b.dot(et);
  n.yaw = e_yaw * e_yaw / up_b.dot(C * up_b);
  return n;
}

}  // namespace gvins::tools
