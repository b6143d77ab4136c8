#include "planning/grid_search.hpp"

#include <new>

#include "core/check.hpp"

namespace navbed::planning {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// The eight moves in counter-clockwise order from +i, so that the neighbours of move d in
// angle are d +- 1 and d +- 2 (mod 8).
constexpr int kMoveI[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kMoveJ[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Index into the move table of the move nearest the direction (di, dj); (0, 0) gives 0.
int NearestMove(int di, int dj) {
  const double angle = std::atan2(static_cast<double>(dj), static_cast<double>(di));
  const int octant = static_cast<int>(std::lround(angle / (0.25 * 3.14159265358979323846)));
  return (octant % 8 + 8) % 8;
}

}  // namespace

std::string_view ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess: return "success";
    case PlanStatus::kStartBlocked: return "start_blocked";
    case PlanStatus::kGoalBlocked: return "goal_blocked";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kBudgetExhausted: return "budget_exhausted";
  }
  return "unknown";
}

double PathLengthCells(const std::vector<Cell>& cells) {
  double length = 0.0;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    const int di = cells[k].i - cells[k - 1].i, dj = cells[k].j - cells[k - 1].j;
    NAVBED_CHECK(std::abs(di) <= 1 && std::abs(dj) <= 1 && (di != 0 || dj != 0), di, dj, k);
    length += (di != 0 && dj != 0) ? kSqrt2 : 1.0;
  }
  return length;
}

namespace {
// Trivially destructible, so still readable while the thread's other objects are destroyed.
thread_local bool spare_gone = false;
}  // namespace

GridSearch::Spare::~Spare() { spare_gone = true; }

GridSearch::Spare& GridSearch::ThreadSpare() {
  thread_local Spare spare;
  return spare;
}

GridSearch::~GridSearch() {
  if (!nodes_ || spare_gone) return;
  Spare& spare = ThreadSpare();  // the older spare, if any, is freed
  spare.nodes = std::move(nodes_);
  spare.cells = cells_;
  spare.generation = generation_;
}

void GridSearch::Prepare(const map::OccupancyGrid& grid) {
  if (!nodes_ || grid.cell_count() != cells_) {
    cells_ = grid.cell_count();
    Spare& spare = ThreadSpare();
    if (spare.nodes && spare.cells == cells_) {
      nodes_ = std::move(spare.nodes);
      generation_ = spare.generation;
    } else {
      nodes_.reset(static_cast<Node*>(std::calloc(cells_, sizeof(Node))));
      if (!nodes_) throw std::bad_alloc();
      generation_ = 0;
    }
  }
  if (++generation_ == 0) {  // wrapped after 2^32 queries: clear the stamps once
    std::fill(nodes_.get(), nodes_.get() + cells_, Node{});
    generation_ = 1;
  }
  open_.clear();
}

PlanResult GridSearch::Search(const map::OccupancyGrid& grid, const PlanRequest& request,
                              const SearchPolicy& policy, const map::OccupancyGrid* band,
                              double band_cost) {
  const bool eight = policy.connectivity == Connectivity::kEight;
  NAVBED_CHECK(eight || !policy.five_directions, "five directions need 8-connectivity");
  NAVBED_CHECK(!band || (band->width() == grid.width() && band->height() == grid.height() &&
                         band_cost >= 1.0),
               band_cost);
  const int width = grid.width(), height = grid.height();
  const std::uint8_t* cells = grid.cells().data();
  const std::uint8_t* banded = band ? band->cells().data() : nullptr;
  const Cell goal = request.goal;
  auto successors = [&](const Expansion& at, auto& relax) {
    int first = 0, last = 7;
    const int step = eight ? 1 : 2;
    if (policy.five_directions) {
      const int centre = NearestMove(goal.i - at.i, goal.j - at.j);
      first = centre - 2;
      last = centre + 2;
    }
    // Away from the border no neighbour can be outside the grid: skip the bounds tests.
    const bool interior = at.i > 0 && at.j > 0 && at.i + 1 < width && at.j + 1 < height;
    const std::size_t here = at.index;
    for (int m = first; m <= last; m += step) {
      const int move = m & 7;  // m may run from -2 to 9 with five directions
      const int ni = at.i + kMoveI[move], nj = at.j + kMoveJ[move];
      if (!interior && (ni < 0 || nj < 0 || ni >= width || nj >= height)) continue;
      const std::size_t next = here + static_cast<std::ptrdiff_t>(kMoveJ[move]) * width + kMoveI[move];
      if (cells[next]) continue;
      const bool diagonal = (move & 1) != 0;
      if (diagonal && (cells[here + kMoveI[move]] ||
                       cells[here + static_cast<std::ptrdiff_t>(kMoveJ[move]) * width])) {
        continue;  // no corner cutting
      }
      double cost = diagonal ? kSqrt2 : 1.0;
      if (banded && banded[next]) cost *= band_cost;
      relax(next, ni, nj, at.g + cost, static_cast<std::int32_t>(at.index));
    }
  };
  SearchPolicy effective = policy;
  if (!eight && effective.heuristic == Heuristic::kOctile) effective.heuristic = Heuristic::kManhattan;
  return Run(grid, request, effective, successors);
}

}  // namespace navbed::planning
