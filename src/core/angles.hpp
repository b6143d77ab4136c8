#pragma once
/// Angle helpers. All angles in radians; degrees appear only at input boundaries.

#include <cmath>

namespace navbed {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to [-pi, pi). Exact for inputs already in range; finite input required.
inline double WrapToPi(double angle_rad) {
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

/// Signed smallest rotation from `from_rad` to `to_rad`, in [-pi, pi).
inline double AngleDifference(double to_rad, double from_rad) {
  return WrapToPi(to_rad - from_rad);
}

inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace navbed
