#include "planning/line_of_sight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/check.hpp"

namespace navbed::planning {

bool LineOfSight(const map::OccupancyGrid& grid, Cell a, Cell b) {
  if (grid.IsBlocked(a) || grid.IsBlocked(b)) return false;
  // Doubled coordinates: centres are odd, grid lines even, so every crossing is exact. From a
  // centre the next grid line along each axis is 1 away, then 2 more per cell stepped; the
  // crossing that comes first has the smaller parameter, next / |d| on its axis, compared
  // without dividing as next_x |dy| against next_y |dx| (kept as running products).
  // Every cell visited lies in the box of a and b, so the walk reads the cells unchecked.
  const std::uint8_t* cells = grid.cells().data();
  const std::ptrdiff_t width = grid.width();
  const int di = b.i - a.i, dj = b.j - a.j;
  const int step_i = (di > 0) - (di < 0), step_j = (dj > 0) - (dj < 0);
  const std::ptrdiff_t along_i = step_i, along_j = step_j * width;
  std::ptrdiff_t at = static_cast<std::ptrdiff_t>(grid.Index(a));
  const std::int64_t adx = 2 * std::int64_t{std::abs(di)}, ady = 2 * std::int64_t{std::abs(dj)};
  if (step_i == 0 || step_j == 0) {  // along a row or a column
    const std::ptrdiff_t step = step_i != 0 ? along_i : along_j;
    for (int n = std::abs(di) + std::abs(dj); n > 0; --n) {
      at += step;
      if (cells[at]) return false;
    }
    return true;
  }
  std::int64_t tx = ady, ty = adx;  // next_x * ady and next_y * adx, next_x = next_y = 1
  for (int left = std::abs(di) + std::abs(dj); left > 0;) {
    if (tx < ty) {
      at += along_i;
      tx += 2 * ady;
      --left;
    } else if (ty < tx) {
      at += along_j;
      ty += 2 * adx;
      --left;
    } else {
      // Through a grid vertex: the two cells beside it must not both be blocked.
      if (cells[at + along_i] && cells[at + along_j]) return false;
      at += along_i + along_j;
      tx += 2 * ady;
      ty += 2 * adx;
      left -= 2;
    }
    if (cells[at]) return false;
  }
  return true;
}

std::optional<ClearanceBound> ClearanceBound::FromHint(const map::OccupancyGrid& grid,
                                                       const ClearanceHint& hint) {
  if (!hint.source || !hint.field) return std::nullopt;
  const map::OccupancyGrid& source = *hint.source;
  const map::DistanceFieldOptions& options = hint.field->options();
  const bool fits = source.width() == grid.width() && source.height() == grid.height() &&
                    source.resolution_m() == grid.resolution_m() &&
                    source.origin_m() == grid.origin_m() && hint.field->width() == grid.width() &&
                    hint.field->height() == grid.height() && options.outside_is_blocked &&
                    std::isinf(options.cap_m) && hint.inflated_by_m >= 0.0;
  if (!fits) return std::nullopt;
  ClearanceBound bound(source, *hint.field);
  // (The millionth of a cell keeps the bound on the safe side of the sum's rounding.)
  constexpr double kHalfDiagonal = 0.70710678118654752440;
  if (hint.inflated_by_m > 0.0)
    bound.less_m_ = hint.inflated_by_m + (kHalfDiagonal + 1e-6) * grid.resolution_m();
  return bound;
}

bool LineOfSight(const map::OccupancyGrid& grid, const ClearanceBound& bound, Cell a, Cell b) {
  if (grid.IsBlocked(a) || grid.IsBlocked(b)) return false;
  // A point whose distance to every blocked cell is at least L sees the segment's points closer
  // than L with a distance above 0: clear. Each ball's centre lies inside the one before
  // (shrunk by 1e-9 against rounding), so the balls cover the segment without a gap.
  // A short walk costs less than the balls, and so does a start within two cells of an
  // obstacle (the bound at a's centre says so without a square root).
  constexpr int kShortCells = 8, kMaxBalls = 16;
  const double res = grid.resolution_m();
  double free_m = bound.AtCentre(grid.Index(a));
  if (std::max(std::abs(b.i - a.i), std::abs(b.j - a.j)) < kShortCells || free_m < 2.0 * res)
    return LineOfSight(grid, a, b);
  const Vec2 from = grid.CellCenter(a), to = grid.CellCenter(b);
  const double length = (to - from).norm();
  const Vec2 along = (to - from) / length;
  double t = 0.0;
  for (int k = 0; k < kMaxBalls && free_m >= res; ++k) {  // near an obstacle the cells decide
    if (t + free_m > length * (1.0 + 1e-9)) return true;
    t += free_m * (1.0 - 1e-9);
    free_m = bound.At(from + t * along);
  }
  return LineOfSight(grid, a, b);
}

namespace {

// Whether segment a-b meets the closed box [lo, hi] (Liang-Barsky clipping).
bool SegmentMeetsBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis], tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double SegmentBoxDistance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  if (SegmentMeetsBox(a, b, lo, hi)) return 0.0;
  auto point_box = [&](const Vec2& p) {
    const double ex = std::max({lo.x() - p.x(), p.x() - hi.x(), 0.0});
    const double ey = std::max({lo.y() - p.y(), p.y() - hi.y(), 0.0});
    return std::hypot(ex, ey);
  };
  double best = std::min(point_box(a), point_box(b));
  const Vec2 corners[4] = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  for (const Vec2& corner : corners) best = std::min(best, PointSegmentDistance(corner, a, b));
  return best;
}

