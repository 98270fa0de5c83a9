#pragma once
/// Datasheet units in SI: the one place where a configuration key's unit becomes the SI value the code holds
/// (doc/architecture.md: "SI inside; convert once, in the loader"). Each constant is one unit expressed in SI,
/// so that
///   value_si = value_in_unit * kUnit,   value_in_unit = value_si / kUnit.
/// A reader multiplies once when it loads a key, a writer divides once when it writes one; nothing else
/// converts. Angles: rad; rates: rad/s; specific force: m/s²; time: s.

namespace gvins {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;  ///< 1 deg in rad
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< 1 rad in deg (the inverse, for output in degrees)

// Time.
inline constexpr double kHour = 3600.0;            ///< 1 h in s
inline constexpr double kSqrtHour = 60.0;          ///< √(1 h) in √s: random-walk densities per √h
inline constexpr double kMilliSecond = 1e-3;       ///< 1 ms in s

// Ratios.
inline constexpr double kPpm = 1e-6;               ///< 1 ppm (part per million) as a ratio

// Specific force. Standard gravity here is the unit "g" of accelerometer ranges and g-sensitivities, not the
// gravity of the w frame (earth.h computes that).
inline constexpr double kStandardGravity = 9.80665;  ///< 1 g in m/s² (CGPM 1901)
inline constexpr double kMilliGal = 1e-5;            ///< 1 mGal in m/s² (1 Gal = 1 cm/s²)
/// 1 µg in m/s². The literal, not kStandardGravity * 1e-6: that product rounds to a different double, and the
/// simulator's IMU profiles are specified in this value.
inline constexpr double kMicroG = 9.80665e-6;

// IMU datasheet units (gyro: deg; accelerometer: m/s, mGal).
inline constexpr double kDegPerHour = kDegToRad / kHour;            ///< 1 deg/h in rad/s (bias)
inline constexpr double kDegPerSqrtHour = kDegToRad / kSqrtHour;    ///< 1 deg/√h in rad/√s (angle random walk)
inline constexpr double kMPerSPerSqrtHour = 1.0 / kSqrtHour;        ///< 1 m/s/√h in m/s/√s (velocity random walk)
/// 1 deg/h/√h in rad/s/√s (gyro bias random walk).
inline constexpr double kDegPerHourPerSqrtHour = kDegPerHour / kSqrtHour;
/// 1 mGal/√h in m/s²/√s (accelerometer bias random walk).
inline constexpr double kMilliGalPerSqrtHour = kMilliGal / kSqrtHour;
/// 1 deg/h/g in rad/s per m/s² (gyro g-sensitivity).
inline constexpr double kDegPerHourPerG = kDegPerHour / kStandardGravity;

}  // namespace gvins
