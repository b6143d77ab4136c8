#pragma once
/// DistanceField: for every cell, the exact Euclidean distance in metres from the cell's
/// centre to the nearest point of a blocked cell (the edge of its square, not its centre).
///
/// A free cell next to a wall reads 0.5 * resolution; a blocked cell reads 0. Outside the grid
/// counts as blocked by default, because the world's border is closed. The distance is
/// separable over the two axes (D^2 = phi(di) + phi(dj), phi(d) = (|d| - 1/2)^2 for d != 0 and
/// 0 for d = 0), and phi is the squared distance from a point to an interval, so each 1-D pass
/// is the Felzenszwalb-Huttenlocher (2012) lower envelope of parabolas rooted on the half-cell
/// lattice of cell centres and edges. All intermediate values are integers (in quarter cells
/// squared), so the result is exact and matches a brute force bit for bit. O(cells) time,
/// 8 bytes per cell kept (16 while computing), deterministic.

#include <cstddef>
#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

struct DistanceFieldOptions {
  /// Treat everything outside the grid as blocked (a closed border). When false, a grid with
  /// no blocked cell gives +inf everywhere.
  bool outside_is_blocked = true;
};

class DistanceField {
 public:
  DistanceField() = default;
  /// Computes the field of `grid` in O(cells).
  explicit DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options = {});
  /// Recomputes the field for `grid`, reusing this field's memory (for callers that compute
  /// one every control cycle: no allocation once the buffers are large enough).
  void Compute(const OccupancyGrid& grid, DistanceFieldOptions options = {});

  int width() const { return width_; }
  int height() const { return height_; }
  /// Distance from the centre of in-bounds cell c to the nearest blocked cell, m (checked).
  double Distance(Cell c) const;
  /// All distances, row-major from the bottom row, m.
  const std::vector<double>& distances_m() const { return distances_m_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<double> distances_m_;
  std::vector<double> scratch_;  ///< the first pass's output
};

/// Exact distance from world point p to the nearest blocked cell (or the outside, which is
/// blocked), m, searched out to `search_radius_m`: the result is min(true distance,
/// search_radius_m). Cost O((search_radius / resolution)^2); meant for one-off checks.
double PointClearance(const OccupancyGrid& grid, const Vec2& p_m, double search_radius_m);

/// The grid with every cell blocked whose centre lies closer than `radius_m` (strictly) to a
/// blocked cell or, when the field treats it so, to the outside: the cells where a disc of that
/// radius centred on the cell would overlap an obstacle. `field` must be the field of `grid`.
OccupancyGrid Inflate(const OccupancyGrid& grid, const DistanceField& field, double radius_m);
/// Convenience: computes the field with default options first.
OccupancyGrid Inflate(const OccupancyGrid& grid, double radius_m);

}  // namespace navbed::map