double SegmentClearance(const map::OccupancyGrid& grid, const Vec2& p_m, const Vec2& q_m,
                        double cap_m) {
  NAVBED_CHECK(p_m.allFinite() && q_m.allFinite() && cap_m >= 0.0, cap_m);
  const double res = grid.resolution_m();
  const Vec2 p = (p_m - grid.origin_m()) / res, q = (q_m - grid.origin_m()) / res;  // cells
  const double reach = cap_m / res + 1.0;
  const int j_lo = static_cast<int>(std::floor(std::min(p.y(), q.y()) - reach));
  const int j_hi = static_cast<int>(std::floor(std::max(p.y(), q.y()) + reach));
  double best = cap_m / res;
  // A cell is no nearer the segment than the gap between it and the segment's bounding box on
  // either axis, nor than its distance from the segment's line (its corners' signed distances
  // have one sign). A cell whose bound exceeds the best so far by far more than any rounding
  // (a millionth of a cell) cannot lower it: it takes no exact distance (the same minimum).
  const Vec2 box_lo = p.cwiseMin(q), box_hi = p.cwiseMax(q);
  const double length = (q - p).norm();
  const Vec2 normal =
      length > 0.0 ? Vec2(Vec2(p.y() - q.y(), q.x() - p.x()) / length) : Vec2(Vec2::Zero());
  const double line_at_origin = -normal.dot(p);
  const double corner_lo = std::min(0.0, normal.x()) + std::min(0.0, normal.y());
  const double corner_hi = std::max(0.0, normal.x()) + std::max(0.0, normal.y());
  const auto lower_bound = [&](int i, int j) {
    const double gap_x = std::max({box_lo.x() - (i + 1), i - box_hi.x(), 0.0});
    const double gap_y = std::max({box_lo.y() - (j + 1), j - box_hi.y(), 0.0});
    const double s = normal.x() * i + normal.y() * j + line_at_origin;  // the corner (i, j)
    return std::max({gap_x, gap_y, s + corner_lo, -(s + corner_hi)});
  };
  for (int j = j_lo; j <= j_hi; ++j) {
    // The part of the segment within `reach` of this row's band, as an x interval.
    double x_lo = std::min(p.x(), q.x()), x_hi = std::max(p.x(), q.x());
    if (q.y() != p.y()) {
      const double t_a = (j - reach - p.y()) / (q.y() - p.y());
      const double t_b = (j + 1 + reach - p.y()) / (q.y() - p.y());
      const double t0 = std::clamp(std::min(t_a, t_b), 0.0, 1.0);
      const double t1 = std::clamp(std::max(t_a, t_b), 0.0, 1.0);
      const double xa = p.x() + t0 * (q.x() - p.x()), xb = p.x() + t1 * (q.x() - p.x());
      x_lo = std::min(xa, xb);
      x_hi = std::max(xa, xb);
    }
    const int i_lo = static_cast<int>(std::floor(x_lo - reach));
    const int i_hi = static_cast<int>(std::floor(x_hi + reach));
    for (int i = i_lo; i <= i_hi; ++i) {
      if (!grid.IsBlocked(Cell{i, j}) || lower_bound(i, j) > best + 1e-6) continue;
      best = std::min(best, SegmentBoxDistance(p, q, Vec2(i, j), Vec2(i + 1, j + 1)));
      if (best == 0.0) return 0.0;
    }
  }
  return std::min(cap_m, best * res);
}

}  // namespace navbed::planning
