#pragma once
/// Alignment of an estimated trajectory to the truth before absolute errors are computed.
/// Umeyama (IEEE TPAMI 13(4), 1991) on positions only, as evo (core/geometry.py umeyama_alignment) and
/// rpg_trajectory_evaluation (align_utils.py) do; orientations play no part in the fit.

#include <Eigen/Core>
#include <string>
#include <functional>
#include <vector>

#include "gvins/common/io/tum_trajectory.h"

namespace gvins::tools {

/// Alignment models.
enum class AlignmentMode {
  kNone,    ///< identity (GNSS-fused output already lives in the truth frame w)
  kSe3,     ///< Umeyama rotation + translation on positions (evo -a, rpg se3)
  kSim3,    ///< Umeyama with scale (evo -as, rpg sim3); scale from the estimate's variance
  kPosYaw,  ///< 4-DoF: rotation about the z axis of w + translation, all frames (rpg posyaw)
  kOrigin,  ///< T_truth,0 · T_est,0⁻¹ from the first pose, orientation included (evo --align_origin)
};

/// Name used on the command line: none, se3, sim3, posyaw, origin.
const char* alignmentModeName(AlignmentMode mode);
/// Parses a name of alignmentModeName; throws InputError (field "--align") otherwise.
AlignmentMode parseAlignmentMode(const std::string& name);

/// A similarity transform applied as evo does: p' = R (s p) + t, R' = R R_est.
struct Sim3Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< rotation est frame -> truth frame
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      ///< translation (m, truth frame)
  double scale = 1.0;                               ///< scale (1 unless sim3)

  /// Applies the transform to a pose (position scaled, then rotated and shifted; orientation rotated).
  StampedPose apply(const StampedPose& pose) const;
};

/// Umeyama alignment of positions `est` onto `truth` (same length, paired): minimizes
/// Σ‖truth_i − (R s est_i + t)‖². With `with_scale` false, s = 1. Throws InputError if fewer than 2
/// points, or if the cross-covariance has fewer than 2 non-zero singular values (all points collinear or
/// equal), as evo does ("Degenerate covariance rank").
Sim3Transform umeyamaAlignment(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& truth,
                               bool with_scale);

/// Yaw-only alignment (rpg align_utils get_best_yaw over all frames): the rotation Rz(θ) about the z axis of
/// w and the translation that best map the centred est positions onto the centred truth positions;
/// θ = atan2(Σ (e_x g_y − e_y g_x), Σ (e_x g_x + e_y g_y)). Throws InputError for fewer than 1 point.
Sim3Transform posYawAlignment(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& truth);

/// Visits `n` position pairs (estimate, truth) in one fixed order, as often as asked.
using PositionPairSource =
    std::function<void(const std::function<void(const Eigen::Vector3d& est, const Eigen::Vector3d& truth)>&)>;
/// The same alignment over pairs that are not held in vectors (a spilled trajectory: PosePairSpill), in two passes
/// over `pairs` (the means, then the centred sums): the vector form above is this one, so both give the same bits.
Sim3Transform posYawAlignment(std::size_t n, const PositionPairSource& pairs);

/// First-pose alignment: T = T_truth,0 · T_est,0⁻¹ (orientation included).
Sim3Transform originAlignment(const StampedPose& est0, const StampedPose& truth0);

/// Computes the alignment of the associated (paired, same length, non-empty) trajectories.
Sim3Transform computeAlignment(const std::vector<StampedPose>& est, const std::vector<StampedPose>& truth,
                               AlignmentMode mode);

/// Applies `transform` to every pose.
std::vector<StampedPose> applyAlignment(const Sim3Transform& transform, const std::vector<StampedPose>& poses);

}  // namespace gvins::tools
