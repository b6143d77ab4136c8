#pragma once
/// The global-planning vocabulary (after OMPL): a request with a budget, a result with a
/// status value, and the GlobalPlanner interface every grid planner implements.
///
/// Cells are the grid's own (i, j), j from the bottom. Lengths are in cells (multiply by the
/// grid's resolution for metres), with octile move costs (1 straight, sqrt(2) diagonal).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::map {
class DistanceField;
}  // namespace navbed::map

namespace navbed::planning {

/// How a search ended. Expected outcomes are values, never exceptions.
enum class PlanStatus {
  kSuccess,          ///< cells hold a path from start to goal
  kStartBlocked,     ///< the start is blocked or outside the grid
  kGoalBlocked,      ///< the goal is blocked or outside the grid
  kNoPath,           ///< the search space was exhausted: no path exists for this planner
  kBudgetExhausted,  ///< the expansion or time budget ran out first
};
std::string_view ToString(PlanStatus status);

/// Limits on one query; 0 means unlimited. A time budget makes the result depend on the
/// machine's speed, so deterministic runs use the expansion budget only.
struct PlanBudget {
  std::int64_t max_expansions = 0;  ///< nodes taken off the open list, >= 0
  double max_time_s = 0.0;          ///< wall time, s, >= 0
};

/// What a planner may use to prove segments clear in fewer lookups; its answers stay the same
/// with or without it. `field` is the exact distance field (outside blocked, uncapped) of
/// `source`, a grid of the planned grid's geometry from which the planned grid was inflated by
/// `inflated_by_m` (map::Inflate; cells freed afterwards only move obstacles away), so that a
/// bound on the planned grid's clearance follows from it without the inflated grid's own field.
/// Empty (the default): a planner that wants a field uses its grid's own.
struct ClearanceHint {
  const map::OccupancyGrid* source = nullptr;
  const map::DistanceField* field = nullptr;
  double inflated_by_m = 0.0;
};

struct PlanRequest {
  Cell start;
  Cell goal;
  PlanBudget budget;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Cell> cells;        ///< start to goal inclusive when kSuccess, else empty
  double length_cells = 0.0;      ///< sum of move costs along `cells`
  std::int64_t expanded = 0;      ///< nodes expanded (over every pass when fallback)
  double time_us = 0.0;           ///< wall time of the query, microseconds
  bool fallback = false;          ///< improved A*: the 5-direction pass failed, 8 were used
  /// The cells are corners joined by clear straight segments (Theta*), not grid moves.
  bool any_angle = false;
};

/// Searches a grid from request.start to request.goal within request.budget.
/// Blocked or unreachable endpoints come back in PlanResult::status, never as exceptions.
/// Deterministic: the same grid and request give the same cells, bit for bit.
/// Not thread-safe: an instance reuses its memory across queries; use one per thread.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual std::string_view name() const = 0;
  virtual PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) = 0;
  /// The same query with a hint a planner may use to answer it faster (the same answer); by
  /// default the hint is not used.
  virtual PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request,
                          const ClearanceHint& hint) {
    static_cast<void>(hint);
    return Plan(grid, request);
  }
};

/// Sum of octile move costs along a path of adjacent cells (checked adjacent).
double PathLengthCells(const std::vector<Cell>& cells);

}  // namespace navbed::planning
