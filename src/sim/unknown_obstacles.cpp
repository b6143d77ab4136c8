#include "sim/unknown_obstacles.hpp"

#include <algorithm>
#include <cstdlib>

#include "map/connectivity.hpp"

namespace navbed::sim {
namespace {

int Chebyshev(Cell a, Cell b) { return std::max(std::abs(a.i - b.i), std::abs(a.j - b.j)); }

}  // namespace

std::vector<Cell> PlaceOnPath(const map::OccupancyGrid& grid, const std::vector<Cell>& path,
                              const UnknownPlacement& placement, Rng& rng) {
  if (path.size() < 3 || placement.count <= 0) return {};
  const Cell start = path.front(), goal = path.back();
  std::vector<Cell> candidates;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    if (Chebyshev(path[k], start) >= placement.min_gap_cells &&
        Chebyshev(path[k], goal) >= placement.min_gap_cells) {
      candidates.push_back(path[k]);
    }
  }
  std::vector<Cell> best;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    // A random order of the candidates, then greedily the ones that keep the gaps.
    std::vector<Cell> order = candidates;
    for (std::size_t k = order.size(); k > 1; --k) {
      std::swap(order[k - 1], order[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(k) - 1))]);
    }
    std::vector<Cell> chosen;
    for (const Cell c : order) {
      if (static_cast<int>(chosen.size()) == placement.count) break;
      const bool apart = std::all_of(chosen.begin(), chosen.end(), [&](Cell other) {
        return Chebyshev(c, other) >= placement.min_gap_cells;
      });
      if (apart) chosen.push_back(c);
    }
    map::OccupancyGrid blocked = grid;
    for (const Cell c : chosen) blocked.SetBlocked(c, true);
    if (map::ReachableCells(blocked, start)[blocked.Index(goal)] == 0) continue;  // sealed: redraw
    if (chosen.size() > best.size()) best = chosen;
    if (static_cast<int>(best.size()) == placement.count) break;
  }
  return best;
}

}  // namespace navbed::sim
