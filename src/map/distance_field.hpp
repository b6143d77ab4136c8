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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "map/occupancy_grid.hpp"

namespace navbed::map {

struct DistanceFieldOptions {
  /// Treat everything outside the grid as blocked (a closed border). When false, a grid with
  /// no blocked cell gives +inf everywhere.
  bool outside_is_blocked = true;
  /// Distances up to this are exact, m; a cell farther from every blocked cell reads +inf
  /// (for callers that cap the clearance: the row pass leaves out what cannot come below it).
  double cap_m = std::numeric_limits<double>::infinity();
};

class DistanceField {
 public:
  DistanceField() = default;
  /// Computes the field of `grid` in O(cells).
  explicit DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options = {});
  /// Recomputes the field for `grid`, reusing this field's memory (for callers that compute
  /// one every control cycle: no allocation once the buffers are large enough).
  void Compute(const OccupancyGrid& grid, DistanceFieldOptions options = {});
  /// The field of `coarse` with each cell split into subdivision x subdivision cells
  /// (map::Subdivide(coarse, subdivision), whose resolution it has): the same to the bit as
  /// Compute(Subdivide(coarse, subdivision), options), the first pass made once per coarse
  /// column instead of once per fine one, and no fine grid needed.
  void ComputeSubdivided(const OccupancyGrid& coarse, int subdivision,
                         DistanceFieldOptions options = {});

  int width() const { return width_; }
  int height() const { return height_; }
  /// Distance from the centre of in-bounds cell c to the nearest blocked cell, m (checked).
  double Distance(Cell c) const;
  /// All distances, row-major from the bottom row, m.
  const std::vector<double>& distances_m() const { return distances_m_; }
  /// The options it was computed with.
  const DistanceFieldOptions& options() const { return options_; }

 private:
  /// The second pass, along the rows, over distances_m_ holding the first pass's values (each
  /// row filled by fill_row(j, row) first), and the square roots.
  template <typename FillRow>
  void RowPass(double resolution_m, FillRow fill_row);

  int width_ = 0;
  int height_ = 0;
  DistanceFieldOptions options_;
  std::vector<double> distances_m_;
  std::vector<double> row_;  ///< one row of the second pass
};

/// The field of `grid`, made once for each grid (compared whole) and options asked for lately
/// and shared read-only by every part, episode and thread that asks (the scenario's checks, the
/// world's clearance, the planners' inflation, the shortest-path metric): core/shared_cache.hpp,
/// the 8 newest fields up to 512 MiB.
std::shared_ptr<const DistanceField> SharedDistanceField(const OccupancyGrid& grid,
                                                         DistanceFieldOptions options = {});

