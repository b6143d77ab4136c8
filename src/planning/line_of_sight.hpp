#pragma once
/// Line of sight and segment clearance on an occupancy grid (DESIGN.md "Conventions").
///
/// A segment is clear when it touches the interior of no blocked cell and does not pass
/// between two blocked cells that touch at a corner. Cells outside the grid are blocked.

#include <algorithm>
#include <optional>

#include "core/geometry.hpp"
#include "map/distance_field.hpp"
#include "map/occupancy_grid.hpp"
#include "planning/global_planner.hpp"

namespace navbed::planning {

/// Line of sight between the centres of cells a and b, exact (integer arithmetic on the
/// half-cell lattice). O(|a - b|) cells visited.
bool LineOfSight(const map::OccupancyGrid& grid, Cell a, Cell b);
/// A lower bound of the distance from a point to a grid's blocked cells (and its outside): from
/// the grid's own exact field, or from the field of the grid it was inflated from (a
/// ClearanceHint) less the inflation and half a cell's diagonal: an inflated cell's centre is
/// within the inflation of an obstacle, so all of its square is within that and half a
/// diagonal, and the field is 1-Lipschitz.
class ClearanceBound {
 public:
  /// `field`: the grid's own (outside blocked, uncapped).
  ClearanceBound(const map::OccupancyGrid& grid, const map::DistanceField& field)
      : source_(&grid), field_(&field) {}
  /// The hint's bound for `grid`, when the hint fits it (a source of the same geometry, an
  /// uncapped field with the outside blocked); else none.
  static std::optional<ClearanceBound> FromHint(const map::OccupancyGrid& grid,
                                                const ClearanceHint& hint);
  /// At the centre of the cell of grid index `index` (no square root).
  double AtCentre(std::size_t index) const {
    return std::max(0.0, field_->distances_m()[index] - less_m_);
  }
  double At(const Vec2& p_m) const {
    return std::max(0.0, map::FieldLowerBound(*source_, *field_, p_m, 0.0) - less_m_);
  }

 private:
  const map::OccupancyGrid* source_;
  const map::DistanceField* field_;
  double less_m_ = 0.0;
};

/// The same answer, with `bound` proving a long clear segment by a few lookups: balls free of
/// every blocked cell strung along it from a to b. The walk above decides a segment under 8
/// cells long, one whose start is within two cells of an obstacle, and one the balls do not
/// cover (one comes within a cell of an obstacle, or 16 do not reach b).
bool LineOfSight(const map::OccupancyGrid& grid, const ClearanceBound& bound, Cell a, Cell b);
/// With the grid's own field (outside blocked).
inline bool LineOfSight(const map::OccupancyGrid& grid, const map::DistanceField& field, Cell a,
                        Cell b) {
  return LineOfSight(grid, ClearanceBound(grid, field), a, b);
}

/// The distance between the segment a-b and the closed box [lo, hi] (any units): 0 when they
/// meet, else attained at an endpoint of the segment or a corner of the box (both convex).
double SegmentBoxDistance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

/// The smallest distance from the segment p-q (world frame, m) to a blocked cell or the
/// outside of the grid, capped at `cap_m`; 0 when the segment enters a blocked cell. Exact
/// (segment-to-square distances over the cells within cap_m of the segment).
double SegmentClearance(const map::OccupancyGrid& grid, const Vec2& p_m, const Vec2& q_m,
                        double cap_m);

}  // namespace navbed::planning
