#pragma once
/// The rolling window (the paper's section 4.2): a local occupancy grid centred on the robot,
/// rebuilt at each scan from the known map fused with the latest scan's hits (beams clear by
/// the rebuild: nothing is remembered from earlier scans), with a distance field for the DWA's
/// clearance. Cells hit by the lidar but free on the known map are the unknown obstacles; the
/// fusion planner adds them to its planning map and replans.
///
/// How it is made fast (the control cycle's budget is well under a millisecond): the known
/// map never changes, so its distance field is computed once, at the window's resolution
/// (an integer subdivision of the map's cells, so that it is exact at the fine cell centres),
/// for the whole map. Each scan then only marks the sensed cells that the known map does not
/// explain and computes their field over their bounding box grown by `reach_m`. The clearance
/// is the smaller of the two, capped at `reach_m` (farther obstacles are all alike to the
/// DWA), which equals the field of the fused window up to that cap. Pure; SI units;
/// deterministic.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "map/distance_field.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::control {

/// Cap on the side of a tile of the fine field, cells.
inline constexpr std::int64_t kMaxTileSide = 4096;
/// Cap on the cells of a known map's fine field over the whole map: a tile's worth (16 Mi,
/// 128 MiB of distances).
inline constexpr std::size_t kMaxFineCells = static_cast<std::size_t>(kMaxTileSide * kMaxTileSide);

struct RollingWindowConfig {
  double size_m = 6.0;         ///< side of the square window, > 0
  /// Requested cell size, > 0. The window uses the smallest integer subdivision of the known
  /// map's cells not coarser than this (the map's own resolution when that is finer).
  double resolution_m = 0.05;
  double reach_m = 1.0;        ///< clearances are capped here, > 0
  /// A return closer than this to a known obstacle is the known obstacle, m, >= 0 (measured
  /// with the field's lower bound, so up to half a window-cell diagonal more). Callers with a
  /// noisy lidar pass about three standard deviations.
  double known_tolerance_m = 0.02;
  /// How far beyond a return, along its beam, the known map's cell it marks (unknown_cells(),
  /// what the planner replans around) is looked up, m, >= 0: the obstacle is behind a return
  /// that noise made short, and a short return on a cell's face would otherwise mark the free
  /// cell in front. The window's own cells stay at the return. Capped at a quarter of a known
  /// cell. Callers with a noisy lidar pass about three standard deviations; 0 for an exact
  /// one.
  double behind_return_m = 0.0;
  /// The known map's fine field covers the whole map when it has at most this many cells;
  /// beyond, it covers a tile around the robot, recomputed as the robot moves (see
  /// RollingWindow). Tests lower it to exercise tiles on small maps.
  std::size_t max_fine_cells = kMaxFineCells;
};

/// A scan as the window needs it: the sensor pose, beam angles relative to its heading, ranges
/// (max_range_m where nothing was hit).
struct ScanView {
  Pose2 pose;
  const std::vector<double>* angles_rad = nullptr;
  const std::vector<double>* ranges_m = nullptr;
  double max_range_m = 0.0;
};

/// The cell of `grid` a lidar return at `hit_m` along `direction` (unit, from the sensor) came
/// from: the one containing the point, except that on (within 1% of a cell of) a cell edge it
/// is the cell beyond that edge along the beam. A beam grazing an obstacle's face returns a
/// point on the face; nudging it along the beam would leave it outside, in the free cell next
/// to the obstacle. `on_edge` (optional) tells whether the edge rule decided. nullopt off the
/// grid.
/// Inline: the window calls it twice for each return of each scan.
inline std::optional<Cell> CellBeyond(const map::OccupancyGrid& grid, const Vec2& hit_m,
                                      const Vec2& direction, bool* on_edge = nullptr) {
  const double res = grid.resolution_m();
  const Vec2 local = (hit_m - grid.origin_m()) / res;
  const double tolerance = 0.01;  // of a cell
  bool edge = false;
  // Within the tolerance of the nearest grid line: the same test as |x - round(x)| < tolerance
  // without round's library call. Where x lies within a cell's half of a line, its distance to
  // that line is exact (x and the line within a factor of two, or the line 0), as |x - round(x)|
  // is: the two agree to the bit wherever the test is near its threshold.
  const auto axis = [&](double x, double d) {
    const double below = std::floor(x);
    const double up = x - below, down = (below + 1.0) - x;  // to the lines below and above
    if ((up < tolerance || down < tolerance) && d != 0.0) {
      edge = true;
      return static_cast<int>(below) + (up < tolerance ? 0 : 1) - (d < 0.0 ? 1 : 0);
    }
    return static_cast<int>(below);
  };
  const Cell cell{axis(local.x(), direction.x()), axis(local.y(), direction.y())};
  if (on_edge) *on_edge = edge;
  if (!grid.InBounds(cell)) return std::nullopt;
  return cell;
}

