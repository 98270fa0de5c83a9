#include "gvins/estimator/ins_mechanization.h"

#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins {

InsMechanization::InsMechanization(const LocalFrame& frame, InsOptions options)
    : frame_(frame),
      options_(options),
      omega_ie_w_(options.earth_rotation ? frame.earthRateW() : Eigen::Vector3d::Zero()),
      // The origin's normal gravity straight down w (IC-GVINS' constant-gravity model), exact by construction.
      gravity_origin_w_(0.0, 0.0, normalGravity(frame.origin().lat, frame.origin().h)) {}

Eigen::Vector3d InsMechanization::gravity(const Eigen::Vector3d& p_w) const {
  return options_.gravity_at_position ? frame_.gravityW(p_w) : gravity_origin_w_;
}

InsBodyIncrements InsMechanization::bodyIncrements(const ImuSample& prev, const ImuSample& cur) const {
  InsBodyIncrements inc;
  inc.phi_b = cur.dtheta;
  if (options_.coning_sculling && prev.dt > 0.0) {
    // Two-sample coning/sculling (Savage, Strapdown Analytics, ch. 7; as in i2Nav's KF-GINS/OB_GINS) with the
    // previous sample giving the rate slope. For linearly varying rates the exact terms are
    // h³/12 (ω̄ × ω') and h³/12 (ω̄ × f' - ω' × f̄); estimating ω', f' from the two mean rates gives the
    // classic 1/12 coefficient times 2h²/(h_p (h + h_p)), which is 1 for equal intervals.
    const double h = cur.dt;
    const double hp = prev.dt;
    const double k = (2.0 * h * h / (hp * (h + hp))) / 12.0;
    inc.phi_b += k * prev.dtheta.cross(cur.dtheta);
    inc.dvel_sculling_b = k * (prev.dtheta.cross(cur.dvel) + prev.dvel.cross(cur.dtheta));
  }
  // Rotation of the velocity increment within the interval to second order: J_l(Δθ) Δv with
  // J_l ≈ I + ½[Δθ×] + ⅙[Δθ×]², exact to O(h³) for constant rates.
  const Eigen::Vector3d tv = cur.dtheta.cross(cur.dvel);
  inc.dvel_b = cur.dvel + 0.5 * tv + cur.dtheta.cross(tv) / 6.0 + inc.dvel_sculling_b;
  return inc;
}

NavState InsMechanization::propagate(const NavState& s, const ImuSample& prev, const ImuSample& cur,
                                     const ImuCompensation& comp) const {
  return propagateCompensated(s, comp.apply(prev), comp.apply(cur));
}

NavState InsMechanization::propagateCompensated(const NavState& s, const ImuSample& prev,
                                                const ImuSample& cur) const {
  const double dt = cur.dt;
  GVINS_ASSERT(dt > 0.0, "IMU sample with non-positive dt");
  GVINS_ASSERT(std::abs(nsToSeconds(cur.t - s.t) - dt) < 1e-6,
               "state time is not the start of the IMU sample interval");

  const InsBodyIncrements inc = bodyIncrements(prev, cur);
  const Eigen::Matrix3d R0 = s.q_w_b.toRotationMatrix();

  // Specific-force velocity increment in w: ∫ Exp(-ω τ) R0 ΔR(τ) f(τ) dτ, with ΔR the body rotation w.r.t.
  // inertial space since the interval start and Exp(-ω τ) the rotation of w (C_w(t)^w(k-1)). With u = R0 Δv,
  // θ = R0 Δθ (the body increment seen in w) and ζ = ω_ie^w dt, the expansion for constant rates to second order is
  //   u + ½ (θ - ζ) × u + ⅙ [θ × (θ × u) + ζ × (ζ × u) - 2 ζ × (θ × u)],
  // plus the sculling part (rate variation) rotated by R0. i2Nav's ½(I + C_ww) R0 (Δv + ½ Δθ × Δv) equals it to
  // first order; its second-order error (1/12)(ζ×ζ×u + ζ×θ×u) + ⅙ θ×θ×u is 2e-9 m/s per step for 0.1 rad/s turns
  // at 200 Hz (4e-7 m/s^2 of systematic acceleration error), and for a static IMU it does not cancel exactly.
  // At rest θ = ζ and the expression is exactly u (the Earth rotation of w and the gyro's Earth rate cancel).
  const Eigen::Vector3d u = R0 * cur.dvel;
  const Eigen::Vector3d th = R0 * cur.dtheta;
  const Eigen::Vector3d zeta = omega_ie_w_ * dt;
  const Eigen::Vector3d thu = th.cross(u);
  const Eigen::Vector3d dv_sf = u + 0.5 * (thu - zeta.cross(u)) +
                                (th.cross(thu) + zeta.cross(zeta.cross(u)) - 2.0 * zeta.cross(thu)) / 6.0 +
                                R0 * inc.dvel_sculling_b;
  // Rotation of w w.r.t. inertial space over the interval: C_w(k)^w(k-1) = Exp(-ω_ie^w dt).
  const Eigen::Quaterniond q_ww = options_.earth_rotation ? quatExp(-zeta) : Eigen::Quaterniond::Identity();

  // Gravity at the mid-interval position and Coriolis at the mid-interval velocity (extrapolated): the midpoint
  // rule is second-order accurate, a start-of-interval evaluation only first-order.
  const Eigen::Vector3d p_mid = s.p_w_b + 0.5 * dt * s.v_w_b;
  const Eigen::Vector3d g_mid = gravity(p_mid);
  const Eigen::Vector3d v_mid = s.v_w_b + 0.5 * (dv_sf + (g_mid - 2.0 * omega_ie_w_.cross(s.v_w_b)) * dt);
  const Eigen::Vector3d dv = dv_sf + (g_mid - 2.0 * omega_ie_w_.cross(v_mid)) * dt;

  NavState out;
  out.t = cur.t;
  out.v_w_b = s.v_w_b + dv;
  // Trapezoid position: exact for linear velocity within the interval.
  out.p_w_b = s.p_w_b + 0.5 * dt * (s.v_w_b + out.v_w_b);
  // q_w_b(k) = Exp(-ω dt) ⊗ q_w_b(k-1) ⊗ Exp(φ): body rotation w.r.t. inertial on the right, w rotation on the left.
  out.q_w_b = (q_ww * s.q_w_b * quatExp(inc.phi_b)).normalized();
  return out;
}

}  // namespace gvins
