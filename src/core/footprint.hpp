#pragma once
/// A robot's convex footprint (robot frame: x ahead, y to the left; the centre of rotation at
/// the origin, strictly inside) and a conservative clearance of it against any 1-Lipschitz lower
/// bound of the distance to obstacles (a distance field's lookup).
///
/// SurfaceLowerBound checks the outline's edges, not the inside: an obstacle can only be inside
/// a footprint that crossed it, and collision checks along a motion step at a spacing that an
/// obstacle cell cannot cross whole (the rollouts' 0.05 s; a cell is 0.05 m or more). Each edge
/// is split in halves while it matters: a segment of length l whose midpoint has clearance d is
/// at least d - l/2 from every obstacle (the triangle inequality). A segment is accepted once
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
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < vertices_.size(); ++k) {
      lowest = std::min(lowest,
                        EdgeBound(world(vertices_[k]), world(vertices_[(k + 1) % vertices_.size()]),
                                  padding_m, clearance, enough, lowest));
    }
    return lowest;
  }

 private:
  /// The bound of the segment [a, b], split while it matters (`lowest`: the footprint's bound
  /// so far; a segment cannot lower it below what it is already known to be above).
  template <typename Clearance>
  static double EdgeBound(const Vec2& a, const Vec2& b, double padding_m,
                          const Clearance& clearance, double enough, double lowest) {
    const double half = 0.5 * (b - a).norm();
    const double bound = clearance(0.5 * (a + b)) - half - padding_m;
    if (bound >= enough || bound >= lowest || 2.0 * half <= kFootprintMinSegmentM) return bound;
    const Vec2 mid = 0.5 * (a + b);
    const double first = EdgeBound(a, mid, padding_m, clearance, enough, lowest);
    return std::min(first,
                    EdgeBound(mid, b, padding_m, clearance, enough, std::min(lowest, first)));
  }

  std::vector<Vec2> vertices_;
  double circumscribed_m_ = 0.0;
  double inscribed_m_ = 0.0;
};

}  // namespace navbed
