#pragma once
/// Planar geometry vocabulary shared by every module: points, poses, twists and grid cells.
/// Frames follow REP-103 (x forward, y left, yaw counter-clockwise from +x); units are SI.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/angles.hpp"

namespace navbed {

/// A point or vector in the plane, metres unless a name says otherwise.
using Vec2 = Eigen::Vector2d;

/// A planar pose: position in metres and heading in radians (counter-clockwise from +x).
struct Pose2 {
  Vec2 p_m = Vec2::Zero();  ///< position, m
  double yaw_rad = 0.0;     ///< heading, rad; not necessarily wrapped
};

/// The signed smallest turn from `pose`'s heading to the direction of `target_m`, rad, in
/// [-pi, pi) (0 when the target is at the pose: atan2(0, 0)).
inline double HeadingErrorTo(const Pose2& pose, const Vec2& target_m) {
  const Vec2 to = target_m - pose.p_m;
  return AngleDifference(std::atan2(to.y(), to.x()), pose.yaw_rad);
}

/// `v` turned by the angle whose cosine and sine are given (counter-clockwise). The lidar's
/// beams and the rolling window's beam directions are both this of the same unit vectors
/// (UnitVectors of the beam angles), so they agree to the bit.
inline Vec2 Rotated(const Vec2& v, double cos_a, double sin_a) {
  return Vec2(cos_a * v.x() - sin_a * v.y(), sin_a * v.x() + cos_a * v.y());
}

/// (cos a, sin a) for each angle a, in order.
inline std::vector<Vec2> UnitVectors(const std::vector<double>& angles_rad) {
  std::vector<Vec2> units;
  units.reserve(angles_rad.size());
  for (const double a : angles_rad) units.emplace_back(std::cos(a), std::sin(a));
  return units;
}

/// A planar body twist of a differential-drive robot: forward speed and yaw rate.
struct Twist2 {
  double v_mps = 0.0;     ///< linear speed along the body x axis, m/s
  double w_radps = 0.0;   ///< yaw rate, rad/s, counter-clockwise positive
};

/// A grid cell index: column i and row j, j counted from the bottom of the map (DESIGN.md).
/// Grid indices are always integers; a cell's centre in metres comes from its grid.
struct Cell {
  int i = 0;  ///< column, 0 at the left edge
  int j = 0;  ///< row, 0 at the bottom edge

  friend bool operator==(Cell a, Cell b) { return a.i == b.i && a.j == b.j; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
  /// Lexicographic (j, then i) order, so sorted cells read like rows of the map.
  friend bool operator<(Cell a, Cell b) { return a.j != b.j ? a.j < b.j : a.i < b.i; }
};

/// Distance from point p to the segment a-b (a point when a == b).
/// Whether the segment from `origin` along unit `direction` for `length_m` may meet the disc
/// of `radius_m` around `centre`: false only when it certainly does not (the disc grown by a
/// relative 1e-9 and an absolute 1e-12, far beyond any rounding). A cheap cull before an
/// exact test that it never changes.
inline bool SegmentMayMeetDisc(const Vec2& origin, const Vec2& direction, double length_m,
                               const Vec2& centre, double radius_m) {
  const double r = radius_m * (1.0 + 1e-9) + 1e-12;
  const Vec2 offset = centre - origin;
  const double along = offset.dot(direction);
  if (along < -r || along - r > length_m) return false;
  return offset.squaredNorm() - along * along <= r * r;
}

inline double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  double t = length_sq > 0.0 ? (p - a).dot(ab) / length_sq : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (a + t * ab - p).norm();
}

}  // namespace navbed

template <>
struct std::hash<navbed::Cell> {
  std::size_t operator()(navbed::Cell c) const noexcept {
    return std::hash<std::uint64_t>{}((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.i))
                                       << 32) |
                                      static_cast<std::uint32_t>(c.j));
  }
};
