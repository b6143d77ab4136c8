#include "planning/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/angles.hpp"
#include "core/check.hpp"
#include "map/distance_field.hpp"
#include "planning/line_of_sight.hpp"
#include "planning/planners.hpp"

namespace navbed::planning {

double PathPiece::length_m() const {
  return kind == Kind::kLine ? (end_m - start_m).norm() : radius_m * std::abs(sweep_rad);
}

Vec2 PathPiece::PointAt(double s_m) const {
  const double length = length_m();
  if (kind == Kind::kLine || length <= 0.0) {
    const double t = length > 0.0 ? std::clamp(s_m / length, 0.0, 1.0) : 0.0;
    return start_m + t * (end_m - start_m);
  }
  const double start_angle = std::atan2(start_m.y() - centre_m.y(), start_m.x() - centre_m.x());
  const double angle = start_angle + sweep_rad * std::clamp(s_m / length, 0.0, 1.0);
  return centre_m + radius_m * Vec2(std::cos(angle), std::sin(angle));
}

double SmoothPath::length_m() const {
  double total = 0.0;
  for (const PathPiece& piece : pieces) total += piece.length_m();
  return total;
}

std::vector<Vec2> SmoothPath::Sample(double spacing_m) const {
  NAVBED_CHECK(spacing_m > 0.0, spacing_m);
  std::vector<Vec2> points;
  if (pieces.empty()) return points;
  points.push_back(pieces.front().start_m);
  double carried = 0.0;  // arc length since the last sample
  for (const PathPiece& piece : pieces) {
    const double length = piece.length_m();
    double s = spacing_m - carried;
    for (; s < length; s += spacing_m) points.push_back(piece.PointAt(s));
    carried = length - (s - spacing_m);
  }
  if ((points.back() - pieces.back().end_m).norm() > 1e-12) points.push_back(pieces.back().end_m);
  return points;
}

std::vector<KeyPoint> KeyPoints(const SmoothPath& path, double min_turn_rad) {
  std::vector<KeyPoint> keys;
  double s = 0.0;
  for (std::size_t k = 0; k < path.pieces.size(); ++k) {
    const PathPiece& piece = path.pieces[k];
    const double length = piece.length_m();
    if (piece.kind == PathPiece::Kind::kArc) {
      if (std::abs(piece.sweep_rad) >= min_turn_rad) keys.push_back({piece.PointAt(0.5 * length), s + 0.5 * length});
    } else if (k > 0 && path.pieces[k - 1].kind == PathPiece::Kind::kLine) {
      const PathPiece& before = path.pieces[k - 1];
      const Vec2 a = before.end_m - before.start_m, b = piece.end_m - piece.start_m;
      const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
      if (a.norm() > 0.0 && b.norm() > 0.0 && turn >= min_turn_rad) keys.push_back({piece.start_m, s});
    }
    s += length;
  }
  if (!path.pieces.empty()) keys.push_back({path.pieces.back().end_m, s});
  return keys;
}

std::vector<Cell> DropCollinear(const std::vector<Cell>& cells) {
  if (cells.size() <= 2) return cells;
  std::vector<Cell> kept{cells.front()};
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    const long ax = cells[k].i - cells[k - 1].i, ay = cells[k].j - cells[k - 1].j;
    const long bx = cells[k + 1].i - cells[k].i, by = cells[k + 1].j - cells[k].j;
    const bool same_direction = ax * by - ay * bx == 0 && ax * bx + ay * by > 0;
    if (!same_direction) kept.push_back(cells[k]);
  }
  kept.push_back(cells.back());
  return kept;
}

std::vector<Vec2> Shortcut(const map::OccupancyGrid& grid, const std::vector<Vec2>& points_m,
                           double safety_distance_m) {
  if (points_m.size() <= 2) return points_m;
  // Clearance 0 means the segment touches or enters a blocked cell: never a shortcut, even
  // with a safety distance of 0.
  auto safe = [&](const Vec2& a, const Vec2& b) {
    const double clearance = SegmentClearance(grid, a, b, std::max(safety_distance_m, 1e-9));
    return clearance > 0.0 && clearance >= safety_distance_m;
  };
  std::vector<Vec2> kept{points_m.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < points_m.size()) {
    std::size_t next = anchor + 1;  // the input's own segment when no shortcut is safe
    for (std::size_t far = points_m.size() - 1; far > anchor + 1; --far) {
      if (safe(points_m[anchor], points_m[far])) {
        next = far;
        break;
      }
    }
    kept.push_back(points_m[next]);
    anchor = next;
  }
  return kept;
}

