#pragma once
/// WGS84 Earth model: radii, normal gravity, Earth rate, geodetic <-> ECEF <-> local NED.
/// Frames: e = ECEF; n = local-level NED at a point; w = the fixed navigation frame, local NED at the origin
/// (DESIGN §3). w is Earth-fixed, so ω_ie expressed in w is one constant vector everywhere.

#include <Eigen/Core>

namespace gvins {

/// WGS84 constants (NIMA TR8350.2).
namespace wgs84 {
inline constexpr double kA = 6378137.0;                    ///< semi-major axis (m)
inline constexpr double kF = 1.0 / 298.257223563;          ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);             ///< first eccentricity squared
inline constexpr double kB = kA * (1.0 - kF);              ///< semi-minor axis (m)
inline constexpr double kOmegaIe = 7.2921151467e-5;        ///< Earth rotation rate (rad/s)
inline constexpr double kGM = 3.986004418e14;              ///< gravitational constant (m^3/s^2)
}  // namespace wgs84

/// Geodetic position: latitude and longitude in rad, ellipsoidal height in m.
struct Geodetic {
  double lat = 0.0;
  double lon = 0.0;
  double h = 0.0;
};

/// Meridian radius of curvature R_M(φ) (m).
double meridianRadius(double lat);
/// Prime-vertical radius of curvature R_N(φ) (m).
double primeVerticalRadius(double lat);

/// Normal gravity magnitude (m/s^2) at geodetic latitude φ (rad) and height h (m): the formula of DESIGN §3
/// (the i2Nav Earth model; includes the centrifugal part, points along the ellipsoid normal, downwards).
double normalGravity(double lat, double h);

/// Earth rotation rate expressed in the local NED frame at latitude φ: [ω cos φ, 0, -ω sin φ] (rad/s).
Eigen::Vector3d earthRateNed(double lat);
/// Transport rate ω_en^n (rad/s) of a point moving with NED velocity v_ned at (φ, h).
Eigen::Vector3d transportRateNed(double lat, double h, const Eigen::Vector3d& v_ned);

/// Geodetic to ECEF (m).
Eigen::Vector3d geodeticToEcef(const Geodetic& g);
/// ECEF to geodetic. Iterative, converged to < 1e-12 rad and < 1e-6 m everywhere including near the poles.
Geodetic ecefToGeodetic(const Eigen::Vector3d& r_e);

/// Rotation C_n^e: local NED at (φ, λ) to ECEF (columns are the N, E, D directions in ECEF).
Eigen::Matrix3d rotationEcefFromNed(double lat, double lon);

/// The fixed navigation frame w: local NED at an origin. Converts positions and gives the position-dependent
/// gravity vector, so mechanization stays exact far from the origin.
class LocalFrame {
 public:
  LocalFrame() : LocalFrame(Geodetic{}) {}
  explicit LocalFrame(const Geodetic& origin);

  const Geodetic& origin() const { return origin_; }

  /// Position in w (m) of a geodetic point.
  Eigen::Vector3d toLocal(const Geodetic& g) const;
  /// Geodetic point of a position in w.
  Geodetic toGeodetic(const Eigen::Vector3d& p_w) const;
  /// Position in w of an ECEF point, and back.
  Eigen::Vector3d ecefToLocal(const Eigen::Vector3d& r_e) const;
  Eigen::Vector3d localToEcef(const Eigen::Vector3d& p_w) const;

  /// R_w_e: ECEF to w.
  const Eigen::Matrix3d& rotationWFromEcef() const { return R_w_e_; }
  /// R_w_n: the local NED frame at a point (given in w) to w. Identity at the origin.
  Eigen::Matrix3d rotationWFromNed(const Eigen::Vector3d& p_w) const;
  /// Normal gravity vector in w at a position in w: the local normal gravity along the local down direction.
  Eigen::Vector3d gravityW(const Eigen::Vector3d& p_w) const;
  /// Earth rotation rate ω_ie expressed in w (constant: w is Earth-fixed).
  const Eigen::Vector3d& earthRateW() const { return omega_ie_w_; }

 private:
  Geodetic origin_;
  Eigen::Vector3d r_e_origin_;
  Eigen::Matrix3d R_w_e_;
  Eigen::Vector3d omega_ie_w_;
};

}  // namespace gvins
