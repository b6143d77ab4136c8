#pragma once
/// A robot's convex footprint (robot frame: x ahead, y to the left; the centre of rotation at
/// the origin, strictly inside) and a conservative clearance of it against any 1-Lipschitz lower
/// bound of the distance to obstacles (a distance field's lookup).
///
/// SurfaceLowerBound checks the outline's edges, not the inside: an obstacle can only be inside
/// a footprint that crossed it, and collision checks along a motion step at a spacing that an
/// obstacle cell cannot cross whole (the rollouts' 0.05 s; a cell is 0.05 m or more). Each edge
/// is split in halves while it matters: a segment of length l whose ends have clearances ca and
/// cb is at least (ca + cb - l) / 2 from every obstacle (the triangle inequality), and a split
/// costs one query, its midpoint's, shared by both halves. A segment is accepted once
/// that bound reaches `enough` (the caller's saturation) or the segment is at most
/// kFootprintMinSegmentM long, so the result is the true clearance of the outline less at most
/// kFootprintMinSegmentM / 2 (against an exact distance function; plus the function's own
/// shortfall against a lookup), or at least `enough`.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace navbed {

/// The smallest edge segment SurfaceLowerBound splits down to, m: the bound's slack is half of it.
inline constexpr double kFootprintMinSegmentM = 0.02;

class ConvexFootprint {
 public:
  /// Why `vertices` are not a footprint (fewer than 3, not convex, the origin not strictly
  /// inside, not finite), or nullopt. Either winding is accepted.
  static std::optional<std::string> Problem(const std::vector<Vec2>& vertices);
  /// Precondition: !Problem(vertices). Stored counter-clockwise.
  explicit ConvexFootprint(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// The farthest vertex from the origin, m: the disc that holds the footprint in any heading.
  double circumscribed_m() const { return circumscribed_m_; }
  /// The nearest edge to the origin, m: the disc inside the footprint.
  double inscribed_m() const { return inscribed_m_; }

  /// A lower bound of the distance from the footprint at `pose` (cos and sin of its heading
  /// given) grown by `padding_m` to the nearest obstacle (<= 0: they may touch), from
  /// `clearance` (a lower bound of a point's distance to the nearest obstacle, 1-Lipschitz);
  /// see the file's comment for how tight.
  template <typename Clearance>
  double SurfaceLowerBound(const Vec2& p_m, double cos_yaw, double sin_yaw, double padding_m,
                           const Clearance& clearance, double enough) const {
    const auto world = [&](const Vec2& v) {
      return Vec2(p_m.x() + cos_yaw * v.x() - sin_yaw * v.y(),
                  p_m.y() + sin_yaw * v.x() + cos_yaw * v.y());
    };
    // Each vertex is read once and shared by its two edges.
    const Vec2 first = world(vertices_[0]);
    const double first_clearance = clearance(first);
    Vec2 a = first;
    double a_clearance = first_clearance;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < vertices_.size(); ++k) {
      const bool last = k + 1 == vertices_.size();
      const Vec2 b = last ? first : world(vertices_[k + 1]);
      const double b_clearance = last ? first_clearance : clearance(b);
      lowest = std::min(
          lowest, EdgeBound(a, a_clearance, b, b_clearance, padding_m, clearance, enough, lowest));
      a = b;
      a_clearance = b_clearance;
    }
    return lowest;
  }

 private:
  /// The bound of the segment [a, b] whose ends' clearances are given: a point s along it is
  /// at least max(ca - s, cb - (l - s)) >= (ca + cb - l) / 2 from every obstacle (the triangle
  /// inequality). Split at its midpoint (one more query, shared by both halves) while it
  /// matters (`lowest`: the footprint's bound so far; a segment cannot lower it below what it
  /// is already known to be above). Once it is at most kFootprintMinSegmentM long the bound is
  /// at most half its length below the segment's true clearance (ca, cb >= the least).
  template <typename Clearance>
  static double EdgeBound(const Vec2& a, double ca, const Vec2& b, double cb, double padding_m,
                          const Clearance& clearance, double enough, double lowest) {
    const double length = (b - a).norm();
    const double bound = 0.5 * (ca + cb - length) - padding_m;
    if (bound >= enough || bound >= lowest || length <= kFootprintMinSegmentM) return bound;
    const Vec2 mid = 0.5 * (a + b);
    const double cm = clearance(mid);
    const double first = EdgeBound(a, ca, mid, cm, padding_m, clearance, enough, lowest);
    return std::min(
        first, EdgeBound(mid, cm, b, cb, padding_m, clearance, enough, std::min(lowest, first)));
  }

  std::vector<Vec2> vertices_;
  double circumscribed_m_ = 0.0;
  double inscribed_m_ = 0.0;
};

}  // namespace navbed
