#include "sim/grid_lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.hpp"

namespace navbed::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance to the first blocked cell along the ray, or infinity past max_range.
double MarchGrid(const map::OccupancyGrid& grid, const Vec2& origin_m, const Vec2& direction,
                 double max_range_m) {
  const double res = grid.resolution_m();
  const Vec2 start = (origin_m - grid.origin_m()) / res;  // in cells
  int i = static_cast<int>(std::floor(start.x()));
  int j = static_cast<int>(std::floor(start.y()));
  if (grid.IsBlocked(Cell{i, j})) return 0.0;
  const int step_i = direction.x() > 0 ? 1 : -1, step_j = direction.y() > 0 ? 1 : -1;
  // Ray parameter (in cells) at the next vertical and horizontal grid lines, and per cell.
  const double delta_x = direction.x() != 0.0 ? std::abs(1.0 / direction.x()) : kInf;
  const double delta_y = direction.y() != 0.0 ? std::abs(1.0 / direction.y()) : kInf;
  double next_x = direction.x() != 0.0
                      ? ((step_i > 0 ? i + 1 - start.x() : start.x() - i) * delta_x)
                      : kInf;
  double next_y = direction.y() != 0.0
                      ? ((step_j > 0 ? j + 1 - start.y() : start.y() - j) * delta_y)
                      : kInf;
  const double max_t = max_range_m / res;
  while (true) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      i += step_i;
    } else {
      t = next_y;
      next_y += delta_y;
      j += step_j;
    }
    if (t > max_t) return kInf;
    if (grid.IsBlocked(Cell{i, j})) return t * res;
  }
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
               const std::vector<BoxShape>& boxes) {
  NAVBED_CHECK(origin_m.allFinite() && std::isfinite(angle_rad) && max_range_m > 0.0,
               origin_m.x(), origin_m.y(), angle_rad, max_range_m);
  const Vec2 direction(std::cos(angle_rad), std::sin(angle_rad));
  double range = MarchGrid(grid, origin_m, direction, max_range_m);
  for (const CircleShape& circle : circles) range = std::min(range, RayCircle(origin_m, direction, circle));
  for (const BoxShape& box : boxes) range = std::min(range, RayBox(origin_m, direction, box));
  return std::min(range, max_range_m);
}

}  // namespace navbed::sim
