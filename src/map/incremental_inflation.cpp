#include "map/incremental_inflation.hpp"

#include <algorithm>
#include <cmath>

#include "core/check.hpp"
#include "map/distance_field.hpp"

namespace navbed::map {
namespace {

/// The squared distance from a cell's centre to the square of a cell `d` cells along one axis,
/// in half cells squared, as map::DistanceField's line transform finds it.
double HalfCellsSquared(int d) {
  const double h = d == 0 ? 0.0 : 2.0 * std::abs(d) - 1.0;
  return h * h;
}

/// The offsets (di, dj) of the cells whose centres lie closer than `radius_m` to the square of
/// the cell at (0, 0), with DistanceField's arithmetic, on cells of `resolution_m`.
std::vector<Cell> DiscOffsets(double radius_m, double resolution_m) {
  const double scale = 0.5 * resolution_m;
  const int reach = static_cast<int>(std::ceil(radius_m / resolution_m)) + 1;
  std::vector<Cell> offsets;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      if (scale * std::sqrt(HalfCellsSquared(di) + HalfCellsSquared(dj)) < radius_m)
        offsets.push_back(Cell{di, dj});
    }
  }
  return offsets;
}

}  // namespace

IncrementalInflation::IncrementalInflation(OccupancyGrid base, std::vector<double> radii_m)
    : base_(std::move(base)), radii_m_(std::move(radii_m)) {}

OccupancyGrid IncrementalInflation::Inflated(const std::vector<Cell>& added, double radius_m) {
  const auto k = std::find(radii_m_.begin(), radii_m_.end(), radius_m) - radii_m_.begin();
  NAVBED_CHECK(k < static_cast<std::ptrdiff_t>(radii_m_.size()), radius_m, radii_m_.size());
  if (inflated_.empty()) {
    const std::shared_ptr<const DistanceField> field = SharedDistanceField(base_);
    for (const double r : radii_m_) {
      inflated_.push_back(Inflate(base_, *field, r));
      discs_.push_back(DiscOffsets(r, base_.resolution_m()));
    }
  }
  OccupancyGrid grid = inflated_[static_cast<std::size_t>(k)];
  for (const Cell& s : added) {
    if (!grid.InBounds(s)) continue;
    grid.SetBlocked(s, true);
    for (const Cell& d : discs_[static_cast<std::size_t>(k)]) {
      const Cell c{s.i + d.i, s.j + d.j};
      if (grid.InBounds(c)) grid.SetBlocked(c, true);
    }
  }
  return grid;
}

}  // namespace navbed::map
