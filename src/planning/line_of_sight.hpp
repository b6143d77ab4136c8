#pragma once
/// Line of sight and segment clearance on an occupancy grid (DESIGN.md "Conventions").
///
/// A segment is clear when it touches the interior of no blocked cell and does not pass
/// between two blocked cells that touch at a corner. Cells outside the grid are blocked.

#include "core/geometry.hpp"
#include "map/distance_field.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::planning {

/// Line of sight between the centres of cells a and b, exact (integer arithmetic on the
/// half-cell lattice). O(|a - b|) cells visited.
bool LineOfSight(const map::OccupancyGrid& grid, Cell a, Cell b);
/// The same answer, with `field` (the grid's, outside blocked) proving a long clear segment
/// by a few lookups: balls free of every blocked cell (FieldLowerBound) strung along it from a
/// to b. The walk above decides a segment under 8 cells long, one whose start is within two
/// cells of an obstacle, and one the balls do not cover (one comes within a cell of an
/// obstacle, or 16 do not reach b).
bool LineOfSight(const map::OccupancyGrid& grid, const map::DistanceField& field, Cell a, Cell b);

/// The smallest distance from the segment p-q (world frame, m) to a blocked cell or the
/// outside of the grid, capped at `cap_m`; 0 when the segment enters a blocked cell. Exact
/// (segment-to-square distances over the cells within cap_m of the segment).
double SegmentClearance(const map::OccupancyGrid& grid, const Vec2& p_m, const Vec2& q_m,
                        double cap_m);

}  // namespace navbed::planning
