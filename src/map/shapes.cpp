#include "map/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace navbed::map {
namespace {

/// The cells whose squares the world-frame bounding box [lo, hi] reaches, clipped to the grid,
/// each passed to `visit` with its square.
template <typename Visit>
void ForCellsUnder(const OccupancyGrid& grid, const Vec2& lo, const Vec2& hi, Visit visit) {
  const double res = grid.resolution_m();
  const Vec2 o = grid.origin_m();
  const int i0 = std::max(0, static_cast<int>(std::floor((lo.x() - o.x()) / res)));
  const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - o.y()) / res)));
  const int i1 = std::min(grid.width() - 1, static_cast<int>(std::floor((hi.x() - o.x()) / res)));
  const int j1 = std::min(grid.height() - 1, static_cast<int>(std::floor((hi.y() - o.y()) / res)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Vec2 cell_lo = o + res * Vec2(i, j);
      visit(Cell{i, j}, cell_lo, cell_lo + Vec2(res, res));
    }
  }
}

std::array<Vec2, 4> Corners(const OrientedBox& box) {
  const Vec2 u(std::cos(box.yaw_rad), std::sin(box.yaw_rad)), v(-u.y(), u.x());
  const Vec2 a = box.half_size_m.x() * u, b = box.half_size_m.y() * v;
  return {box.center_m - a - b, box.center_m + a - b, box.center_m + a + b, box.center_m - a + b};
}

/// Whether the projections of the square's and the box's corners on `axis` overlap by more
/// than the tolerance.
bool OverlapAlong(const Vec2& axis, const std::array<Vec2, 4>& square,
                  const std::array<Vec2, 4>& box) {
  double s_lo = INFINITY, s_hi = -INFINITY, b_lo = INFINITY, b_hi = -INFINITY;
  for (int k = 0; k < 4; ++k) {
    const double s = axis.dot(square[k]), b = axis.dot(box[k]);
    s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
    b_lo = std::min(b_lo, b), b_hi = std::max(b_hi, b);
  }
  return std::min(s_hi, b_hi) - std::max(s_lo, b_lo) > kRasterToleranceM;
}

template <typename Shape, typename Meets>
std::size_t RasterizeShape(OccupancyGrid& grid, const Shape& shape, const Vec2& lo, const Vec2& hi,
                           Meets meets) {
  std::size_t met = 0;
  ForCellsUnder(grid, lo, hi, [&](Cell c, const Vec2& cell_lo, const Vec2& cell_hi) {
    if (!meets(cell_lo, cell_hi, shape)) return;
    grid.SetBlocked(c, true);
    ++met;
  });
  return met;
}

}  // namespace

bool SquareMeetsDisc(const Vec2& lo, const Vec2& hi, const Disc& disc) {
  const Vec2 nearest = disc.center_m.cwiseMax(lo).cwiseMin(hi);
  return (nearest - disc.center_m).norm() < disc.radius_m - kRasterToleranceM;
}

bool SquareMeetsBox(const Vec2& lo, const Vec2& hi, const OrientedBox& box) {
  // Separating axes of two rectangles: the square's two and the box's two.
  const std::array<Vec2, 4> square{lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  const std::array<Vec2, 4> corners = Corners(box);
  const Vec2 u(std::cos(box.yaw_rad), std::sin(box.yaw_rad));
  for (const Vec2& axis : {Vec2(1, 0), Vec2(0, 1), u, Vec2(-u.y(), u.x())}) {
    if (!OverlapAlong(axis, square, corners)) return false;
  }
  return true;
}

std::size_t Rasterize(OccupancyGrid& grid, const Disc& disc) {
  const Vec2 r(disc.radius_m, disc.radius_m);
  return RasterizeShape(grid, disc, disc.center_m - r, disc.center_m + r, SquareMeetsDisc);
}

std::size_t Rasterize(OccupancyGrid& grid, const OrientedBox& box) {
  Vec2 lo = box.center_m, hi = box.center_m;
  for (const Vec2& c : Corners(box)) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  return RasterizeShape(grid, box, lo, hi, SquareMeetsBox);
}

}  // namespace navbed::map
