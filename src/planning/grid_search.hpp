#pragma once
/// GridSearch: the one best-first search engine behind every grid planner.
///
/// A policy decides the order (the priority of a node from g, h and the query) and the
/// heuristic; a successor generator decides which nodes an expansion reaches and at what cost
/// (the 8- or 4-neighbourhood with no corner cutting, the improved A*'s five directions,
/// jump points, any-angle parents). Memory is reused across queries: one node array is sized
/// once per grid size and invalidated by a generation stamp, so a query allocates nothing
/// proportional to the map. The array is zero-filled by calloc, so the pages of cells a query
/// never reaches are never touched; a GridSearch destroyed hands its array to the next one of
/// the same grid size on its thread (one spare per thread), so an episode's plans and metrics
/// fault a map's worth of memory in once, not once per planner. Priorities are quantised to 2^-32
/// cells so that equal sums compare equal; ties go to the smaller h, then to the smaller cell
/// index: deterministic, bit for bit. Not thread-safe; one instance per thread.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "planning/global_planner.hpp"

namespace navbed::planning {

enum class Connectivity { kEight, kFour };
enum class Heuristic { kOctile, kManhattan, kEuclidean };

/// Octile distance between cells (the exact cost on an empty 8-connected grid).
inline double OctileDistance(int di, int dj) {
  const int a = std::abs(di), b = std::abs(dj);
  return std::max(a, b) + (1.41421356237309504880 - 1.0) * std::min(a, b);
}

/// How a search orders its expansions.
struct SearchPolicy {
  /// Weight of g in the priority (0 for greedy best-first, 1 otherwise).
  double g_weight = 1.0;
  /// Weight of h: constant, or (adaptive) 1 + r/R with r the Euclidean distance from the node
  /// to the goal and R from the start to the goal (the paper's section 3.3.1).
  double h_weight = 1.0;
  bool adaptive_h_weight = false;
  Heuristic heuristic = Heuristic::kOctile;
  Connectivity connectivity = Connectivity::kEight;
  /// The paper's five search directions: from each node, only the move whose direction is
  /// nearest the goal's and the moves within 90 degrees of it (45 and 90 either side).
  /// Needs kEight. Incomplete (a U-shaped trap defeats it): callers fall back to eight.
  bool five_directions = false;
};

/// The node being expanded, as a successor generator sees it.
struct Expansion {
  int i = 0, j = 0;
  std::uint32_t index = 0;
  std::int32_t parent = -1;  ///< -1 at the start
  double g = 0.0;
};

/// The default of GridSearch::Run's `settle`: leaves the expansion as it is.
struct NoSettle {
  void operator()(Expansion&) const {}
};

class GridSearch {
 public:
  GridSearch() = default;
  GridSearch(GridSearch&&) = default;
  GridSearch& operator=(GridSearch&&) = default;
  ~GridSearch();  ///< hands the node array to the thread's next GridSearch
  /// Runs one query over the plain neighbourhood of `policy` (8-connected without corner
  /// cutting, or 4-connected; five directions when asked). Path moves are grid moves.
  /// With `band` (a grid of the same size, or null): a move into one of its blocked cells
  /// costs `band_cost` (>= 1) times its length, so the path stays out of the band unless going
  /// round is more than band_cost times as long (the heuristic stays admissible).
  PlanResult Search(const map::OccupancyGrid& grid, const PlanRequest& request,
                    const SearchPolicy& policy, const map::OccupancyGrid* band = nullptr,
                    double band_cost = 1.0);

  /// Runs one query with a custom successor generator, called as
  /// `successors(expansion, relax)` for each expanded node; it calls
  /// `relax(next_index, next_i, next_j, g, parent_index)` for each node it reaches. The result's
  /// cells are the chain of parents (consecutive cells need not be adjacent) and its length is
  /// the goal's g.
  /// `settle(expansion)`, when given, runs as each node is taken off the open list, before the
  /// goal test, and may change the expansion's g and parent (Lazy Theta* does).
  template <typename Successors, typename Settle = NoSettle>
  PlanResult Run(const map::OccupancyGrid& grid, const PlanRequest& request,
                 const SearchPolicy& policy, Successors&& successors, Settle settle = {});

