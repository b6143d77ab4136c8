#pragma once
/// Static shapes in the world frame (a Gazebo world's cylinders and boxes, a scenario's
/// `map.shapes`) and their exact rasterisation onto an OccupancyGrid.
///
/// The rule: a cell is blocked when its closed square and the shape's interior overlap by more
/// than kRasterToleranceM (along every separating axis), i.e. the square meets the shape in a
/// region of positive area. A shape that merely touches a cell's edge (the BARN cylinders of
/// radius 0.075 m on 0.05 m cells do, at their extreme points) does not block it; the tolerance
/// keeps a boundary exact in decimal from flipping on the last bit of its binary value.

#include <cstddef>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::map {

/// How deep a shape must reach into a cell's square to block it, m.
inline constexpr double kRasterToleranceM = 1e-9;

/// A vertical cylinder seen from above.
struct Disc {
  Vec2 center_m = Vec2::Zero();
  double radius_m = 0.0;  ///< > 0
};

/// A box seen from above: a rectangle of half-sides `half_size_m`, turned by `yaw_rad`.
struct OrientedBox {
  Vec2 center_m = Vec2::Zero();
  Vec2 half_size_m = Vec2::Zero();  ///< each > 0
  double yaw_rad = 0.0;
};

/// Whether the axis-aligned square [lo, hi] meets the shape by the rule above.
bool SquareMeetsDisc(const Vec2& lo, const Vec2& hi, const Disc& disc);
bool SquareMeetsBox(const Vec2& lo, const Vec2& hi, const OrientedBox& box);

/// Blocks every cell of `grid` the shape meets; returns how many cells it met (blocked before
/// or not). Only the cells under the shape's bounding box are visited.
std::size_t Rasterize(OccupancyGrid& grid, const Disc& disc);
std::size_t Rasterize(OccupancyGrid& grid, const OrientedBox& box);

}  // namespace navbed::map
