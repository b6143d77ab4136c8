#pragma once
/// Jump Point Search (Harabor and Grastien 2011) for 8-connected grids without corner cutting.
///
/// Same optimal octile lengths as A* on the Moving AI graph, far fewer expansions: from each
/// expanded node only the pruned directions are scanned, and a scan jumps over cells until the
/// goal, a forced neighbour (a side cell that opens up beside a wall that ended), or, for a
/// diagonal, a straight scan that finds one. Without corner cutting a diagonal step needs both
/// orthogonal cells free, so diagonal moves have no forced neighbours (the variant of
/// PathFinding.js's "diagonal only when no obstacles"; written here from the rules, not copied).
/// The path is returned as grid moves: the segments between jump points are filled in.

#include "planning/grid_search.hpp"

namespace navbed::planning {

class JumpPointSearch : public GlobalPlanner {
 public:
  std::string_view name() const override { return "jps"; }
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) override;

 private:
  GridSearch search_;
};

}  // namespace navbed::planning
