#include "planning/path_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "map/distance_field.hpp"

namespace navbed::planning {
namespace {

// Heading at the end (or start) of a piece.
double Heading(const PathPiece& piece, bool at_end) {
  if (piece.kind == PathPiece::Kind::kLine) {
    const Vec2 d = piece.end_m - piece.start_m;
    return std::atan2(d.y(), d.x());
  }
  const Vec2 radial = (at_end ? piece.end_m : piece.start_m) - piece.centre_m;
  return std::atan2(radial.y(), radial.x()) + (piece.sweep_rad > 0 ? 0.5 : -0.5) * kPi;
}

}  // namespace

SmoothPath PolylinePath(const std::vector<Vec2>& points_m) {
  SmoothPath path;
  for (std::size_t k = 1; k < points_m.size(); ++k) {
    path.pieces.push_back({PathPiece::Kind::kLine, points_m[k - 1], points_m[k]});
  }
  return path;
}

SmoothPath CellPath(const map::OccupancyGrid& grid, const std::vector<Cell>& cells) {
  std::vector<Vec2> points;
  for (const Cell& cell : cells) points.push_back(grid.CellCenter(cell));
  return PolylinePath(points);
}

PathMetrics MeasurePath(const map::OccupancyGrid& grid, const SmoothPath& path,
                        double spacing_m, double clearance_cap_m) {
  PathMetrics metrics;
  metrics.length_m = path.length_m();
  const PathPiece* previous = nullptr;
  for (const PathPiece& piece : path.pieces) {
    if (piece.length_m() <= 1e-12) continue;
    if (piece.kind == PathPiece::Kind::kArc) {
      ++metrics.bends;
      metrics.total_turning_rad += std::abs(piece.sweep_rad);
      metrics.max_arc_curvature_per_m = std::max(metrics.max_arc_curvature_per_m, 1.0 / piece.radius_m);
    }
    if (previous != nullptr) {
      const double turn = std::abs(AngleDifference(Heading(piece, false), Heading(*previous, true)));
      if (turn > 1e-6) {
        ++metrics.bends;
        ++metrics.sharp_corners;
        metrics.total_turning_rad += turn;
      }
    }
    previous = &piece;
  }
  const std::vector<Vec2> samples = path.Sample(spacing_m);
  if (samples.empty()) return metrics;
  double sum = 0.0;
  metrics.min_clearance_m = clearance_cap_m;
  for (const Vec2& p : samples) {
    const double clearance = map::PointClearance(grid, p, clearance_cap_m);
    metrics.min_clearance_m = std::min(metrics.min_clearance_m, clearance);
    sum += clearance;
  }
  metrics.mean_clearance_m = sum / static_cast<double>(samples.size());
  return metrics;
}

}  // namespace navbed::planning
