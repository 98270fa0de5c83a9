#include "gvins/common/nav_state.h"

#include "gvins/common/rotation.h"

namespace gvins {

NavState NavState::boxplus(const Eigen::Matrix<double, 9, 1>& d) const {
  NavState s = *this;
  s.p_w_b += d.segment<3>(0);
  s.v_w_b += d.segment<3>(3);
  s.q_w_b = (q_w_b * quatExp(d.segment<3>(6))).normalized();
  return s;
}

Eigen::Matrix<double, 9, 1> NavState::boxminus(const NavState& other) const {
  Eigen::Matrix<double, 9, 1> d;
  d.segment<3>(0) = p_w_b - other.p_w_b;
  d.segment<3>(3) = v_w_b - other.v_w_b;
  d.segment<3>(6) = quatLog(other.q_w_b.conjugate() * q_w_b);
  return d;
}

}  // namespace gvins
