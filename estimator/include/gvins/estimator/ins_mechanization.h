#pragma once
/// Precise strapdown INS mechanization in the fixed world frame w (local NED at the origin), paper eq. (1)
/// (Niu, Tang, Zhang, Fan, Liu, "IC-GVINS", IEEE RA-L 2023; Tang et al., IEEE Sensors J. 2022 [5] there):
///   dp/dt = v,   dv/dt = R_w_b f^b + g^w(p) - 2 [ω_ie^w ×] v,   dq/dt = ½ q ⊗ [0, ω_ib^b - R_w_b^T ω_ie^w].
/// w is Earth-fixed, so ω_ie^w is one constant vector; g^w(p) is the normal gravity (incl. centrifugal part) at
/// the current position, so the model is exact at any distance from the origin. Derivation, discretization and
/// error budget: doc/ins_mechanization.md.

#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/measurements.h"
#include "gvins/common/nav_state.h"
#include "gvins/estimator/imu_compensation.h"

namespace gvins {

/// Options of the mechanization. Each flag switches a term of the one implementation (ablation studies).
struct InsOptions {
  /// Earth rotation: the rotation of w w.r.t. inertial space in the attitude update and in the rotation of the
  /// velocity increment, and the Coriolis acceleration. Off: the gyro output is taken as ω_wb (VINS-style).
  bool earth_rotation = true;
  /// Gravity evaluated at the (mid-interval) position; false: the constant origin gravity g^w(0), as IC-GVINS.
  bool gravity_at_position = true;
  /// Two-sample coning and sculling corrections from the previous sample (i2Nav / Savage). Off: single-sample
  /// (still includes the first-order rotation correction ½ Δθ × Δv).
  bool coning_sculling = true;
};

/// The per-step velocity and attitude increments of one mechanization step, exposed for tests and for the
/// preintegration (which needs the same body-frame corrections).
struct InsBodyIncrements {
  /// Δv_f (m/s) in frame b(k-1): Δv + ½Δθ×Δv + ⅙Δθ×(Δθ×Δv) + sculling — the velocity increment w.r.t. an
  /// inertial frame aligned with b(k-1), second-order accurate; the Earth rotation of w is NOT in it.
  Eigen::Vector3d dvel_b = Eigen::Vector3d::Zero();
  /// The two-sample sculling part of dvel_b alone (m/s), frame b(k-1).
  Eigen::Vector3d dvel_sculling_b = Eigen::Vector3d::Zero();
  /// Coning-corrected rotation vector of b(k) w.r.t. b(k-1), relative to inertial space (rad).
  Eigen::Vector3d phi_b = Eigen::Vector3d::Zero();
};

/// Strapdown mechanization. Stateless apart from the frame and options: every call maps one state to the next,
/// so the same object serves the real-time INS, re-mechanization after feedback and tests.
class InsMechanization {
 public:
  /// `frame` gives ω_ie^w and g^w(p); it is copied.
  explicit InsMechanization(const LocalFrame& frame, InsOptions options = {});

  /// Propagates `s` over the interval of `cur` (from cur.t - cur.dt to cur.t); the result has t = cur.t.
  /// `s.t` must be the start of that interval (within 1 µs). `prev` is the sample before `cur` (its interval ends
  /// where cur's begins), used only for coning/sculling; pass a sample with dt <= 0 when there is none.
  /// Both samples are compensated with `comp` here (raw increments in, never compensate twice).
  NavState propagate(const NavState& s, const ImuSample& prev, const ImuSample& cur,
                     const ImuCompensation& comp) const;
  /// Same with bias compensation only.
  NavState propagate(const NavState& s, const ImuSample& prev, const ImuSample& cur, const ImuBias& bias) const {
    return propagate(s, prev, cur, ImuCompensation(bias));
  }
  /// Same on already compensated increments.
  NavState propagateCompensated(const NavState& s, const ImuSample& prev, const ImuSample& cur) const;

  /// Body-frame increments with coning/sculling from two compensated samples (prev may have dt <= 0).
  /// For unequal intervals the two-sample correction is rescaled by 2h²/(h_p (h + h_p)), the exact factor for
  /// rates that vary linearly in time (h = cur.dt, h_p = prev.dt); it is 1 for equal intervals.
  InsBodyIncrements bodyIncrements(const ImuSample& prev, const ImuSample& cur) const;

  /// Gravity vector in w (m/s^2) used at position p_w (m), according to the options.
  Eigen::Vector3d gravity(const Eigen::Vector3d& p_w) const;
  /// ω_ie^w (rad/s) used by the mechanization: the Earth rate, or zero with earth_rotation = false.
  const Eigen::Vector3d& earthRate() const { return omega_ie_w_; }

  const LocalFrame& frame() const { return frame_; }
  const InsOptions& options() const { return options_; }

 private:
  LocalFrame frame_;
  InsOptions options_;
  Eigen::Vector3d omega_ie_w_;
  Eigen::Vector3d gravity_origin_w_;
};

}  // namespace gvins