  /// During a Run: the g and parent of a node reached in this query, and whether it has been
  /// expanded.
  double g(std::uint32_t index) const { return nodes_[index].g; }
  std::int32_t parent(std::uint32_t index) const { return nodes_[index].parent; }
  bool closed(std::uint32_t index) const { return nodes_[index].closed == generation_; }

 private:
  struct OpenEntry {
    std::uint64_t priority_key;  // priority in units of 2^-32 cells
    std::uint32_t h_key;         // h in units of 1/256 cell
    std::uint32_t index;         // last tie-break: deterministic for a given grid
  };
  // Everything the search keeps per cell, together: one cache line touched per neighbour.
  // All zero to begin with (calloc); g, parent and slot mean something only under the stamps.
  struct Node {
    double g;
    std::int32_t parent;
    std::uint32_t seen;    // generation in which g and parent were written
    std::uint32_t closed;  // generation in which the node was expanded
    std::uint32_t slot;    // position in open_ while open (seen and not closed)
  };
  struct Free {
    void operator()(Node* p) const { std::free(p); }
  };
  using NodeArray = std::unique_ptr<Node[], Free>;
  /// The spare array of this thread, if any: the last one a GridSearch of `cells` cells left,
  /// with the generation it had reached (every stamp in it is at most that).
  struct Spare {
    NodeArray nodes;
    std::size_t cells = 0;
    std::uint32_t generation = 0;
    ~Spare();  ///< marks the thread's spare gone (a search destroyed later keeps its array)
  };
  static Spare& ThreadSpare();
  // Heap order: a comes out after b. A function object, not a function pointer, so that the
  // heap algorithms inline it.
  struct Later {
    bool operator()(const OpenEntry& a, const OpenEntry& b) const {
      if (a.priority_key != b.priority_key) return a.priority_key > b.priority_key;
      if (a.h_key != b.h_key) return a.h_key > b.h_key;
      return a.index > b.index;
    }
  };
  void Prepare(const map::OccupancyGrid& grid);
  // The open list is a binary min-heap with decrease-key: each open node is in it once, and
  // its Node::slot follows it, so there are no stale duplicates to pop.
  /// The open list's priority keys: f = g_weight g + w h (w the policy's weight, or the
  /// improved A*'s adaptive 1 + r / R), quantised, ties to the smaller h.
  struct KeyMaker {
    SearchPolicy policy;
    Cell goal;
    double total_distance;  ///< start to goal, straight, cells
    OpenEntry operator()(double g, int i, int j, std::uint32_t index) const;
  };

  void SiftUp(std::size_t slot);
  void SiftDown(std::size_t slot);
  void Push(const OpenEntry& entry);
  /// Removes and returns the open node of least key.
  std::uint32_t PopMin();
  /// The cells from the start to `index`, following the parents.
  std::vector<Cell> PathTo(const map::OccupancyGrid& grid, std::uint32_t index) const;
  void Place(std::size_t slot, const OpenEntry& entry) {
    open_[slot] = entry;
    nodes_[entry.index].slot = static_cast<std::uint32_t>(slot);
  }

  NodeArray nodes_;
  std::vector<OpenEntry> open_;
  std::uint32_t generation_ = 0;
  std::size_t cells_ = 0;
};

template <typename Successors, typename Settle>
PlanResult GridSearch::Run(const map::OccupancyGrid& grid, const PlanRequest& request,
                           const SearchPolicy& policy, Successors&& successors, Settle settle) {
  const auto started = std::chrono::steady_clock::now();
  PlanResult result;
  auto finish = [&](PlanStatus status) {
    result.status = status;
    result.time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started)
            .count();
    return result;
  };
  const Cell start = request.start, goal = request.goal;
  if (grid.IsBlocked(start)) return finish(PlanStatus::kStartBlocked);
  if (grid.IsBlocked(goal)) return finish(PlanStatus::kGoalBlocked);
  Prepare(grid);

  // A local copy of the policy in the key maker, which the optimiser can keep in registers.
  const KeyMaker make_entry{policy, goal, std::hypot(goal.i - start.i, goal.j - start.j)};
  auto relax = [&](std::size_t next, int ni, int nj, double next_g, std::int32_t parent) {
    Node& node = nodes_[next];
    if (node.closed == generation_) return;
    const bool open = node.seen == generation_;
    if (open && node.g <= next_g) return;
    node.seen = generation_;
    node.g = next_g;
    node.parent = parent;
    const OpenEntry entry = make_entry(next_g, ni, nj, static_cast<std::uint32_t>(next));
    if (open) {  // a lower g: the key can only fall, so the entry moves up
      Place(node.slot, entry);
      SiftUp(node.slot);
    } else {
      Push(entry);
    }
  };

