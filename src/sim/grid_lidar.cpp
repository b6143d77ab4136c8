#include "sim/grid_lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.hpp"
#include "map/distance_field.hpp"
#include "map/grid_traversal.hpp"

namespace navbed::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A leap costs a field lookup, a walked cell a few additions: the ray leaps only where it skips
// this many cells (at 2, 4, 6, 8 and 10: Stage's 0.02 m cave 230-244x against 216x walking
// every cell; BARN's 0.05 m worlds, whose rays are short, 2-6 % slower at 2 to 6).
constexpr double kLeapCells = 8.0;

// How far along the ray the walk through the cells may start: with the grid's field, the ray
// leaps while the nearest blocked cell is at least kLeapCells away (by the field's lower bound),
// each leap a cell short of that distance, so the walk starts in a free cell with no blocked one
// passed; 0 without a field.
double FreeRun(const map::OccupancyGrid& grid, const map::DistanceField* field,
               const Vec2& origin_m, const Vec2& direction, double max_range_m) {
  if (field == nullptr) return 0.0;
  const double res = grid.resolution_m();
  double t = 0.0;
  while (t <= max_range_m) {
    const double clear = map::FieldLowerBound(grid, *field, origin_m + t * direction, 0.0);
    if (clear < kLeapCells * res) break;
    t += clear - res;
  }
  return t;
}

// Distance to the first blocked cell along the ray, or infinity past max_range.
double MarchGrid(const map::OccupancyGrid& grid, const map::DistanceField* field,
                 const Vec2& origin_m, const Vec2& direction, double max_range_m) {
  const double from_m = FreeRun(grid, field, origin_m, direction, max_range_m);
  if (from_m > max_range_m) return kInf;
  double range = kInf;
  map::TraverseRay(
      grid, origin_m, direction, max_range_m,
      [&](Cell cell, double t_m) {
        if (!grid.IsBlocked(cell)) return true;
        range = t_m;
        return false;
      },
      from_m);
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
               const std::vector<BoxShape>& boxes, const map::DistanceField* field) {
  NAVBED_CHECK(origin_m.allFinite() && std::isfinite(angle_rad) && max_range_m > 0.0,
               origin_m.x(), origin_m.y(), angle_rad, max_range_m);
  NAVBED_CHECK(!field || (field->width() == grid.width() && field->height() == grid.height()));
  const Vec2 direction(std::cos(angle_rad), std::sin(angle_rad));
  double range = MarchGrid(grid, field, origin_m, direction, max_range_m);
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
