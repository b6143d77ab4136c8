#include "map/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/check.hpp"

namespace navbed::map {

void CheckGridSizeOrThrow(std::int64_t width, std::int64_t height, const SourceLocation& where,
                          const std::string& field) {
  const std::string value = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1) {
    throw InputError(Problem{where, field, value, "width and height must be at least 1"});
  }
  if (width > kMaxGridSide || height > kMaxGridSide) {
    throw InputError(Problem{where, field, value,
                             "width and height must be at most " + std::to_string(kMaxGridSide)});
  }
  if (width * height > kMaxGridCells) {
    throw InputError(Problem{where, field, value,
                             "must have at most " + std::to_string(kMaxGridCells) + " cells"});
  }
}

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, Vec2 origin_m)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_m_(origin_m) {
  NAVBED_CHECK(width >= 1 && height >= 1 && width <= kMaxGridSide && height <= kMaxGridSide &&
                   std::int64_t{width} * height <= kMaxGridCells,
               width, height);
  NAVBED_CHECK(std::isfinite(resolution_m) && resolution_m > 0.0, resolution_m);
  NAVBED_CHECK(origin_m.allFinite(), origin_m.x(), origin_m.y());
  cells_ = std::make_shared<std::vector<std::uint8_t>>(cell_count(), std::uint8_t{0});
  data_ = cells_->data();
}

OccupancyGrid& OccupancyGrid::operator=(OccupancyGrid&& other) noexcept {
  if (this == &other) return *this;
  width_ = std::exchange(other.width_, 0);
  height_ = std::exchange(other.height_, 0);
  resolution_m_ = std::exchange(other.resolution_m_, 1.0);
  origin_m_ = std::exchange(other.origin_m_, Vec2::Zero());
  cells_ = std::move(other.cells_);
  data_ = std::exchange(other.data_, nullptr);
  return *this;
}

const std::vector<std::uint8_t>& OccupancyGrid::cells() const {
  static const std::vector<std::uint8_t> kNone;
  return cells_ ? *cells_ : kNone;
}

void OccupancyGrid::Unshare() {
  cells_ = std::make_shared<std::vector<std::uint8_t>>(*cells_);
  data_ = cells_->data();
}

std::size_t OccupancyGrid::BlockedCount() const {
  const std::vector<std::uint8_t>& cells = this->cells();
  return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), std::uint8_t{1}));
}

bool SubdivisionFits(const OccupancyGrid& coarse, int subdivision) {
  const std::int64_t n = subdivision;
  return n >= 1 && coarse.width() * n <= kMaxGridSide && coarse.height() * n <= kMaxGridSide &&
         std::int64_t{coarse.width()} * coarse.height() * n * n <= kMaxGridCells;
}

OccupancyGrid Subdivide(const OccupancyGrid& coarse, int subdivision) {
  const int n = subdivision;
  NAVBED_CHECK(SubdivisionFits(coarse, n), coarse.width(), coarse.height(), n);
  if (n == 1) return coarse;
  OccupancyGrid fine(coarse.width() * n, coarse.height() * n, coarse.resolution_m() / n,
                     coarse.origin_m());
  for (int b = 0; b < coarse.height(); ++b) {
    for (int a = 0; a < coarse.width(); ++a) {
      if (!coarse.IsBlocked(Cell{a, b})) continue;
      for (int j = b * n; j < (b + 1) * n; ++j) {
        for (int i = a * n; i < (a + 1) * n; ++i) fine.SetBlocked(Cell{i, j}, true);
      }
    }
  }
  return fine;
}

}  // namespace navbed::map
