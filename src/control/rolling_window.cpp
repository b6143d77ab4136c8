#include "control/rolling_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.hpp"

namespace navbed::control {

RollingWindow::RollingWindow(RollingWindowConfig config) : config_(config) {
  NAVBED_CHECK(config.size_m > 0.0 && config.resolution_m > 0.0, config.size_m,
               config.resolution_m);
}

void RollingWindow::Update(const ScanView& scan, const map::OccupancyGrid& known) {
  NAVBED_CHECK(scan.angles_rad && scan.ranges_m && scan.angles_rad->size() == scan.ranges_m->size());
  const double res = config_.resolution_m;
  const int cells = std::max(1, static_cast<int>(std::ceil(config_.size_m / res)));
  // Snap the window to its own lattice so that it does not shimmer as the robot moves.
  const Vec2 corner(std::floor((scan.pose.p_m.x() - 0.5 * cells * res) / res) * res,
                    std::floor((scan.pose.p_m.y() - 0.5 * cells * res) / res) * res);
  grid_ = map::OccupancyGrid(cells, cells, res, corner);
  // The known map, sampled at the window's cell centres (outside the map counts as blocked).
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const auto at = known.CellContaining(grid_.CellCenter(Cell{i, j}));
      if (!at || known.IsBlocked(*at)) grid_.SetBlocked(Cell{i, j}, true);
    }
  }
  // Hits: a point just beyond each return, inside the obstacle that reflected it.
  unknown_cells_.clear();
  for (std::size_t b = 0; b < scan.ranges_m->size(); ++b) {
    const double range = (*scan.ranges_m)[b];
    if (!(range < scan.max_range_m)) continue;
    const double angle = scan.pose.yaw_rad + (*scan.angles_rad)[b];
    const Vec2 hit = scan.pose.p_m + (range + 0.25 * std::min(res, known.resolution_m())) *
                                         Vec2(std::cos(angle), std::sin(angle));
    if (const auto cell = grid_.CellContaining(hit)) grid_.SetBlocked(*cell, true);
    if (const auto known_cell = known.CellContaining(hit)) {
      if (known.IsFree(*known_cell)) unknown_cells_.push_back(*known_cell);
    }
  }
  std::sort(unknown_cells_.begin(), unknown_cells_.end());
  unknown_cells_.erase(std::unique(unknown_cells_.begin(), unknown_cells_.end()), unknown_cells_.end());
  field_ = map::DistanceField(grid_, map::DistanceFieldOptions{false});
}

double RollingWindow::Clearance(const Vec2& p_m) const {
  const auto cell = grid_.CellContaining(p_m);
  if (!cell) return std::numeric_limits<double>::infinity();
  return std::max(0.0, field_.Distance(*cell) - (p_m - grid_.CellCenter(*cell)).norm());
}

}  // namespace navbed::control