/// A lower bound of the distance from world point p to the nearest blocked cell, from a field's
/// `distances_m` (row-major, width x height cells of `resolution_m` from `origin_m`); `outside`
/// off the grid. The field is exact at cell centres and 1-Lipschitz, so each of the (up to)
/// four centres around p gives the bound d(c) - |p - c|; the largest is taken. Where the field
/// is locally linear that is nearly exact, where the one centre's bound alone is up to a whole
/// diagonal short (measured on random maps: 0.0095 m short on average against 0.031 m, on
/// 0.1 m cells; on a ridge between two obstacles both can be a diagonal short). A caller to
/// whom every value of at least `enough` is alike gets the first centre's bound when that is
/// already there. Inline: the DWA's innermost call. (A point on a cell edge may land in either
/// neighbour; the bound holds for both.)
inline double FieldLowerBound(const double* distances_m, int width, int height,
                              const Vec2& origin_m, double resolution_m, double inverse_resolution,
                              const Vec2& p_m, double outside,
                              double enough = std::numeric_limits<double>::infinity()) {
  const double x = (p_m.x() - origin_m.x()) * inverse_resolution;
  const double y = (p_m.y() - origin_m.y()) * inverse_resolution;
  // Written so that NaN lands outside; inside, truncation is the floor.
  if (!(x >= 0.0 && y >= 0.0 && x < width && y < height)) return outside;
  const int i = static_cast<int>(x), j = static_cast<int>(y);
  const double* row = distances_m + static_cast<std::size_t>(j) * width;
  // p is at most half a diagonal from its cell's centre: where even that leaves `enough`, no
  // square root is taken (0.7071067811865476 >= sqrt(1/2)).
  const double surely = row[i] - resolution_m * 0.7071067811865476;
  if (surely >= enough) return surely;
  const double dx = x - (i + 0.5), dy = y - (j + 0.5);
  double best = row[i] - resolution_m * std::sqrt(dx * dx + dy * dy);
  // At least `enough` is as good as anything more to the caller: the neighbours need not be
  // read.
  if (best >= enough) return best;
  // The neighbours on p's side of its cell's centre, where they are on the grid (else the cell
  // itself again, with a longer offset: still a bound). A neighbour is at least |ex| (or |ey|)
  // cells away, so one that cannot beat the best so far takes no square root.
  const int ni = dx >= 0.0 ? (i + 1 < width ? i + 1 : i) : (i > 0 ? i - 1 : i);
  const int nj = dy >= 0.0 ? (j + 1 < height ? j + 1 : j) : (j > 0 ? j - 1 : j);
  const double ex = std::abs(dx) - 1.0, ey = std::abs(dy) - 1.0;  // offsets to them
  const double* other = distances_m + static_cast<std::size_t>(nj) * width;
  const auto consider = [&](double d, double ox, double oy, double nearest) {
    // (The 1e-9 keeps the test on the safe side of the square root's last bit.)
    if (d - resolution_m * nearest * (1.0 - 1e-9) > best)
      best = std::max(best, d - resolution_m * std::sqrt(ox * ox + oy * oy));
  };
  consider(row[ni], ex, dy, -ex);
  consider(other[i], dx, ey, -ey);
  consider(other[ni], ex, ey, std::max(-ex, -ey));
  return std::max(0.0, best);
}

/// The same for `field`, the field of `grid`.
inline double FieldLowerBound(const OccupancyGrid& grid, const DistanceField& field,
                              const Vec2& p_m, double outside,
                              double enough = std::numeric_limits<double>::infinity()) {
  return FieldLowerBound(field.distances_m().data(), grid.width(), grid.height(), grid.origin_m(),
                         grid.resolution_m(), 1.0 / grid.resolution_m(), p_m, outside, enough);
}

/// Exact distance from world point p to the nearest blocked cell (or the outside, which is
/// blocked), m, searched out to `search_radius_m`: the result is min(true distance,
/// search_radius_m). Cost O((search_radius / resolution)^2); meant for one-off checks.
double PointClearance(const OccupancyGrid& grid, const Vec2& p_m, double search_radius_m);
/// The same value to the bit with `field`, the grid's field (with the outside blocked, as
/// the default options have it; with a cap, points beyond it are searched as above): the nearest
/// blocked square lies within the offset from p's cell centre of that centre's distance, so only
/// the ring of cells between those two circles is searched (near the walls of Stage's 0.02 m
/// cave: 1.1 us a query instead of 2.5).
double PointClearance(const OccupancyGrid& grid, const DistanceField& field, const Vec2& p_m,
                      double search_radius_m);

/// The grid with every cell blocked whose centre lies closer than `radius_m` (strictly) to a
/// blocked cell or, when the field treats it so, to the outside: the cells where a disc of that
/// radius centred on the cell would overlap an obstacle. `field` must be the field of `grid`.
OccupancyGrid Inflate(const OccupancyGrid& grid, const DistanceField& field, double radius_m);
/// Convenience: computes the field with default options first.
OccupancyGrid Inflate(const OccupancyGrid& grid, double radius_m);

}  // namespace navbed::map
