#pragma once
/// The rolling window (the paper's section 4.2): a local occupancy grid centred on the robot,
/// rebuilt at each scan from the known map (its blocked cells) fused with the latest scan's
/// hits, with its own distance field for the DWA's clearance. Cells hit by the lidar but free
/// on the known map are the unknown obstacles; the fusion planner adds them to its planning
/// map and replans. Beams that pass through a cell clear it of earlier hits only by the
/// rebuild (each update starts from the known map). Pure; SI units; deterministic.

#include <vector>

#include "core/geometry.hpp"
#include "map/distance_field.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::control {

struct RollingWindowConfig {
  double size_m = 6.0;         ///< side of the square window, > 0
  double resolution_m = 0.05;  ///< its cell size, > 0
};

/// A scan as the window needs it: the sensor pose, beam angles relative to its heading, ranges
/// (max_range_m where nothing was hit).
struct ScanView {
  Pose2 pose;
  const std::vector<double>* angles_rad = nullptr;
  const std::vector<double>* ranges_m = nullptr;
  double max_range_m = 0.0;
};

class RollingWindow {
 public:
  explicit RollingWindow(RollingWindowConfig config = {});

  /// Rebuilds the window around scan.pose from `known` and the scan's hits.
  void Update(const ScanView& scan, const map::OccupancyGrid& known);

  /// The window's grid (world frame, origin at its lower-left corner).
  const map::OccupancyGrid& grid() const { return grid_; }
  /// Distance from p to the nearest obstacle the window holds, m: exact at cell centres, a
  /// lower bound elsewhere (the offset from the centre is subtracted); outside the window,
  /// +inf (nothing is known there). Obstacles beyond the window's edge are not seen.
  double Clearance(const Vec2& p_m) const;
  /// Cells of the known map (its own indexing) hit by the scan while free on the known map:
  /// the unknown obstacles, sorted and without duplicates.
  const std::vector<Cell>& unknown_cells() const { return unknown_cells_; }

 private:
  RollingWindowConfig config_;
  map::OccupancyGrid grid_;
  map::DistanceField field_;
  std::vector<Cell> unknown_cells_;
};

}  // namespace navbed::control