class RollingWindow {
 public:
  /// Computes the known map's fine field (O(map cells x subdivision^2), once) when the whole
  /// map fits config.max_fine_cells; else the field covers a tile around the robot: a square
  /// of side 2 (scan range + window size + reach + 1 m), made at the first Update() and
  /// again whenever the robot is more than half a window from its centre. The tile extends
  /// past the map's border where it reaches it (those cells blocked, as the outside is), so
  /// clearances within the window, and queries up to the scan range from the robot, are the
  /// same as over the whole map. Before the first Update() a tiled window reads 0 everywhere.
  /// `known` is copied where needed; it need not outlive the window.
  explicit RollingWindow(const map::OccupancyGrid& known, RollingWindowConfig config = {});

  /// Rebuilds the window around scan.pose from the known map and the scan's hits.
  void Update(const ScanView& scan);
  /// Adds `known_cells` (cells of the known map's indexing, say the planner's memory of what
  /// earlier scans sensed) to the latest scan's hits, where they lie in the window: the
  /// clearance then sees obstacles the lidar does not see now (behind a limited field of view).
  /// Until the next Update().
  void Remember(const std::vector<Cell>& known_cells);
  /// Whether the fine field covers a tile rather than the whole map.
  bool tiled() const { return tiled_; }

  /// The window's cell size, m (see RollingWindowConfig::resolution_m).
  double resolution_m() const { return known_.resolution_m() / subdivision_; }
  /// The fused window (known map and the latest hits; world frame, origin at its lower-left
  /// corner), for drawing and tests; built on first use after each Update() (the clearance
  /// does not need it). Empty before the first Update().
  const map::OccupancyGrid& grid() const;
  /// min(distance from p to the nearest obstacle, reach_m), m: the known map everywhere (its
  /// outside is blocked, so 0 there), the latest scan's hits inside the window. Exact at the
  /// window's cell centres, a lower bound elsewhere (Lookup::At).
  /// The sensed cells' field is computed by the first call after an Update() (a window whose
  /// clearance nobody asks for, as in a Python environment without the expert, never pays
  /// for it); so a window is not to be read from two threads at once. Always inlined: the
  /// rollouts' innermost call (the paper family 1962x -> 2029x once the rollouts' queries had a
  /// loop of their own; level before).
  [[gnu::always_inline]] double Clearance(const Vec2& p_m) const {
    double d = InOpenBox(p_m)
                   ? config_.reach_m
                   : std::min(config_.reach_m, fine_lookup_.At(p_m, 0.0, config_.reach_m));
    if (has_sensed_) {
      if (sensed_field_stale_) RefreshSensedField();
      d = std::min(d, sensed_lookup_.At(p_m, config_.reach_m, d));
    }
    return d;
  }
  /// A lower bound of the distance from p to the nearest obstacle of the known map alone (its
  /// outside blocked; a tile's outside counts as free), m, not capped; 0 off the field.
  double KnownClearance(const Vec2& p_m) const { return fine_lookup_.At(p_m, 0.0); }
  /// Cells of the known map (its own indexing) hit by the latest scan while free on the known
  /// map: the unknown obstacles, sorted and without duplicates. A cell whose only return lies
  /// on its edge or corner (CellBeyond's edge rule) needs a second return to count.
  const std::vector<Cell>& unknown_cells() const { return unknown_cells_; }
  /// The latest scan's beam directions, world frame, unit length (one per beam).
  const std::vector<Vec2>& beam_directions() const { return directions_; }

