#pragma once
/// Jump Point Search (Harabor and Grastien 2011) for 8-connected grids without corner cutting.
///
/// Same optimal octile lengths as A* on the Moving AI graph, far fewer expansions: from each
/// expanded node only the pruned directions are scanned, and a scan jumps over cells until the
/// goal, a forced neighbour (a side cell that opens up beside a wall that ended), or, for a
/// diagonal, a straight scan that finds one. Without corner cutting a diagonal step needs both
/// orthogonal cells free, so diagonal moves have no forced neighbours (the variant of
/// PathFinding.js's "diagonal only when no obstacles"; written here from the rules, not copied).
/// The path is returned as grid moves: the segments between jump points are filled in.

#include <optional>
#include <vector>

#include "planning/grid_search.hpp"

namespace navbed::planning {

/// Straight scans test 64 cells per machine word on bit-packed rows and columns of the grid,
/// and single cells are looked up in a copy padded with a ring of blocked cells (no bounds
/// tests); both are built on the first query and rebuilt only when the grid's cells change
/// (checked with one memcmp per query, a few microseconds on a 512x512 map).
class JumpPointSearch : public GlobalPlanner {
 public:
  /// `bit_scans` false scans one cell at a time: slower, kept as the reference in tests.
  explicit JumpPointSearch(bool bit_scans = true) : bit_scans_(bit_scans) {}
  std::string_view name() const override { return "jps"; }
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) override;

  /// One bit per cell (1 = blocked) along each row or each column, bits past a line's end set.
  struct BitLines {
    int lines = 0, length = 0, words = 0;
    std::vector<std::uint64_t> bits;
    void Build(int line_count, int line_length, const std::uint8_t* cells, bool rows);
    /// Line l's words, or nullptr outside the grid (all blocked).
    const std::uint64_t* Line(int l) const {
      return l < 0 || l >= lines ? nullptr : bits.data() + static_cast<std::size_t>(l) * words;
    }
    /// The first jump point from position `pos` of line l in direction dir (+1 or -1): the
    /// goal (`goal_pos`, or -1 when not on this line), or a cell with a forced neighbour on
    /// line l +- 1; nullopt when a blocked cell comes first.
    std::optional<int> Scan(int l, int pos, int dir, int goal_pos) const;
  };

 private:
  /// The padded copy and the bit lines of `grid`, when it differs from the last one.
  void RebuildIfChanged(const map::OccupancyGrid& grid);
  bool bit_scans_;
  GridSearch search_;
  BitLines rows_, columns_;
  std::vector<std::uint8_t> padded_;  // the grid inside a ring of blocked cells
  std::vector<std::uint8_t> built_cells_;
  int built_width_ = -1, built_height_ = -1;
};

}  // namespace navbed::planning
