#include "map/distance_field.hpp"

#if __has_include(<sys/mman.h>)
#include <sys/mman.h>  // madvise (ResizeFresh)
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/check.hpp"
#include "core/shared_cache.hpp"

namespace navbed::map {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Resizes `v` to n values, asking the kernel to map a fresh large buffer's pages in one go
/// (MADV_POPULATE_WRITE, Linux 5.14) rather than one fault each as they are first written: on
/// a KVM guest where a fault costs about 5 us, a 5 MB field's pages took 10.5 ms one by one and
/// 6.0 ms so. The same values either way; where the call is missing or fails, the faults.
void ResizeFresh(std::vector<double>& v, std::size_t n) {
#ifdef MADV_POPULATE_WRITE
  constexpr std::size_t kPage = 4096, kWorthIt = std::size_t{1} << 20;
  if (n > v.capacity() && n * sizeof(double) >= kWorthIt) {
    std::vector<double>().swap(v);
    v.reserve(n);
    const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kPage - 1) & ~(kPage - 1);
    const auto end = reinterpret_cast<std::uintptr_t>(v.data() + n) & ~(kPage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
  }
#endif
  v.resize(n);
}

// One 1-D pass. Input f[q], q in [0, n): the squared distance (in half cells, squared) already
// known for cell q along the other axis, +inf for none. Output out[p] = min_q f[q] + phi(p - q),
// in the same units, where phi is the squared distance from p's centre to q's closed interval.
// In half-cell units cell q spans [2q, 2q + 2] with centre 2q + 1, so the minimum is attained
// at one of the lattice sites k = 0 .. 2n (edges even, centres odd) and the problem is the
// classic lower envelope of parabolas (x - k)^2 + g[k] evaluated at x = 2p + 1.
// Every finite input is an integer (the first pass's, or a sum of integer squares), so the
// envelope is found in exact integer arithmetic: the breakpoint of two parabolas is a fraction
// kept as numerator and denominator, and compared by cross-multiplying (no division; values
// stay below 2^32 and their products below 2^48 on grids up to kMaxGridSide = 2^14 a side).
class LineTransform {
 public:
  explicit LineTransform(int max_n)
      : roots_(2 * max_n + 1),
        root_values_(2 * max_n + 1),
        numerators_(2 * max_n + 1),
        denominators_(2 * max_n + 1) {
    NAVBED_CHECK(max_n <= kMaxGridSide, max_n);  // the integers' bound above
  }

  /// Sites above `cap` (same units) are left out: every output they could give is above it.
  void Run(const double* f, std::ptrdiff_t stride, int n, bool closed_ends, double cap, double* out,
           std::ptrdiff_t out_stride) {
    // Only the grid's ends and the edges between cells of different values are sites: inside a
    // run of equal values the cell's own centre gives its value (f[p], taken below), and a
    // site inside another run is no lower than that run's edge on p's side, which is nearer.
    // (Maps subdivided into finer cells have runs as long as the subdivision.)
    int count = 0;  // parabolas in the envelope; breakpoint 0 is -infinity
    const auto add = [&](int k, double value) {
      if (value == kInf || value > cap) return;
      // Parabola k's height at 0 (g[k] + k^2): the breakpoint of r and k (r < k) is
      // (lift(k) - lift(r)) / (2 (k - r)).
      const std::int64_t lift = Lift(k, value);
      std::int64_t num = 0, den = 1;
      while (count > 0) {
        const int r = roots_[count - 1];
        num = lift - Lift(r, root_values_[count - 1]);
        den = 2 * std::int64_t{k - r};
        // Keep r when the new breakpoint lies beyond r's own (r's first is -infinity).
        if (count == 1 || num * denominators_[count - 1] > numerators_[count - 1] * den) break;
        --count;
      }
      roots_[count] = k;
      root_values_[count] = value;
      numerators_[count] = num;
      denominators_[count] = den;
      ++count;
    };
    // In half cells cell q spans [2q, 2q + 2]; an edge has the smaller of its two cells'
    // values, and with closed ends the outside cells at -1 and n touch the grid's ends.
    add(0, closed_ends ? 0.0 : f[0]);
    for (int q = 1; q < n; ++q) {
      const double left = f[(q - 1) * stride], right = f[q * stride];
      if (left != right) add(2 * q, std::min(left, right));
    }
    add(2 * n, closed_ends ? 0.0 : f[(n - 1) * stride]);
    // Each cell takes the lower of its own centre's value (f[p]) and the envelope's at its
    // centre x = 2p + 1: the parabola whose segment holds x. The segments in turn, each over
    // its cells in one loop that the compiler vectorises (every term an integer below 2^53, so
    // the same values as taken cell by cell).
    int p = 0;
    for (int segment = 0; segment < count && p < n; ++segment) {
      const int end = segment + 1 < count
                          ? FirstCellBeyond(numerators_[segment + 1], denominators_[segment + 1], n)
                          : n;
      const double root = roots_[segment], height = root_values_[segment];
      for (; p < end; ++p) {
        const double dx = static_cast<double>(2 * p + 1) - root;
        out[p * out_stride] = std::min(f[p * stride], dx * dx + height);
      }
    }
    for (; p < n; ++p) out[p * out_stride] = f[p * stride];  // no envelope
  }

