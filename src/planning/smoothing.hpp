#pragma once
/// The paper's path smoothing (section 3.3.2) as small named steps that any planner's path
/// can go through, in this order:
///   (a) DropCollinear: keep the start, the goal and the cells where the direction changes;
///   (b) Shortcut: from each kept point, go straight to the farthest later point it sees with
///       a segment whose clearance (exact, segment to cell squares) is at least the safety
///       distance; a shortcut that would come closer is rejected;
///   (c) FitArcs: at each remaining bend, a circular arc tangent to both segments, with the
///       largest radius (up to a maximum) that keeps the clearance, else the sharp corner.
/// Output: the analytic path (lines and arcs, world frame, m) and points sampled along it.
/// Pure functions; deterministic; cost dominated by the clearance checks (O(length x
/// safety / resolution) cells each).

#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::planning {

/// Added to a robot's radius for the smoothing's default safety distance, m (navbed plan and
/// the episode runner both use it).
inline constexpr double kSafetyMarginM = 0.1;

struct SmoothingConfig {
  /// Minimum distance from the smoothed path to any obstacle, m, >= 0. The paper's "safety
  /// distance"; callers with a robot pass its radius plus a margin.
  double safety_distance_m = 0.3;
  /// Largest arc radius at a bend, m, >= 0 (0 keeps sharp corners).
  double max_arc_radius_m = 2.0;
  /// Spacing of the clearance samples along an arc, m, > 0.
  double arc_check_spacing_m = 0.02;

  bool operator==(const SmoothingConfig&) const = default;
};

/// One piece of a smoothed path: a straight segment, or an arc from `start_m` to `end_m`
/// around `centre_m` with signed sweep (counter-clockwise positive).
struct PathPiece {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  Vec2 start_m = Vec2::Zero();
  Vec2 end_m = Vec2::Zero();
  Vec2 centre_m = Vec2::Zero();  ///< arcs only
  double radius_m = 0.0;         ///< arcs only
  double sweep_rad = 0.0;        ///< arcs only

  double length_m() const;
  /// The point at arc length s in [0, length_m()] from the start.
  Vec2 PointAt(double s_m) const;
};

struct SmoothPath {
  std::vector<PathPiece> pieces;
  double length_m() const;
  /// Points every `spacing_m` along the path (the start and the end included).
  std::vector<Vec2> Sample(double spacing_m) const;
};

/// One of the paper's key points (the "*" guide points of its Figure 5): where the smoothed path
/// bends, and the goal.
struct KeyPoint {
  Vec2 p_m = Vec2::Zero();
  double s_m = 0.0;  ///< arc length from the path's start
};

/// The key points of `path`, in order: the midpoint of every arc that turns by at least
/// `min_turn_rad`, every sharp corner (two lines meeting) that turns by at least that much,
/// and the path's end. Empty for an empty path.
std::vector<KeyPoint> KeyPoints(const SmoothPath& path, double min_turn_rad = 0.05);

/// (a) Start, goal and the cells where the move direction changes.
std::vector<Cell> DropCollinear(const std::vector<Cell>& cells);

/// (b) Line-of-sight shortcuts with clearance >= safety_distance_m, between points of
/// `points_m` (world frame). The first and last points are kept. A segment of the input that
/// is itself closer than the safety distance is kept as it is (nothing shorter is safer).
std::vector<Vec2> Shortcut(const map::OccupancyGrid& grid, const std::vector<Vec2>& points_m,
                           double safety_distance_m);

/// Before (a), for any-angle input (Theta*'s corners): each segment between consecutive cells
/// that is not a legal grid move and comes closer than `safety_distance_m` to an obstacle (a
/// Theta* segment grazing a corner) is replaced by the 8-connected A* moves between its ends,
/// whose cell centres keep half a cell from every obstacle, so that (b) can find shortcuts that
/// keep the safety distance. Grid paths come back unchanged.
std::vector<Cell> RegridUnsafeSegments(const map::OccupancyGrid& grid,
                                       const std::vector<Cell>& cells, double safety_distance_m);
/// (c) Lines joined by tangent arcs at the bends of the polyline `points_m`.
SmoothPath FitArcs(const map::OccupancyGrid& grid, const std::vector<Vec2>& points_m,
                   const SmoothingConfig& config);

/// RegridUnsafeSegments, then (a), (b) and (c) on a planner's cells (grid moves or any-angle
/// corners alike).
SmoothPath SmoothCells(const map::OccupancyGrid& grid, const std::vector<Cell>& cells,
                       const SmoothingConfig& config);

}  // namespace navbed::planning
