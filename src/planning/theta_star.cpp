#include "planning/theta_star.hpp"

#include <limits>

#include "planning/line_of_sight.hpp"

namespace navbed::planning {

PlanResult ThetaStar::Plan(const map::OccupancyGrid& grid, const PlanRequest& request,
                           const ClearanceHint& hint) {
  constexpr double kSqrt2 = 1.41421356237309504880;
  const int width = grid.width(), height = grid.height();
  const std::uint8_t* cells = grid.cells().data();
  // A field proves long lines of sight in a few lookups: the hint's (the field of the map this
  // grid was inflated from) when it fits, else the grid's own (one per grid, shared).
  std::optional<ClearanceBound> bound = ClearanceBound::FromHint(grid, hint);
  std::shared_ptr<const map::DistanceField> own_field;
  if (!bound) {
    own_field = map::SharedDistanceField(grid);
    bound.emplace(grid, *own_field);
  }
  const auto start_index = static_cast<std::int32_t>(
      grid.InBounds(request.start) ? grid.Index(request.start) : 0);
  // Calls visit(next_index, ni, nj, step_cost) for each legal grid move from (i, j).
  auto for_each_move = [&](int i, int j, auto&& visit) {
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= width || nj >= height) continue;
        const std::size_t next = static_cast<std::size_t>(nj) * width + ni;
        if (cells[next]) continue;
        const bool diagonal = di != 0 && dj != 0;
        if (diagonal && (cells[static_cast<std::size_t>(j) * width + ni] ||
                         cells[static_cast<std::size_t>(nj) * width + i])) {
          continue;  // the grid move itself may not cut corners
        }
        visit(next, ni, nj, diagonal ? kSqrt2 : 1.0);
      }
    }
  };
  // Lazy Theta*: assume the parent's parent is visible when a node is reached, and check the
  // one line of sight when the node is expanded, falling back to its best expanded neighbour.
  auto settle = [&](Expansion& at) {
    if (at.parent < 0) return;
    const Cell parent = grid.CellAt(static_cast<std::size_t>(at.parent));
    if (LineOfSight(grid, *bound, parent, Cell{at.i, at.j})) return;
    double best = std::numeric_limits<double>::infinity();
    for_each_move(at.i, at.j, [&](std::size_t next, int, int, double cost) {
      const auto n = static_cast<std::uint32_t>(next);
      if (search_.closed(n) && search_.g(n) + cost < best) {
        best = search_.g(n) + cost;
        at.parent = static_cast<std::int32_t>(n);
      }
    });
    at.g = best;
  };
  auto successors = [&](const Expansion& at, auto& relax) {
    // The start is its own parent; every other node has one.
    const std::int32_t through = at.parent >= 0 ? at.parent : start_index;
    const Cell via = grid.CellAt(static_cast<std::size_t>(through));
    const double via_g = at.parent >= 0 ? search_.g(static_cast<std::uint32_t>(through)) : 0.0;
    for_each_move(at.i, at.j, [&](std::size_t next, int ni, int nj, double) {
      // (relax leaves an expanded node as it is: no distance needed for one)
      if (search_.closed(static_cast<std::uint32_t>(next))) return;
      relax(next, ni, nj, via_g + std::hypot(ni - via.i, nj - via.j), through);
    });
  };
  SearchPolicy policy;
  policy.heuristic = Heuristic::kEuclidean;
  PlanResult result = search_.Run(grid, request, policy, successors, settle);
  result.any_angle = true;
  return result;
}

}  // namespace navbed::planning
