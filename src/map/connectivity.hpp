#pragma once
/// Which cells a point robot can reach from a cell, moving 8-connected without cutting
/// corners (a diagonal step needs both orthogonal neighbours free: the Moving AI rule).

#include <cstdint>
#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

/// One byte per cell (grid order): 1 where reachable from `start`. The start itself counts as
/// reachable even when it is blocked, so a caller can ask about a robot already in a tight
/// spot; nothing else blocked is ever reachable. O(cells), one flood fill.
std::vector<std::uint8_t> ReachableCells(const OccupancyGrid& grid, Cell start);

}  // namespace navbed::map
