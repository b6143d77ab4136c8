#pragma once
/// OccupancyGrid: a binary grid of free and blocked square cells placed in the world frame.
///
/// Cell (i, j) is column i and row j counted from the bottom (DESIGN.md); its centre is at
/// origin + ((i + 0.5) * res, (j + 0.5) * res). Storage is row-major from the bottom row, one
/// byte per cell. File formats whose rows run from the top are flipped once, in their loader.
/// Unknown space (ROS trinary maps) is resolved to free or blocked when a map is loaded, so a
/// grid only ever answers "free" or "blocked". Copies share their cells until one of them is
/// edited (SetBlocked copies them first when they are shared): the planner, its rolling window,
/// the world and the caches' keys all hold the same map, and a 0.02 m map is 640 KB, whose
/// copy costs more in first writes to fresh pages than in the copying.

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"

namespace navbed::map {

/// Largest accepted side of a grid, in cells (4x the largest Moving AI benchmark map).
inline constexpr std::int64_t kMaxGridSide = 16384;
/// Largest accepted number of cells (8192 x 8192 = 64 Mi; the byte grid is then 64 MiB and
/// its distance field 512 MiB, within the 2 GB a 4096x4096 scenario may use).
inline constexpr std::int64_t kMaxGridCells = std::int64_t{8192} * 8192;

/// Throws InputError (at `where`, naming `field`) unless 1 <= width, height <= kMaxGridSide and
/// width * height <= kMaxGridCells. Loaders call it before allocating anything.
void CheckGridSizeOrThrow(std::int64_t width, std::int64_t height, const SourceLocation& where,
                          const std::string& field);

class OccupancyGrid {
 public:
  /// An empty 0x0 grid; useful only as a placeholder.
  OccupancyGrid() = default;
  OccupancyGrid(const OccupancyGrid&) = default;  // shares the cells
  OccupancyGrid& operator=(const OccupancyGrid&) = default;
  /// The source is left an empty 0x0 grid.
  OccupancyGrid(OccupancyGrid&& other) noexcept { *this = std::move(other); }
  OccupancyGrid& operator=(OccupancyGrid&& other) noexcept;
  /// A grid of free cells. Preconditions (checked): size within CheckGridSizeOrThrow's limits,
  /// resolution finite and > 0, origin finite.
  OccupancyGrid(int width, int height, double resolution_m, Vec2 origin_m = Vec2::Zero());

  int width() const { return width_; }
  int height() const { return height_; }
  /// Side of one square cell, m.
  double resolution_m() const { return resolution_m_; }
  /// World position of the lower-left corner of cell (0, 0), m.
  const Vec2& origin_m() const { return origin_m_; }
  std::size_t cell_count() const {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }

  bool InBounds(Cell c) const { return c.i >= 0 && c.j >= 0 && c.i < width_ && c.j < height_; }
  /// Row-major index from the bottom row. Precondition: InBounds(c) (not checked here).
  std::size_t Index(Cell c) const {
    return static_cast<std::size_t>(c.j) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.i);
  }
  Cell CellAt(std::size_t index) const {
    return Cell{static_cast<int>(index % static_cast<std::size_t>(width_)),
                static_cast<int>(index / static_cast<std::size_t>(width_))};
  }
  /// True when c is blocked, or outside the grid: the map's border is closed.
  bool IsBlocked(Cell c) const { return !InBounds(c) || data_[Index(c)] != 0; }
  bool IsFree(Cell c) const { return !IsBlocked(c); }
  /// Marks an in-bounds cell (checked) blocked or free.
  /// Inline: map edits (inflation stamps, sensed cells) are made cell by cell.
  void SetBlocked(Cell c, bool blocked) {
    NAVBED_CHECK(InBounds(c), c.i, c.j, width_, height_);
    if (cells_.use_count() > 1) {
      Unshare();
    } else {  // the last other owner's reads, if any, come before this write
      std::atomic_thread_fence(std::memory_order_acquire);
    }
    data_[Index(c)] = blocked ? 1 : 0;
  }

  /// Centre of cell c in the world frame, m. Defined for any c, in bounds or not.
  Vec2 CellCenter(Cell c) const {
    return origin_m_ + Vec2((c.i + 0.5) * resolution_m_, (c.j + 0.5) * resolution_m_);
  }
  /// The cell containing world point p (cells are half-open [lo, hi)), or nullopt outside.
  /// Inline: it is the innermost call of the DWA's clearance queries.
  std::optional<Cell> CellContaining(const Vec2& p_m) const {
    const double fi = std::floor((p_m.x() - origin_m_.x()) / resolution_m_);
    const double fj = std::floor((p_m.y() - origin_m_.y()) / resolution_m_);
    // Written so that NaN fails every comparison and lands outside.
    if (!(fi >= 0.0 && fj >= 0.0 && fi < width_ && fj < height_)) return std::nullopt;
    return Cell{static_cast<int>(fi), static_cast<int>(fj)};
  }

  std::size_t BlockedCount() const;
  /// One byte per cell, row-major from the bottom row: 0 free, 1 blocked.
  const std::vector<std::uint8_t>& cells() const;

  /// The same size, placement and cells (grids sharing their cells compare without a look).
  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.resolution_m_ == b.resolution_m_ &&
           a.origin_m_ == b.origin_m_ && (a.cells_ == b.cells_ || a.cells() == b.cells());
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 1.0;
  Vec2 origin_m_ = Vec2::Zero();
  /// Gives this grid its own copy of the cells (before an edit, when they are shared).
  void Unshare();
  /// The cells (null for an empty grid), shared by copies; data_ is cells_->data(). A grid
  /// edits them only as their one owner (use_count 1): another owner may be reading them in
  /// another thread, so shared cells are never written in place.
  std::shared_ptr<std::vector<std::uint8_t>> cells_;
  std::uint8_t* data_ = nullptr;
};

/// Whether `coarse` with each cell split into subdivision x subdivision cells is a grid:
/// subdivision >= 1 and the result within CheckGridSizeOrThrow's limits.
bool SubdivisionFits(const OccupancyGrid& coarse, int subdivision);
/// `coarse` with each cell split into subdivision x subdivision cells of its resolution /
/// subdivision (the same origin and extent; a fine cell is blocked when its coarse cell is).
/// Precondition (checked): SubdivisionFits(coarse, subdivision).
OccupancyGrid Subdivide(const OccupancyGrid& coarse, int subdivision);

}  // namespace navbed::map
