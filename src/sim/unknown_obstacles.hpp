#pragma once
/// The paper's experiment (section 4.2): unknown static obstacles placed on the first global
/// path after the start and goal are chosen. Pure: takes the path as cells, so the sim layer
/// needs no planner.

#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::sim {

struct UnknownPlacement {
  int count = 3;         ///< cells to block
  int min_gap_cells = 2; ///< Chebyshev distance kept from the start, the goal and each other
};

/// Draws `count` distinct cells of `path` (from `rng`) at least `min_gap_cells` from the
/// path's ends and from each other, such that the goal stays reachable from the start on
/// `grid` with them blocked (8-connected, no corner cutting; a draw that seals the goal off
/// is redrawn, up to 1000 times). Returns fewer cells when the path is too short to hold
/// them all; deterministic for a given rng state.
std::vector<Cell> PlaceOnPath(const map::OccupancyGrid& grid, const std::vector<Cell>& path,
                              const UnknownPlacement& placement, Rng& rng);

}  // namespace navbed::sim
