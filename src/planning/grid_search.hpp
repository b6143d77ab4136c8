#pragma once
/// GridSearch: the one best-first search engine behind every grid planner.
///
/// A policy decides the order (the priority of a node from g, h and the query), the
/// neighbourhood (8-connected without corner cutting, the Moving AI rule, or 4-connected) and
/// which of the neighbours a node may expand to (the improved A*'s five directions). Memory is
/// reused across queries: the node arrays are sized once per grid size and invalidated by a
/// generation stamp, so a query allocates nothing proportional to the map. Ties in priority
/// (quantised to 2^-32 cells so that equal sums compare equal) are broken by smaller h, then
/// by smaller cell index: deterministic, bit for bit.

#include <cstdint>
#include <vector>

#include "planning/global_planner.hpp"

namespace navbed::planning {

enum class Connectivity { kEight, kFour };

/// How a search orders and restricts its expansions.
struct SearchPolicy {
  /// Weight of g in the priority (0 for greedy best-first, 1 otherwise).
  double g_weight = 1.0;
  /// Weight of h: constant, or (adaptive) 1 + r/R with r the Euclidean distance from the node
  /// to the goal and R from the start to the goal (the paper's section 3.3.1).
  double h_weight = 1.0;
  bool adaptive_h_weight = false;
  Connectivity connectivity = Connectivity::kEight;
  /// The paper's five search directions: from each node, only the move whose direction is
  /// nearest the goal's and the moves within 90 degrees of it (45 and 90 either side).
  /// Needs kEight. Incomplete (a U-shaped trap defeats it): callers fall back to eight.
  bool five_directions = false;
};

class GridSearch {
 public:
  /// Runs one query under `policy`. Octile heuristic for 8-connected, Manhattan for
  /// 4-connected; lengths are the moves' true costs.
  PlanResult Search(const map::OccupancyGrid& grid, const PlanRequest& request,
                    const SearchPolicy& policy);

 private:
  struct OpenEntry {
    std::uint64_t priority_key;  // priority in units of 2^-32 cells
    std::uint32_t h_key;         // h in units of 1/256 cell
    std::uint32_t index;         // last tie-break: deterministic for a given grid
  };
  static bool Later(const OpenEntry& a, const OpenEntry& b);  // heap order: a after b
  void Prepare(const map::OccupancyGrid& grid);
  void Push(const OpenEntry& entry);
  OpenEntry Pop();

  // Everything the search keeps per cell, together: one cache line touched per neighbour.
  struct Node {
    double g = 0.0;
    std::int32_t parent = -1;
    std::uint32_t seen = 0;    // generation in which g and parent were written
    std::uint32_t closed = 0;  // generation in which the node was expanded
  };
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  std::uint32_t generation_ = 0;
  std::size_t cells_ = 0;
};

}  // namespace navbed::planning
