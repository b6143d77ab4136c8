#pragma once
/// The static world as the pedestrian models see it: the map's blocked cells as few disjoint
/// axis-aligned rectangles (map::MergeBlockedCells) and four walls just outside the border,
/// bucketed on a coarse grid so that an agent finds the rectangles near it in time independent
/// of the map's size. Each rectangle is convex, so the plane through the point of it nearest
/// to an agent, normal to the line joining them, separates the two: a velocity that does not
/// cross that plane within a step cannot enter the rectangle (the models' wall constraint,
/// crowd/orca.hpp). Exact: the distances are Euclidean distances to the cells' squares, the
/// same as the exact distance field's between cell edges. Read-only after construction.

#include <vector>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::crowd {

/// A rectangle near a point: where on it the point is nearest, and how far.
struct NearObstacle {
  Vec2 nearest_m = Vec2::Zero();
  double distance_m = 0.0;  ///< 0 when the point is inside the rectangle
};

class StaticObstacles {
 public:
  StaticObstacles() = default;  ///< no obstacles at all (an open plane)
  explicit StaticObstacles(const map::OccupancyGrid& grid);

  /// Every rectangle within `range_m` of `p` (each once), nearest first; ties in map order.
  std::vector<NearObstacle> Near(const Vec2& p, double range_m) const;
  /// The distance from `p` to the nearest obstacle, capped at `range_m`.
  double Distance(const Vec2& p, double range_m) const;

 private:
  struct Box {
    Vec2 lo, hi;
  };
  std::vector<Box> boxes_;
  // Buckets of kBucketM x kBucketM metres over the map and a margin; each lists the boxes that
  // meet it.
  static constexpr double kBucketM = 1.0;
  static constexpr std::size_t kFewBoxes = 32;  ///< up to this many, no buckets are read
  Vec2 origin_ = Vec2::Zero();
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace navbed::crowd
