#include "sim/grid_lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.hpp"
#include "map/grid_traversal.hpp"

namespace navbed::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Blocks pay where a ray can cross whole ones: from a range of two blocks' side (measured, ns a
// ray: Stage's 0.02 m cave 135 against 308 leaping by the distance field as before, BARN's
// world 120 127 against 189; on the paper's 1 m map, 6-cell rays, the cell walk alone is
// fastest: 39 against 46 with blocks and 56 leaping).
constexpr int kBlockWalkCells = 2 << map::BlockGrid::kShift;

// Distance to the first blocked cell along the ray, or infinity past max_range. A block walk
// starts at `clear_m` (less a margin far beyond rounding) where that spares two cells or more:
// no blocked cell lies nearer, and from there on it crosses the lines the walk from the origin
// would cross. (The cell walk of short rays, on coarse maps, starts at the origin: an offset
// start costs it more than it spares.)
double MarchGrid(const map::OccupancyGrid& grid, const map::BlockGrid* blocks, const Vec2& origin_m,
                 const Vec2& direction, double max_range_m, double clear_m) {
  const double res = grid.resolution_m();
  if (blocks && max_range_m >= kBlockWalkCells * res) {
    if (clear_m >= max_range_m) return kInf;
    const double from_m = clear_m >= 2.0 * res ? clear_m - 1e-6 * res : 0.0;
    return map::FirstBlocked(grid, *blocks, origin_m, direction, max_range_m, from_m);
  }
  double range = kInf;
  map::TraverseRay(grid, origin_m, direction, max_range_m, [&](Cell cell, double t_m) {
    if (!grid.IsBlocked(cell)) return true;
    range = t_m;
    return false;
  });
  return range;
}

}  // namespace

double RayCircle(const Vec2& origin, const Vec2& direction, const CircleShape& circle) {
  const Vec2 offset = origin - circle.centre_m;
  const double c = offset.squaredNorm() - circle.radius_m * circle.radius_m;
  if (c <= 0.0) return 0.0;
  const double b = offset.dot(direction);
  if (b >= 0.0) return kInf;  // moving away
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return kInf;
  return -b - std::sqrt(discriminant);
}

double RayBox(const Vec2& origin, const Vec2& direction, const BoxShape& box) {
  const bool aligned = box.yaw_rad == 0.0;  // most boxes: no trigonometry per ray
  const double cos_yaw = aligned ? 1.0 : std::cos(box.yaw_rad), sin_yaw = aligned ? 0.0 : std::sin(box.yaw_rad);
  const Vec2 offset = origin - box.centre_m;
  // Into the box's frame.
  const Vec2 o(cos_yaw * offset.x() + sin_yaw * offset.y(), -sin_yaw * offset.x() + cos_yaw * offset.y());
  const Vec2 d(cos_yaw * direction.x() + sin_yaw * direction.y(),
               -sin_yaw * direction.x() + cos_yaw * direction.y());
  double t0 = 0.0, t1 = kInf;
  for (int axis = 0; axis < 2; ++axis) {
    const double h = box.half_extents_m[axis];
    if (d[axis] == 0.0) {
      if (std::abs(o[axis]) > h) return kInf;
      continue;
    }
    double ta = (-h - o[axis]) / d[axis], tb = (h - o[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  return t0;
}

double CastRay(const map::OccupancyGrid& grid, const Vec2& origin_m, double angle_rad,
               double max_range_m, const std::vector<CircleShape>& circles,
               const std::vector<BoxShape>& boxes, const map::BlockGrid* blocks) {
  NAVBED_CHECK(std::isfinite(angle_rad), angle_rad);
  return CastRayAlong(grid, origin_m, Vec2(std::cos(angle_rad), std::sin(angle_rad)), max_range_m,
                      circles, boxes, blocks);
}

double CastRayAlong(const map::OccupancyGrid& grid, const Vec2& origin_m, const Vec2& direction,
                    double max_range_m, const std::vector<CircleShape>& circles,
                    const std::vector<BoxShape>& boxes, const map::BlockGrid* blocks,
                    double clear_m) {
  NAVBED_CHECK(origin_m.allFinite() && direction.allFinite() && max_range_m > 0.0, origin_m.x(),
               origin_m.y(), direction.x(), direction.y(), max_range_m);
  NAVBED_CHECK(!blocks || blocks->Covers(grid));
  double range = MarchGrid(grid, blocks, origin_m, direction, max_range_m, clear_m);
  for (const CircleShape& circle : circles) range = std::min(range, RayCircle(origin_m, direction, circle));
  for (const BoxShape& box : boxes) {
    // Culled by a disc around the box (radius the sum of the half extents, at least the
    // circumscribed one's: no square root per ray and box).
    const double around_m = std::abs(box.half_extents_m.x()) + std::abs(box.half_extents_m.y());
    if (SegmentMayMeetDisc(origin_m, direction, std::min(range, max_range_m), box.centre_m,
                           around_m)) {
      range = std::min(range, RayBox(origin_m, direction, box));
    }
  }
  return std::min(range, max_range_m);
}

}  // namespace navbed::sim