 private:
  /// A field for fast lookups: map::FieldLowerBound, `outside` off the grid.
  struct Lookup {
    Vec2 origin_m = Vec2::Zero();
    double resolution_m = 1.0, inverse_resolution = 1.0;
    int width = 0, height = 0;
    const double* distances_m = nullptr;
    double At(const Vec2& p_m, double outside,
              double enough = std::numeric_limits<double>::infinity()) const {
      return map::FieldLowerBound(distances_m, width, height, origin_m, resolution_m,
                                  inverse_resolution, p_m, outside, enough);
    }
  };
  static Lookup LookupOf(const map::OccupancyGrid& grid, const map::DistanceField& field);
  /// Whether p lies where the known map's lookup is sure to read at least reach_m: a known map
  /// without a blocked cell (mapless) is clear of its border by more than reach_m plus two cells
  /// inside open_lo_ to open_hi_ (empty otherwise), which spares the DWA's queries there the
  /// lookup (the same value: the lookup's bound there is reach_m or more, capped to reach_m).
  bool InOpenBox(const Vec2& p_m) const {
    return p_m.x() > open_lo_.x() && p_m.y() > open_lo_.y() && p_m.x() < open_hi_.x() &&
           p_m.y() < open_hi_.y();
  }
  Vec2 open_lo_ = Vec2::Zero(), open_hi_ = Vec2::Zero();
  // Update()'s steps, in order.
  /// A tiled window: a new tile centred on the robot when it has moved half a window.
  void MoveTileIfNeeded(const ScanView& scan);
  /// The window's cells around `pose`: i0_, j0_, cells_.
  void PlaceWindow(const Pose2& pose);
  /// directions_: each beam's world-frame unit vector.
  void UpdateDirections(const ScanView& scan);
  /// unknown_cells_ and the window's fine cells the returns mark (in beam order, unsorted).
  std::vector<Cell> MarkReturns(const ScanView& scan);
  /// The sensed cells' grid (sensed_, its field made lazily) and sensed_points_m_.
  void BuildSensedField(const std::vector<Cell>& sensed);
  std::vector<Cell> sensed_fine_;  ///< the fine cells the sensed field is made of
  /// Makes fine_ the fine cells [i0, i0 + width) x [j0, j0 + height) of the known map
  /// subdivided by subdivision_ (cells off the map blocked) with its field.
  void BuildFine(std::int64_t i0, std::int64_t j0, std::int64_t width, std::int64_t height);

  RollingWindowConfig config_;
  map::OccupancyGrid known_;
  int subdivision_ = 1;            ///< window cells per known cell along each axis
  bool tiled_ = false;
  Vec2 tile_centre_m_ = Vec2::Zero();
  /// The known map (or a tile of it) at the window's cells, with its field (outside blocked).
  /// A whole map's is shared read-only by every window of the same known map and subdivision
  /// (SharedFineMap: windows of one map across episodes and threads); a tile is its own.
  struct FineMap {
    map::OccupancyGrid grid;
    std::shared_ptr<const map::DistanceField> field;
  };
  /// The known map's fine map: computed, or the one a window of the same map made before.
  static std::shared_ptr<const FineMap> SharedFineMap(const map::OccupancyGrid& known,
                                                      int subdivision);
  static FineMap MakeFineMap(const map::OccupancyGrid& known, int subdivision, std::int64_t i0,
                             std::int64_t j0, std::int64_t width, std::int64_t height,
                             bool outside_blocked);
  std::shared_ptr<const FineMap> fine_;
  Lookup fine_lookup_;
  int i0_ = 0, j0_ = 0, cells_ = 0;  ///< the window: cells [i0, i0 + cells) of fine_->grid
  mutable map::OccupancyGrid grid_;  ///< the fused window, built by grid()
  mutable bool grid_stale_ = true;
  map::OccupancyGrid sensed_;      ///< the sensed-only cells over their grown bounding box
  /// Its field and lookup, made when first needed after an Update().
  void RefreshSensedField() const;
  mutable map::DistanceField sensed_field_;
  mutable Lookup sensed_lookup_;
  mutable bool sensed_field_stale_ = false;
  bool has_sensed_ = false;
  std::vector<double> cached_angles_rad_;  ///< the beam angles directions_ was made for ...
  std::vector<Vec2> beam_unit_;            ///< ... and their unit vectors, sensor frame
  std::vector<Vec2> directions_;
  std::vector<Cell> unknown_cells_;
  std::vector<Vec2> sensed_points_m_;
};

}  // namespace navbed::control
