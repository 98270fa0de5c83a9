#include "gvins/estimator/first_estimate_factor.h"

#include <stdexcept>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/estimator/pose_manifold.h"

namespace gvins {

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

FirstEstimateFactor::FirstEstimateFactor(std::shared_ptr<ceres::CostFunction> inner,
                                         std::vector<FirstEstimate> estimates)
    : inner_(std::move(inner)), estimates_(std::move(estimates)) {
  if (!inner_) throw std::invalid_argument("FirstEstimateFactor: no inner cost function");
  const std::vector<int32_t>& sizes = inner_->parameter_block_sizes();
  if (estimates_.size() != sizes.size())
    throw std::invalid_argument("FirstEstimateFactor: one first estimate per parameter block");
  for (size_t i = 0; i < sizes.size(); ++i) {
    const FirstEstimate& e = estimates_[i];
    if (e.pose && sizes[i] != kPoseAmbientSize)
      throw std::invalid_argument("FirstEstimateFactor: a pose block has 7 parameters");
    if (e.value && static_cast<int>(e.value->size()) != sizes[i])
      throw std::invalid_argument("FirstEstimateFactor: a first estimate has the block's size");
  }
  set_num_residuals(inner_->num_residuals());
  *mutable_parameter_block_sizes() = sizes;
}

bool FirstEstimateFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  if (!inner_->Evaluate(parameters, residuals, nullptr)) return false;
  if (jacobians == nullptr) return true;
  const size_t n = estimates_.size();
  std::vector<const double*> at_first(parameters, parameters + n);
  for (size_t i = 0; i < n; ++i)
    if (estimates_[i].value) at_first[i] = estimates_[i].value->data();
  std::vector<double> scratch(static_cast<size_t>(num_residuals()));
  if (!inner_->Evaluate(at_first.data(), scratch.data(), jacobians)) return false;
  PoseManifold manifold;
  const int rows = num_residuals();
  for (size_t i = 0; i < n; ++i) {
    const FirstEstimate& e = estimates_[i];
    if (jacobians[i] == nullptr || !e.value || !e.pose) continue;
    // Ambient at x_f → tangent at x_f → ambient at the current x (see the header).
    Eigen::Map<RowMajor> ambient(jacobians[i], rows, kPoseAmbientSize);
    Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus_f;
    manifold.PlusJacobian(e.value->data(), plus_f.data());
    const Eigen::Matrix<double, Eigen::Dynamic, 6> tangent = ambient * plus_f;
    const Eigen::Quaterniond q(parameters[i][6], parameters[i][3], parameters[i][4], parameters[i][5]);
    poseTangentToAmbient<Eigen::Dynamic>(tangent, q.normalized(), jacobians[i]);
  }
  return true;
}

}  // namespace gvins