 private:
  /// The first cell p in [0, n] whose centre x = 2p + 1 lies beyond the breakpoint num / den
  /// (den > 0), n if none: x > num / den, that is x at least floor(num / den) + 1.
  static int FirstCellBeyond(std::int64_t num, std::int64_t den, int n) {
    const std::int64_t floor = num >= 0 ? num / den : -((-num + den - 1) / den);
    const std::int64_t p = floor >= 0 ? (floor + 1) / 2 : -(-floor / 2);  // ceil(floor / 2)
    return static_cast<int>(std::clamp<std::int64_t>(p, 0, n));
  }
  static std::int64_t Lift(int k, double value) {
    return static_cast<std::int64_t>(value) + std::int64_t{k} * k;
  }
  // The envelope's parabolas in order: site and value, and the breakpoint where each begins
  // (numerator / denominator, den > 0; the first's is -infinity).
  std::vector<int> roots_;
  std::vector<double> root_values_;
  std::vector<std::int64_t> numerators_, denominators_;
};

// The first pass, along the columns, of a grid's blocked cells: there the input is 0 or
// infinity, so LineTransform's envelope is the nearest blocked cell g cells up or down the
// column (the outside at -1 and at the height when closed), whose closed interval is 2g - 1
// half cells from the centre: (2g - 1)^2, 0 on a blocked cell. Two sweeps along the rows (a
// count per column), the same integers as the envelope: the upward one writes its counts, the
// downward one takes the nearer of the two in place.
// The counts are integers, kept without a branch so that the sweeps vectorise: a blocked cell's
// mask (its byte less one) clears the count, and an open end starts from kFar, which no count
// reaches from below (a side is at most kMaxGridSide cells) and which reads as +inf at the end
// (2 kFar + 2 kMaxGridSide stays within an int32).
// `cells_of(j)`: row j's `width` cells (1 blocked); `out`: width x height values.
template <typename RowCells>
void ColumnPass(int width, int height, RowCells cells_of, bool closed_ends, double* out) {
  constexpr std::int32_t kFar = std::int32_t{1} << 29;
  static_assert(kMaxGridSide < kFar);
  const std::int32_t outside = closed_ends ? 0 : kFar;
  std::vector<std::int32_t> gap(static_cast<std::size_t>(width), outside);
  std::int32_t* gaps = gap.data();
  for (int j = 0; j < height; ++j) {
    const std::uint8_t* blocked = cells_of(j);
    double* row = out + static_cast<std::size_t>(j) * width;
    for (int i = 0; i < width; ++i) {
      gaps[i] = (gaps[i] + 1) & (std::int32_t{blocked[i]} - 1);
      row[i] = static_cast<double>(gaps[i]);
    }
  }
  std::fill(gap.begin(), gap.end(), outside);
  const double far_squared = (2.0 * kFar - 1.0) * (2.0 * kFar - 1.0);
  for (int j = height - 1; j >= 0; --j) {
    const std::uint8_t* blocked = cells_of(j);
    double* row = out + static_cast<std::size_t>(j) * width;
    for (int i = 0; i < width; ++i) {
      gaps[i] = (gaps[i] + 1) & (std::int32_t{blocked[i]} - 1);
      // In integers: the compiler vectorises this, not the floating-point selects.
      const std::int32_t g = std::min(static_cast<std::int32_t>(row[i]), gaps[i]);
      const double edge = static_cast<double>(std::max(2 * g - 1, 0));  // 0 on a blocked cell
      row[i] = edge * edge;
    }
    if (closed_ends) continue;  // (then every count is a real one)
    // (A select stored whatever it picks vectorises; a store under an if would not.)
    for (int i = 0; i < width; ++i) row[i] = row[i] >= far_squared ? kInf : row[i];
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options) {
  Compute(grid, options);
}

void DistanceField::Compute(const OccupancyGrid& grid, DistanceFieldOptions options) {
  NAVBED_CHECK(options.cap_m >= 0.0, options.cap_m);
  width_ = grid.width();
  height_ = grid.height();
  options_ = options;
  ResizeFresh(distances_m_, grid.cell_count());
  const std::uint8_t* cells = grid.cells().data();
  ColumnPass(
      width_, height_, [&](int j) { return cells + static_cast<std::size_t>(j) * width_; },
      options.outside_is_blocked, distances_m_.data());
  RowPass(grid.resolution_m(), [](int, double*) {});
}

void DistanceField::ComputeSubdivided(const OccupancyGrid& coarse, int subdivision,
                                      DistanceFieldOptions options) {
  NAVBED_CHECK(options.cap_m >= 0.0 && SubdivisionFits(coarse, subdivision), options.cap_m,
               coarse.width(), coarse.height(), subdivision);
  const int n = subdivision, coarse_width = coarse.width();
  width_ = coarse_width * n;
  height_ = coarse.height() * n;
  options_ = options;
  ResizeFresh(distances_m_, static_cast<std::size_t>(width_) * height_);
  // The n fine columns of a coarse column are alike, and so is their first pass: it is made
  // once per coarse column (over the fine rows) and spread over the n columns row by row.
  const std::uint8_t* cells = coarse.cells().data();
  std::vector<double> columns(static_cast<std::size_t>(coarse_width) * height_);
  ColumnPass(
      coarse_width, height_,
      [&](int j) { return cells + static_cast<std::size_t>(j / n) * coarse_width; },
      options.outside_is_blocked, columns.data());
  RowPass(coarse.resolution_m() / n, [&](int j, double* row) {
    const double* of = columns.data() + static_cast<std::size_t>(j) * coarse_width;
    for (int a = 0; a < coarse_width; ++a) std::fill_n(row + a * n, n, of[a]);
  });
}

template <typename FillRow>
void DistanceField::RowPass(double resolution_m, FillRow fill_row) {
  LineTransform transform(std::max(width_, height_));
  // The cap in half cells squared (distance = res * sqrt(squared) / 2).
  const double scale = 0.5 * resolution_m;
  const double cap = options_.cap_m / scale * (options_.cap_m / scale);
  // Along each row of the first pass (filled first where the caller keeps it elsewhere), into
  // one row's buffer, and back as distances.
  row_.resize(static_cast<std::size_t>(width_));
  for (int j = 0; j < height_; ++j) {
    double* row = distances_m_.data() + static_cast<std::size_t>(j) * width_;
    fill_row(j, row);
    transform.Run(row, 1, width_, options_.outside_is_blocked, cap, row_.data(), 1);
    // (Two loops, so that the square roots vectorise; +inf stays +inf.)
    for (int i = 0; i < width_; ++i) row[i] = scale * std::sqrt(row_[i]);
    if (cap == kInf) continue;
    for (int i = 0; i < width_; ++i) row[i] = row_[i] > cap ? kInf : row[i];
  }
}

double DistanceField::Distance(Cell c) const {
  NAVBED_CHECK(c.i >= 0 && c.j >= 0 && c.i < width_ && c.j < height_, c.i, c.j, width_, height_);
  return distances_m_[static_cast<std::size_t>(c.j) * width_ + c.i];
}

namespace {

/// PointClearance's search (see the header) where the nearest blocked square is known to lie
/// no nearer than `inner` cells from p (so nearer cells are free and need no look) and no
/// farther than `outer` cells (the search's first bound): the minimum of the same distances, so
/// the same value to the bit as a search of every cell.
double ClearanceSearch(const OccupancyGrid& grid, const Vec2& p_m, double search_radius_m,
                       double inner, double outer) {
  const double res = grid.resolution_m();
  const Vec2 local = (p_m - grid.origin_m()) / res;  // in cells
  const int reach = static_cast<int>(std::ceil(search_radius_m / res)) + 1;
  const int ci = static_cast<int>(std::floor(local.x()));
  const int cj = static_cast<int>(std::floor(local.y()));
  double best = search_radius_m;
  // A square whose squared distance (in cells) is above the bound's by more than hypot's
  // rounding cannot be nearer: it takes no hypot (the same minimum to the bit, in any order).
  const auto beyond_of = [](double cells) { return cells * cells * (1.0 + 1e-12); };
  double beyond = beyond_of(std::min(best / res, outer));
  const double inner_sq = inner * inner;
  const auto consider = [&](int i, double dx, int j, double dy) {
    // Cells outside the grid count as blocked, so the window may extend past the border.
    if (!grid.IsBlocked(Cell{i, j})) return;
    const double d = res * std::hypot(dx, dy);
    if (d < best) {
      best = d;
      beyond = std::min(beyond, beyond_of(best / res));
    }
  };
  // Rows, and the cells of each row, outward from p's cell: their distances grow outward, so
  // each direction stops at the first beyond the best so far, which shrinks early this way.
  // A row's cells nearer than `inner` are skipped: the walk starts a cell short of that circle.
  const double fx = local.x() - ci;  // p within its cell, [0, 1)
  const auto row = [&](int j, double dy) {
    const double skip = inner_sq > dy * dy ? std::sqrt(inner_sq - dy * dy) : 0.0;
    // Right: cell ci + k is dx = k - fx away (k >= 1); left: ci - k is k - 1 + fx away.
    for (int k = std::max(0, static_cast<int>(fx + skip) - 1); k <= reach; ++k) {
      const double dx = std::max(ci + k - local.x(), 0.0);
      if (dx * dx + dy * dy > beyond) break;
      consider(ci + k, dx, j, dy);
    }
    for (int k = std::max(1, static_cast<int>(skip - fx)); k <= reach; ++k) {
      const double dx = std::max(local.x() - (ci - k + 1), 0.0);
      if (dx * dx + dy * dy > beyond) break;
      consider(ci - k, dx, j, dy);
    }
  };
  bool up = true, down = true;
  for (int k = 0; k <= reach && (up || down); ++k) {
    if (up) {
      const double dy = std::max(cj + k - local.y(), 0.0);
      if (dy * dy > beyond) {
        up = false;
      } else {
        row(cj + k, dy);
      }
    }
    if (down && k > 0) {
      const double dy = std::max(local.y() - (cj - k + 1), 0.0);
      if (dy * dy > beyond) {
        down = false;
      } else {
        row(cj - k, dy);
      }
    }
  }
  return best;
}

}  // namespace

double PointClearance(const OccupancyGrid& grid, const Vec2& p_m, double search_radius_m) {
  NAVBED_CHECK(p_m.allFinite() && std::isfinite(search_radius_m) && search_radius_m >= 0.0, p_m.x(),
               p_m.y(), search_radius_m);
  return ClearanceSearch(grid, p_m, search_radius_m, 0.0, kInf);
}

double PointClearance(const OccupancyGrid& grid, const DistanceField& field, const Vec2& p_m,
                      double search_radius_m) {
  NAVBED_CHECK(p_m.allFinite() && std::isfinite(search_radius_m) && search_radius_m >= 0.0, p_m.x(),
               p_m.y(), search_radius_m);
  NAVBED_CHECK(field.width() == grid.width() && field.height() == grid.height() &&
               field.options().outside_is_blocked);
  const auto cell = grid.CellContaining(p_m);
  if (!cell || !std::isfinite(field.Distance(*cell)))
    return ClearanceSearch(grid, p_m, search_radius_m, 0.0, kInf);
  // The field is exact at the cell's centre and 1-Lipschitz: p's distance is within the
  // centre's offset of it. The slack (a millionth of a cell, far above the rounding of these
  // few operations) keeps both bounds on the safe side.
  const double res = grid.resolution_m();
  const double offset = (p_m - grid.CellCenter(*cell)).norm() / res;
  const double at_centre = field.Distance(*cell) / res;
  const double slack = 1e-6;
  return ClearanceSearch(grid, p_m, search_radius_m, std::max(0.0, at_centre - offset - slack),
                         at_centre + offset + slack);
}

OccupancyGrid Inflate(const OccupancyGrid& grid, const DistanceField& field, double radius_m) {
  NAVBED_CHECK(field.width() == grid.width() && field.height() == grid.height(), field.width(),
               grid.width(), field.height(), grid.height());
  NAVBED_CHECK(std::isfinite(radius_m) && radius_m >= 0.0, radius_m);
  OccupancyGrid inflated = grid;
  const double* distances = field.distances_m().data();
  for (int j = 0; j < grid.height(); ++j) {  // by rows: no division per cell
    const double* row = distances + static_cast<std::size_t>(j) * grid.width();
    for (int i = 0; i < grid.width(); ++i) {
      if (row[i] < radius_m) inflated.SetBlocked(Cell{i, j}, true);
    }
  }
  return inflated;
}

OccupancyGrid Inflate(const OccupancyGrid& grid, double radius_m) {
  return Inflate(grid, DistanceField(grid), radius_m);
}

std::shared_ptr<const DistanceField> SharedDistanceField(const OccupancyGrid& grid,
                                                         DistanceFieldOptions options) {
  struct Key {
    OccupancyGrid grid;
    DistanceFieldOptions options;
    bool operator==(const Key& o) const {
      return options.outside_is_blocked == o.options.outside_is_blocked &&
             options.cap_m == o.options.cap_m && grid == o.grid;
    }
  };
  static SharedCache<Key, DistanceField> cache(
      8, std::size_t{512} << 20,
      [](const DistanceField& f) { return f.distances_m().size() * sizeof(double); });
  return cache.Get(Key{grid, options}, [&] { return DistanceField(grid, options); });
}

}  // namespace navbed::map
