#include "planning/grid_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/check.hpp"

namespace navbed::planning {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// The eight moves in counter-clockwise order from +i, so that neighbours of direction d in
// angle are d +- 1 and d +- 2 (mod 8).
constexpr int kMoveI[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kMoveJ[8] = {0, 1, 1, 1, 0, -1, -1, -1};

double Octile(int di, int dj) {
  const int a = std::abs(di), b = std::abs(dj);
  return std::max(a, b) + (kSqrt2 - 1.0) * std::min(a, b);
}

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

void GridSearch::Prepare(const map::OccupancyGrid& grid) {
  if (grid.cell_count() != cells_) {
    cells_ = grid.cell_count();
    nodes_.assign(cells_, Node{});
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped after 2^32 queries: clear the stamps once
    std::fill(nodes_.begin(), nodes_.end(), Node{});
    generation_ = 1;
  }
  open_.clear();
}

bool GridSearch::Later(const OpenEntry& a, const OpenEntry& b) {
  if (a.priority_key != b.priority_key) return a.priority_key > b.priority_key;
  if (a.h_key != b.h_key) return a.h_key > b.h_key;
  return a.index > b.index;
}

void GridSearch::Push(const OpenEntry& entry) {
  open_.push_back(entry);
  std::push_heap(open_.begin(), open_.end(), Later);
}

GridSearch::OpenEntry GridSearch::Pop() {
  std::pop_heap(open_.begin(), open_.end(), Later);
  const OpenEntry top = open_.back();
  open_.pop_back();
  return top;
}

PlanResult GridSearch::Search(const map::OccupancyGrid& grid, const PlanRequest& request,
                              const SearchPolicy& policy) {
  const auto started = std::chrono::steady_clock::now();
  PlanResult result;
  auto finish = [&](PlanStatus status) {
    result.status = status;
    result.time_us = std::chrono::duration<double, std::micro>(
                         std::chrono::steady_clock::now() - started)
                         .count();
    return result;
  };
  const Cell start = request.start, goal = request.goal;
  if (grid.IsBlocked(start)) return finish(PlanStatus::kStartBlocked);
  if (grid.IsBlocked(goal)) return finish(PlanStatus::kGoalBlocked);
  Prepare(grid);

  const bool eight = policy.connectivity == Connectivity::kEight;
  NAVBED_CHECK(eight || !policy.five_directions, "five directions need 8-connectivity");
  auto heuristic = [&](int i, int j) {
    const int di = goal.i - i, dj = goal.j - j;
    return eight ? Octile(di, dj) : static_cast<double>(std::abs(di) + std::abs(dj));
  };
  const double total_distance = std::hypot(goal.i - start.i, goal.j - start.j);
  // Keys: priorities quantised to 2^-32 cells, so that equal costs summed in different orders
  // (a + b*sqrt(2) in floating point) compare equal and fall through to the h tie-break.
  auto entry = [&](double g, double h, int i, int j, std::size_t index) {
    double weight = policy.h_weight;
    if (policy.adaptive_h_weight && total_distance > 0.0) {
      weight = 1.0 + std::hypot(goal.i - i, goal.j - j) / total_distance;
    }
    const double priority = policy.g_weight * g + weight * h;
    // Both are >= 0, so adding one half and truncating rounds to nearest (and avoids a libm
    // call on the hot path).
    return OpenEntry{static_cast<std::uint64_t>(priority * 4294967296.0 + 0.5),
                     static_cast<std::uint32_t>(h * 256.0 + 0.5),
                     static_cast<std::uint32_t>(index)};
  };

  const int width = grid.width();
  const auto& cells = grid.cells();
  const auto start_index = static_cast<std::uint32_t>(grid.Index(start));
  nodes_[start_index] = Node{0.0, -1, generation_, 0};
  const double h0 = heuristic(start.i, start.j);
  Push(entry(0.0, h0, start.i, start.j, start_index));

  const std::int64_t max_expansions = request.budget.max_expansions;
  const double max_time_s = request.budget.max_time_s;
  while (!open_.empty()) {
    const OpenEntry top = Pop();
    Node& node = nodes_[top.index];
    if (node.closed == generation_) continue;  // a stale duplicate
    node.closed = generation_;
    ++result.expanded;
    const int i = static_cast<int>(top.index % static_cast<std::uint32_t>(width));
    const int j = static_cast<int>(top.index / static_cast<std::uint32_t>(width));
    if (i == goal.i && j == goal.j) {
      for (std::int32_t at = static_cast<std::int32_t>(top.index); at >= 0;
           at = nodes_[static_cast<std::size_t>(at)].parent) {
        result.cells.push_back(grid.CellAt(static_cast<std::size_t>(at)));
      }
      std::reverse(result.cells.begin(), result.cells.end());
      result.length_cells = PathLengthCells(result.cells);
      return finish(PlanStatus::kSuccess);
    }
    if (max_expansions > 0 && result.expanded >= max_expansions) {
      return finish(PlanStatus::kBudgetExhausted);
    }
    if (max_time_s > 0.0 && (result.expanded & 1023) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >
            max_time_s) {
      return finish(PlanStatus::kBudgetExhausted);
    }
    int first = 0, last = 7;
    const int step = eight ? 1 : 2;
    if (policy.five_directions) {
      const int centre = NearestMove(goal.i - i, goal.j - j);
      first = centre - 2;
      last = centre + 2;
    }
    const double g = node.g;
    for (int m = first; m <= last; m += step) {
      const int move = (m % 8 + 8) % 8;
      const int ni = i + kMoveI[move], nj = j + kMoveJ[move];
      if (ni < 0 || nj < 0 || ni >= width || nj >= grid.height()) continue;
      const std::size_t next = static_cast<std::size_t>(nj) * width + ni;
      if (cells[next]) continue;
      const bool diagonal = (move % 2) != 0;
      if (diagonal && (cells[static_cast<std::size_t>(j) * width + ni] ||
                       cells[static_cast<std::size_t>(nj) * width + i])) {
        continue;  // no corner cutting
      }
      Node& neighbour = nodes_[next];
      if (neighbour.closed == generation_) continue;
      const double next_g = g + (diagonal ? kSqrt2 : 1.0);
      if (neighbour.seen == generation_ && neighbour.g <= next_g) continue;
      neighbour.seen = generation_;
      neighbour.g = next_g;
      neighbour.parent = static_cast<std::int32_t>(top.index);
      Push(entry(next_g, heuristic(ni, nj), ni, nj, next));
    }
  }
  return finish(PlanStatus::kNoPath);
}

}  // namespace navbed::planning
