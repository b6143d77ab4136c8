#include "control/rolling_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/check.hpp"
#include "core/shared_cache.hpp"

namespace navbed::control {
namespace {

/// Sorts `cells` into Cell's order (j, then i), as std::sort would, by sorting 64-bit keys that
/// order alike (each index offset by 2^31, j in the high half): the same cells in the same
/// order, faster than comparing the pairs (BARN mapless runs at 178x with it, 171x with std::sort
/// on the pairs: tools/bench/ab, 2026-12-25).
void SortCells(std::vector<Cell>& cells) {
  constexpr std::uint32_t kOffset = 0x80000000u;
  std::vector<std::uint64_t> keys(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    keys[k] = (std::uint64_t{static_cast<std::uint32_t>(cells[k].j) ^ kOffset} << 32) |
              (static_cast<std::uint32_t>(cells[k].i) ^ kOffset);
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    cells[k] = Cell{static_cast<int>(static_cast<std::uint32_t>(keys[k]) ^ kOffset),
                    static_cast<int>(static_cast<std::uint32_t>(keys[k] >> 32) ^ kOffset)};
  }
}

}  // namespace

RollingWindow::RollingWindow(const map::OccupancyGrid& known, RollingWindowConfig config)
    : config_(config), known_(known) {
  NAVBED_CHECK(config.size_m > 0.0 && config.resolution_m > 0.0 && config.reach_m > 0.0,
               config.size_m, config.resolution_m, config.reach_m);
  NAVBED_CHECK(known.cell_count() > 0);
  // The subdivision: fine enough for the request.
  const double ratio = known.resolution_m() / config.resolution_m;
  subdivision_ = std::max(1, static_cast<int>(std::ceil(ratio - 1e-9)));
  const std::int64_t w = std::int64_t{known.width()} * subdivision_;
  const std::int64_t h = std::int64_t{known.height()} * subdivision_;
  tiled_ = w > map::kMaxGridSide || h > map::kMaxGridSide ||
           static_cast<std::size_t>(w * h) > config.max_fine_cells;
  if (!tiled_) BuildFine(0, 0, w, h);  // else at the first Update()
  if (!tiled_ && known.BlockedCount() == 0) {
    // Only the border: a fine cell's centre a point's distance from it less half a diagonal
    // away, its bound another half diagonal less (FieldLowerBound's first read).
    const double margin = config.reach_m + 2.0 * resolution_m();
    const Vec2 size = known.resolution_m() * Vec2(double(known.width()), double(known.height()));
    open_lo_ = known.origin_m() + Vec2(margin, margin);
    open_hi_ = known.origin_m() + size - Vec2(margin, margin);
  }
}

RollingWindow::FineMap RollingWindow::MakeFineMap(const map::OccupancyGrid& known, int n,
                                                  std::int64_t i0, std::int64_t j0,
                                                  std::int64_t width, std::int64_t height,
                                                  bool outside_blocked) {
  const double res = known.resolution_m() / n;
  FineMap fine;
  const map::DistanceFieldOptions options{outside_blocked};
  const bool whole = i0 == 0 && j0 == 0 && width == std::int64_t{known.width()} * n &&
                     height == std::int64_t{known.height()} * n;
  if (whole) {
    // The whole map undivided is the known map, whose field is the one every part asks for
    // (map::SharedDistanceField); divided, its field is made from the known map's cells.
    fine.grid = map::Subdivide(known, n);
    if (n == 1) {
      fine.field = map::SharedDistanceField(fine.grid, options);
    } else {
      auto field = std::make_shared<map::DistanceField>();
      field->ComputeSubdivided(known, n, options);
      fine.field = std::move(field);
    }
    return fine;
  }
  fine.grid = map::OccupancyGrid(static_cast<int>(width), static_cast<int>(height), res,
                                 known.origin_m() + res * Vec2(double(i0), double(j0)));
  const auto coarse = [n](std::int64_t f) {  // floor division, for tiles past the border
    return static_cast<int>(f >= 0 ? f / n : -((-f + n - 1) / n));
  };
  for (int j = 0; j < fine.grid.height(); ++j) {
    for (int i = 0; i < fine.grid.width(); ++i) {
      if (known.IsBlocked(Cell{coarse(i0 + i), coarse(j0 + j)}))
        fine.grid.SetBlocked(Cell{i, j}, true);
    }
  }
  // A tile's field is its own (tiles would only crowd the shared fields' cache out).
  fine.field = std::make_shared<const map::DistanceField>(fine.grid, options);
  return fine;
}

std::shared_ptr<const RollingWindow::FineMap> RollingWindow::SharedFineMap(
    const map::OccupancyGrid& known, int subdivision) {
  struct Key {
    map::OccupancyGrid known;
    int subdivision;
    bool operator==(const Key& other) const {
      return subdivision == other.subdivision && known == other.known;
    }
  };
  // The last 4 maps, up to 256 MiB of fine maps.
  static SharedCache<Key, FineMap> cache(4, std::size_t{256} << 20, [](const FineMap& f) {
    return f.grid.cell_count() * (sizeof(double) + 1);
  });
  return cache.Get(Key{known, subdivision}, [&] {
    return MakeFineMap(known, subdivision, 0, 0, std::int64_t{known.width()} * subdivision,
                       std::int64_t{known.height()} * subdivision, true);
  });
}

void RollingWindow::BuildFine(std::int64_t i0, std::int64_t j0, std::int64_t width,
                              std::int64_t height) {
  // The whole map's outside is blocked; a tile's outside is more of the map (its cells past
  // the map's border are blocked cells of the tile itself).
  fine_ = tiled_ ? std::make_shared<const FineMap>(
                       MakeFineMap(known_, subdivision_, i0, j0, width, height, false))
                 : SharedFineMap(known_, subdivision_);
  fine_lookup_ = LookupOf(fine_->grid, *fine_->field);
}

RollingWindow::Lookup RollingWindow::LookupOf(const map::OccupancyGrid& grid, const map::DistanceField& field) {
  return Lookup{grid.origin_m(), grid.resolution_m(), 1.0 / grid.resolution_m(), grid.width(),
                grid.height(), field.distances_m().data()};
}

const map::OccupancyGrid& RollingWindow::grid() const {
  if (!grid_stale_) return grid_;
  grid_stale_ = false;
  if (cells_ == 0) return grid_;
  const double res = fine_->grid.resolution_m();
  grid_ = map::OccupancyGrid(cells_, cells_, res,
                             fine_->grid.origin_m() + res * Vec2(double(i0_), double(j0_)));
  for (int j = 0; j < cells_; ++j) {
    for (int i = 0; i < cells_; ++i) {
      if (fine_->grid.IsBlocked(Cell{i0_ + i, j0_ + j})) grid_.SetBlocked(Cell{i, j}, true);
    }
  }
  for (const Vec2& p : sensed_points_m_) grid_.SetBlocked(*grid_.CellContaining(p), true);
  return grid_;
}

void RollingWindow::MoveTileIfNeeded(const ScanView& scan) {
  if (tiled_ &&
      (!fine_ || (scan.pose.p_m - tile_centre_m_).cwiseAbs().maxCoeff() > 0.5 * config_.size_m)) {
    // A new tile centred on the robot: returns up to the scan's range, the window and the
    // reach of its clearances all stay inside it until the robot has moved half a window.
    const double fine_res = known_.resolution_m() / subdivision_;
    const double half_m = scan.max_range_m + config_.size_m + config_.reach_m + 1.0;
    // At most 4096 cells a side (16 Mi cells, as a whole-map field): at 0.05 m a lidar of up
    // to about 90 m is covered; returns beyond a tile are not sensed.
    const std::int64_t side = std::min<std::int64_t>(kMaxTileSide, 2 * static_cast<std::int64_t>(std::ceil(half_m / fine_res)));
    const Vec2 local = (scan.pose.p_m - known_.origin_m()) / fine_res;
    BuildFine(static_cast<std::int64_t>(std::floor(local.x())) - side / 2,
              static_cast<std::int64_t>(std::floor(local.y())) - side / 2, side, side);
    tile_centre_m_ = scan.pose.p_m;
  }
}

void RollingWindow::PlaceWindow(const Pose2& pose) {
  const double res = fine_->grid.resolution_m();
  const int cells = std::max(1, static_cast<int>(std::ceil(config_.size_m / res - 1e-9)));
  // The window's cells are the fine cells of the known map (so it does not shimmer as the
  // robot moves): (i0 + i, j0 + j) of fine_->grid is (i, j) of the window.
  const Vec2& origin = fine_->grid.origin_m();
  i0_ = static_cast<int>(std::floor((pose.p_m.x() - origin.x()) / res - 0.5 * cells));
  j0_ = static_cast<int>(std::floor((pose.p_m.y() - origin.y()) / res - 0.5 * cells));
  cells_ = cells;
  grid_stale_ = true;
}

void RollingWindow::UpdateDirections(const ScanView& scan) {
  // Beam directions: the sensor-frame unit vectors are cached while the angles stay the same.
  if (cached_angles_rad_ != *scan.angles_rad) {
    cached_angles_rad_ = *scan.angles_rad;
    beam_unit_ = UnitVectors(cached_angles_rad_);
  }
  const double cy = std::cos(scan.pose.yaw_rad), sy = std::sin(scan.pose.yaw_rad);
  directions_.resize(beam_unit_.size());
  for (std::size_t b = 0; b < beam_unit_.size(); ++b) {
    directions_[b] = Rotated(beam_unit_[b], cy, sy);
  }
}

std::vector<Cell> RollingWindow::MarkReturns(const ScanView& scan) {
  const int cells = cells_;
  // Hits: a point just beyond each return, inside the obstacle that reflected it.
  unknown_cells_.clear();
  sensed_points_m_.clear();
  // At most a quarter of a known cell: a larger step would carry a real obstacle's return
  // into the cell behind it (measured: at 0.2 m noise on 1 m cells, 24.5 % collisions with
  // 0.6 m, 17.5 % with 0.25 m, 16 % with none).
  const double behind_m = std::min(config_.behind_return_m, 0.25 * known_.resolution_m());
  const bool open_explains_none = config_.known_tolerance_m < config_.reach_m;
  std::vector<Cell> sensed;     // fine cells
  std::vector<Cell> edge_hits;  // known cells of returns on an edge (see below)
  for (std::size_t b = 0; b < scan.ranges_m->size(); ++b) {
    const double range = (*scan.ranges_m)[b];
    if (!(range < scan.max_range_m)) continue;
    const Vec2 end = scan.pose.p_m + range * directions_[b];
    // A return in (or on the face of) a known obstacle's cell marks nothing (a cheap test
    // first: most returns are of the known map's walls; either test skips the beam).
    const auto fine = CellBeyond(fine_->grid, end, directions_[b]);
    if (!fine || fine_->grid.IsBlocked(*fine)) continue;
    // Explained by the known map: the return lies on (or within the tolerance of) a known
    // obstacle. A beam grazing a wall at a shallow angle returns just off its face. (Inside
    // the open box the lookup reads at least reach_m: no lookup needed when that is more.)
    if (!(open_explains_none && InOpenBox(end)) &&
        fine_lookup_.At(end, 0.0) <= config_.known_tolerance_m)
      continue;
    bool on_edge = false;
    // The known map's cell (for replanning) is looked up behind the return; the window's own
    // cells (for the DWA's clearance) stay where the return is, the cautious side.
    const Vec2 behind = end + behind_m * directions_[b];
    const auto known_cell = CellBeyond(known_, behind, directions_[b], &on_edge);
    // (Neighbouring beams often end in the same cell: listed once, the sort below has less.
    // An edge hit is listed for each return: it counts with a second.)
    if (known_cell && on_edge) {
      edge_hits.push_back(*known_cell);
    } else if (known_cell && (unknown_cells_.empty() || !(unknown_cells_.back() == *known_cell))) {
      unknown_cells_.push_back(*known_cell);
    }
    const Cell in_window{fine->i - i0_, fine->j - j0_};
    if (in_window.i < 0 || in_window.j < 0 || in_window.i >= cells || in_window.j >= cells) continue;
    if (sensed.empty() || !(sensed.back() == *fine)) sensed.push_back(*fine);
  }
  // A return on a cell's edge or corner is as likely its neighbour's: such a cell counts only
  // with a second return in this scan.
  SortCells(edge_hits);
  for (std::size_t k = 0; k + 1 < edge_hits.size(); ++k) {
    if (edge_hits[k] == edge_hits[k + 1]) unknown_cells_.push_back(edge_hits[k]);
  }
  SortCells(unknown_cells_);
  unknown_cells_.erase(std::unique(unknown_cells_.begin(), unknown_cells_.end()), unknown_cells_.end());
  // The fine cells need no order and may repeat (BuildSensedField: the same field and box).
  return sensed;
}

void RollingWindow::BuildSensedField(const std::vector<Cell>& sensed) {
  const double res = fine_->grid.resolution_m();
  const Vec2& origin = fine_->grid.origin_m();
  // The sensed cells' field over their bounding box grown by reach (not clipped to the window:
  // a query just outside the window may still be near a hit inside it).
  const int grow = static_cast<int>(std::ceil(config_.reach_m / res));
  sensed_points_m_.clear();
  int lo_i = sensed[0].i, hi_i = sensed[0].i, lo_j = sensed[0].j, hi_j = sensed[0].j;
  for (const Cell& c : sensed) {
    lo_i = std::min(lo_i, c.i), hi_i = std::max(hi_i, c.i);
    lo_j = std::min(lo_j, c.j), hi_j = std::max(hi_j, c.j);
    sensed_points_m_.push_back(fine_->grid.CellCenter(c));
  }
  lo_i -= grow, lo_j -= grow, hi_i += grow, hi_j += grow;
  map::OccupancyGrid grid(hi_i - lo_i + 1, hi_j - lo_j + 1, res,
                          origin + res * Vec2(double(lo_i), double(lo_j)));
  for (const Cell& c : sensed) grid.SetBlocked(Cell{c.i - lo_i, c.j - lo_j}, true);
  // The same cells in the same box as before (a fifth of the paper family's cycles): the field
  // made for them, or to be made, stands.
  if (grid == sensed_) return;
  sensed_ = std::move(grid);
  sensed_field_stale_ = true;  // computed by the first Clearance() that needs it
}

void RollingWindow::RefreshSensedField() const {
  // Clearance() reads no farther than reach_m: a lookup's bound takes a cell's distance less
  // at most 1.5 cells (FieldLowerBound), so cells beyond reach + 2 cells need no distance.
  sensed_field_.Compute(
      sensed_, map::DistanceFieldOptions{false, config_.reach_m + 2.0 * sensed_.resolution_m()});
  sensed_lookup_ = LookupOf(sensed_, sensed_field_);
  sensed_field_stale_ = false;
}

void RollingWindow::Update(const ScanView& scan) {
  NAVBED_CHECK(scan.angles_rad && scan.ranges_m &&
               scan.angles_rad->size() == scan.ranges_m->size());
  MoveTileIfNeeded(scan);
  PlaceWindow(scan.pose);
  UpdateDirections(scan);
  sensed_fine_ = MarkReturns(scan);
  has_sensed_ = !sensed_fine_.empty();
  if (has_sensed_) BuildSensedField(sensed_fine_);
}

void RollingWindow::Remember(const std::vector<Cell>& known_cells) {
  if (known_cells.empty() || cells_ == 0) return;
  const std::size_t before = sensed_fine_.size();
  const int n = subdivision_;
  // In fine_->grid's indexing: the known cell (i, j) covers fine (n i, n j) + [0, n)^2 less the
  // tile's offset; only those inside the window count.
  const Vec2 o = (fine_->grid.origin_m() - known_.origin_m()) / fine_->grid.resolution_m();
  const Cell offset{static_cast<int>(std::lround(o.x())), static_cast<int>(std::lround(o.y()))};
  for (const Cell& c : known_cells) {
    for (int dj = 0; dj < n; ++dj) {
      for (int di = 0; di < n; ++di) {
        const Cell fine{n * c.i + di - offset.i, n * c.j + dj - offset.j};
        if (fine.i >= i0_ && fine.j >= j0_ && fine.i < i0_ + cells_ && fine.j < j0_ + cells_)
          sensed_fine_.push_back(fine);
      }
    }
  }
  if (sensed_fine_.size() == before) return;
  // Neither sorted nor unique: the field, its box and the drawing are the same for a cell
  // listed twice, and the next Update() starts the list again.
  has_sensed_ = true;
  BuildSensedField(sensed_fine_);
  grid_stale_ = true;
}

}  // namespace navbed::control
