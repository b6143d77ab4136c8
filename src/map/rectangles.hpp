#pragma once
/// The blocked cells of a grid as few disjoint axis-aligned rectangles (greedy merge), for
/// the physics world's one static triangle mesh and the renderer's static geometry: a 512x512
/// map with 26k-130k blocked cells becomes a few thousand rectangles instead of one box per
/// cell.

#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

/// Cells [i0, i1) x [j0, j1): columns i0..i1-1, rows j0..j1-1 (j from the bottom).
struct CellRect {
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  int area() const { return (i1 - i0) * (j1 - j0); }
};

/// Disjoint rectangles whose union is exactly the blocked cells. Greedy and deterministic:
/// rows from the bottom, each unused run of blocked cells grown upwards while the whole run
/// stays blocked and unused. O(cells) time and one byte per cell of scratch.
std::vector<CellRect> MergeBlockedCells(const OccupancyGrid& grid);

}  // namespace navbed::map