  const auto width = static_cast<std::uint32_t>(grid.width());
  const auto start_index = static_cast<std::uint32_t>(grid.Index(start));
  nodes_[start_index] = Node{0.0, -1, generation_, 0, 0};
  Push(make_entry(0.0, start.i, start.j, start_index));
  const std::int64_t max_expansions = request.budget.max_expansions;
  const double max_time_s = request.budget.max_time_s;
  while (!open_.empty()) {
    const std::uint32_t index = PopMin();
    Node& node = nodes_[index];
    node.closed = generation_;
    ++result.expanded;
    Expansion expansion{static_cast<int>(index % width), static_cast<int>(index / width), index,
                        node.parent, node.g};
    settle(expansion);
    node.g = expansion.g;
    node.parent = expansion.parent;
    if (expansion.i == goal.i && expansion.j == goal.j) {
      result.cells = PathTo(grid, index);
      result.length_cells = node.g;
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
    successors(expansion, relax);
  }
  return finish(PlanStatus::kNoPath);
}

inline GridSearch::OpenEntry GridSearch::KeyMaker::operator()(double g, int i, int j,
                                                              std::uint32_t index) const {
  const int di = goal.i - i, dj = goal.j - j;
  double h;
  switch (policy.heuristic) {
    case Heuristic::kOctile:
      h = OctileDistance(di, dj);
      break;
    case Heuristic::kManhattan:
      h = static_cast<double>(std::abs(di) + std::abs(dj));
      break;
    case Heuristic::kEuclidean:
    default:
      h = std::sqrt(static_cast<double>(di) * di + static_cast<double>(dj) * dj);
      break;
  }
  double weight = policy.h_weight;
  if (policy.adaptive_h_weight && total_distance > 0.0) {
    weight = 1.0 + std::hypot(goal.i - i, goal.j - j) / total_distance;
  }
  const double priority = policy.g_weight * g + weight * h;
  // Both are >= 0, so adding one half and truncating rounds to nearest without a libm call.
  return OpenEntry{static_cast<std::uint64_t>(priority * 4294967296.0 + 0.5),
                   static_cast<std::uint32_t>(h * 256.0 + 0.5), index};
}

inline void GridSearch::Push(const OpenEntry& entry) {
  open_.push_back(entry);
  Place(open_.size() - 1, entry);
  SiftUp(open_.size() - 1);
}

inline std::uint32_t GridSearch::PopMin() {
  const std::uint32_t index = open_.front().index;
  if (open_.size() > 1) {
    Place(0, open_.back());
    open_.pop_back();
    SiftDown(0);
  } else {
    open_.pop_back();
  }
  return index;
}

inline std::vector<Cell> GridSearch::PathTo(const map::OccupancyGrid& grid,
                                            std::uint32_t index) const {
  std::vector<Cell> cells;
  for (std::int32_t at = static_cast<std::int32_t>(index); at >= 0;
       at = nodes_[static_cast<std::size_t>(at)].parent) {
    cells.push_back(grid.CellAt(static_cast<std::size_t>(at)));
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

inline void GridSearch::SiftUp(std::size_t slot) {
  const OpenEntry entry = open_[slot];
  while (slot > 0) {
    const std::size_t parent = (slot - 1) / 2;
    if (!Later{}(open_[parent], entry)) break;
    Place(slot, open_[parent]);
    slot = parent;
  }
  Place(slot, entry);
}

inline void GridSearch::SiftDown(std::size_t slot) {
  const OpenEntry entry = open_[slot];
  const std::size_t size = open_.size();
  while (true) {
    std::size_t child = 2 * slot + 1;
    if (child >= size) break;
    if (child + 1 < size && Later{}(open_[child], open_[child + 1])) ++child;
    if (!Later{}(entry, open_[child])) break;
    Place(slot, open_[child]);
    slot = child;
  }
  Place(slot, entry);
}

}  // namespace navbed::planning
