#include "planning/theta_star.hpp"

#include "planning/line_of_sight.hpp"

namespace navbed::planning {

PlanResult ThetaStar::Plan(const map::OccupancyGrid& grid, const PlanRequest& request) {
  constexpr double kSqrt2 = 1.41421356237309504880;
  const int width = grid.width(), height = grid.height();
  const std::uint8_t* cells = grid.cells().data();
  auto successors = [&](const Expansion& at, auto& relax) {
    const Cell parent = at.parent >= 0 ? grid.CellAt(static_cast<std::size_t>(at.parent)) : Cell{};
    const double parent_g = at.parent >= 0 ? search_.g(static_cast<std::uint32_t>(at.parent)) : 0.0;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (di == 0 && dj == 0) continue;
        const int ni = at.i + di, nj = at.j + dj;
        if (ni < 0 || nj < 0 || ni >= width || nj >= height) continue;
        const std::size_t next = static_cast<std::size_t>(nj) * width + ni;
        if (cells[next]) continue;
        const bool diagonal = di != 0 && dj != 0;
        if (diagonal && (cells[static_cast<std::size_t>(at.j) * width + ni] ||
                         cells[static_cast<std::size_t>(nj) * width + at.i])) {
          continue;  // the grid move itself may not cut corners
        }
        if (at.parent >= 0 && LineOfSight(grid, parent, Cell{ni, nj})) {
          relax(next, ni, nj, parent_g + std::hypot(ni - parent.i, nj - parent.j), at.parent);
        } else {
          relax(next, ni, nj, at.g + (diagonal ? kSqrt2 : 1.0),
                static_cast<std::int32_t>(at.index));
        }
      }
    }
  };
  SearchPolicy policy;
  policy.heuristic = Heuristic::kEuclidean;
  PlanResult result = search_.Run(grid, request, policy, successors);
  result.any_angle = true;
  return result;
}

}  // namespace navbed::planning