namespace {

// The arc at corner b of polyline a-b-c with tangent length t along each segment.
PathPiece CornerArc(const Vec2& a, const Vec2& b, const Vec2& c, double radius) {
  const Vec2 u = (b - a).normalized(), v = (c - b).normalized();
  const double turn = AngleDifference(std::atan2(v.y(), v.x()), std::atan2(u.y(), u.x()));
  const double tangent = radius * std::tan(std::abs(turn) / 2.0);
  PathPiece arc;
  arc.kind = PathPiece::Kind::kArc;
  arc.start_m = b - tangent * u;
  arc.end_m = b + tangent * v;
  const Vec2 left(-u.y(), u.x());  // the centre is on the inside of the turn
  arc.centre_m = arc.start_m + (turn > 0 ? 1.0 : -1.0) * radius * left;
  arc.radius_m = radius;
  arc.sweep_rad = turn;
  return arc;
}

bool ArcIsSafe(const map::OccupancyGrid& grid, const PathPiece& arc, const SmoothingConfig& config) {
  // Between samples the arc can come at most half a spacing closer than the nearer sample.
  const double spacing = config.arc_check_spacing_m;
  const double needed = config.safety_distance_m + 0.5 * spacing;
  const int samples = std::max(2, static_cast<int>(std::ceil(arc.length_m() / spacing)) + 1);
  for (int k = 0; k < samples; ++k) {
    const Vec2 p = arc.PointAt(arc.length_m() * k / (samples - 1));
    if (map::PointClearance(grid, p, needed) < needed) return false;
  }
  return true;
}

}  // namespace

SmoothPath FitArcs(const map::OccupancyGrid& grid, const std::vector<Vec2>& points_m,
                   const SmoothingConfig& config) {
  SmoothPath path;
  const std::size_t n = points_m.size();
  if (n < 2) return path;
  // Each inner segment lends half its length to each of its two corners; the first and last
  // lend all of theirs to their one corner.
  auto available = [&](std::size_t segment) {
    const double length = (points_m[segment + 1] - points_m[segment]).norm();
    return (segment == 0 || segment + 2 == n) ? length : 0.5 * length;
  };
  Vec2 cursor = points_m.front();
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Vec2 &a = points_m[k - 1], &b = points_m[k], &c = points_m[k + 1];
    const Vec2 u = (b - a).normalized(), v = (c - b).normalized();
    const double turn = std::abs(AngleDifference(std::atan2(v.y(), v.x()), std::atan2(u.y(), u.x())));
    std::optional<PathPiece> chosen;
    if (turn > 1e-9 && turn < kPi - 1e-9 && config.max_arc_radius_m > 0.0) {
      const double tangent_room = std::min(available(k - 1), available(k));
      double radius = std::min(config.max_arc_radius_m, tangent_room / std::tan(turn / 2.0));
      // Largest safe radius: shrink geometrically, then keep the first that is safe.
      for (int attempt = 0; attempt < 24 && radius > 1e-3; ++attempt, radius *= 0.8) {
        const PathPiece arc = CornerArc(a, b, c, radius);
        if (ArcIsSafe(grid, arc, config)) {
          chosen = arc;
          break;
        }
      }
    }
    if (chosen) {
      path.pieces.push_back({PathPiece::Kind::kLine, cursor, chosen->start_m});
      path.pieces.push_back(*chosen);
      cursor = chosen->end_m;
    } else {
      path.pieces.push_back({PathPiece::Kind::kLine, cursor, b});
      cursor = b;
    }
  }
  path.pieces.push_back({PathPiece::Kind::kLine, cursor, points_m.back()});
  return path;
}

std::vector<Cell> RegridUnsafeSegments(const map::OccupancyGrid& grid,
                                       const std::vector<Cell>& cells, double safety_distance_m) {
  std::vector<Cell> out;
  std::unique_ptr<GlobalPlanner> astar;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k == 0) {
      out.push_back(cells[0]);
      continue;
    }
    const Cell a = cells[k - 1], b = cells[k];
    // A legal grid move (orthogonal, or diagonal past two free cells) keeps half a cell; a
    // Theta* step to a diagonal neighbour may touch a blocked cell's corner instead.
    const int di = b.i - a.i, dj = b.j - a.j;
    const bool grid_move = std::abs(di) + std::abs(dj) == 1 ||
                           (std::abs(di) == 1 && std::abs(dj) == 1 && grid.IsFree(Cell{a.i + di, a.j}) &&
                            grid.IsFree(Cell{a.i, a.j + dj}));
    if (grid_move || SegmentClearance(grid, grid.CellCenter(a), grid.CellCenter(b),
                                       safety_distance_m) >= safety_distance_m) {
      out.push_back(b);
      continue;
    }
    if (!astar) astar = MakeGridPlanner("astar");
    const PlanResult moves = astar->Plan(grid, PlanRequest{a, b, {}});
    if (moves.status != PlanStatus::kSuccess) {  // cannot happen for a clear segment; keep it
      out.push_back(b);
      continue;
    }
    out.insert(out.end(), moves.cells.begin() + 1, moves.cells.end());
  }
  return out;
}

SmoothPath SmoothCells(const map::OccupancyGrid& grid, const std::vector<Cell>& cells,
                       const SmoothingConfig& config) {
  std::vector<Vec2> points;
  const std::vector<Cell> moves = RegridUnsafeSegments(grid, cells, config.safety_distance_m);
  for (const Cell& cell : DropCollinear(moves)) points.push_back(grid.CellCenter(cell));
  return FitArcs(grid, Shortcut(grid, points, config.safety_distance_m), config);
}

}  // namespace navbed::planning
