#pragma once
/// Exact ray casting for the `grid` lidar backend: rays marched through the occupancy grid
/// cell by cell (Amanatides and Woo 1987), plus analytic ray-circle and ray-box tests for the
/// moving bodies. Pure (no Bullet), deterministic, thread-safe (no state).

#include <vector>

#include "core/geometry.hpp"
#include "map/block_grid.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::sim {

struct CircleShape {
  Vec2 centre_m = Vec2::Zero();
  double radius_m = 0.0;
};

struct BoxShape {
  Vec2 centre_m = Vec2::Zero();
  Vec2 half_extents_m = Vec2::Zero();
  double yaw_rad = 0.0;
};

/// Distance along the unit ray from `origin_m` at `angle_rad` to the first blocked cell (or
/// the outside of the grid, which is blocked), circle or box, capped at `max_range_m`. A ray
/// that starts inside an obstacle returns 0. With `blocks` (the grid's map::BlockGrid) a ray
/// of at least two blocks' range crosses empty blocks a block at a time (map::FirstBlocked):
/// the same range to the bit, for a step a block where a long free ray would walk hundreds of
/// cells.
double CastRay(const map::OccupancyGrid& grid, const Vec2& origin_m, double angle_rad,
               double max_range_m, const std::vector<CircleShape>& circles = {},
               const std::vector<BoxShape>& boxes = {}, const map::BlockGrid* blocks = nullptr);
/// The same along the unit vector `direction` (the lidar's beams: BeamPattern). `clear_m`: a
/// lower bound of the distance from origin_m to the grid's nearest blocked cell (a scan's
/// beams share it); a block walk starts just short of it where that spares two cells or more,
/// the same range to the bit.
double CastRayAlong(const map::OccupancyGrid& grid, const Vec2& origin_m, const Vec2& direction,
                    double max_range_m, const std::vector<CircleShape>& circles = {},
                    const std::vector<BoxShape>& boxes = {}, const map::BlockGrid* blocks = nullptr,
                    double clear_m = 0.0);

/// Distance along a unit ray to a circle (infinity when missed; 0 from inside).
double RayCircle(const Vec2& origin, const Vec2& direction, const CircleShape& circle);
/// Distance along a unit ray to an oriented box (infinity when missed; 0 from inside).
double RayBox(const Vec2& origin, const Vec2& direction, const BoxShape& box);

}  // namespace navbed::sim
