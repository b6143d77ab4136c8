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

/// How far ApproxAtan2 may be from std::atan2, rad (its polynomial's own error is 1.7e-6; the
/// rest is room for rounding).
inline constexpr double kApproxAtan2ErrorRad = 2e-6;

/// atan2(y, x) to within kApproxAtan2ErrorRad, in [-pi, pi] (0 at the origin), inline and
/// without libm: for callers that only need an angle's neighbourhood and widen it by that much
/// (an odd polynomial of degree 11 in the octant's tangent, fitted on [0, 1] by weighted least
/// squares for the least maximum error).
inline double ApproxAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  const bool steep = ay > ax;
  const double z = steep ? ax / ay : ay / ax;  // in [0, 1]
  const double z2 = z * z;
  double a = z * (0.9999772189525135 +
                  z2 * (-0.33262282447671465 +
                        z2 * (0.19354035130661124 +
                              z2 * (-0.11642641034289812 +
                                    z2 * (0.05264726310067455 + z2 * -0.011719096968011114)))));
  if (steep) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return std::signbit(y) ? -a : a;  // as atan2 has it for y = -0 too
}

inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace navbed
