#pragma once
/// Lazy Theta* (Nash, Koenig and Tovey 2010): any-angle A* on the grid.
///
/// Like A* over the 8-neighbourhood without corner cutting, except that a neighbour reached
/// from node s takes s's parent as its own, with the straight-line cost, and the line of sight
/// (line_of_sight.hpp) is checked once, when the neighbour is expanded; if it fails, the node
/// takes its best expanded grid neighbour as parent instead. One check per expansion, not
/// eight, for paths as short as Theta*'s in practice. The heuristic is Euclidean (octile would overestimate). The
/// result's cells are the path's corners, joined by clear segments (any_angle = true); its
/// length is Euclidean, in cells. Not guaranteed to be the true shortest any-angle path.

#include "planning/grid_search.hpp"

namespace navbed::planning {

class ThetaStar : public GlobalPlanner {
 public:
  std::string_view name() const override { return "theta"; }
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) override {
    return Plan(grid, request, ClearanceHint{});
  }
  /// With a hint that fits the grid, its lines of sight read the hint's field (the map's, on an
  /// inflated grid) instead of computing the grid's own.
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request,
                  const ClearanceHint& hint) override;

 private:
  GridSearch search_;
};

}  // namespace navbed::planning
