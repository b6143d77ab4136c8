#include "control/refuge.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "core/check.hpp"

namespace navbed::control {
namespace {

/// No predicted disc comes within `gap_m` of a disc of `radius_m` at `p` from `t_s` to
/// `t_s + hold_s` (checked every `step_s`, and at the end).
bool ClearFor(const Prediction& movers, const Vec2& p, double t_s, double radius_m, double gap_m,
              double hold_s, double step_s) {
  for (double tau = 0.0;; tau = std::min(hold_s, tau + step_s)) {
    if (movers.Within(p, t_s + tau, radius_m, gap_m)) return false;
    if (tau >= hold_s) return true;
  }
}

/// Whether a disc of `radius_m` moving uniformly from `a` (at `t_a`) to `b` (at `t_b`) touches
/// a predicted disc, checked every kStepCheckS and at `b`.
bool StepMeets(const Prediction& movers, const Vec2& a, const Vec2& b, double t_a, double t_b,
               double radius_m) {
  constexpr double kStepCheckS = 0.1;
  const int n = std::max(1, static_cast<int>(std::ceil((t_b - t_a) / kStepCheckS)));
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    if (movers.Within(a + s * (b - a), t_a + s * (t_b - t_a), radius_m, 0.0)) return true;
  }
  return false;
}

}  // namespace

std::optional<RefugeWay> FindRefuge(const map::OccupancyGrid& grid, const Vec2& from_m,
                                    double radius_m, const Prediction& movers,
                                    const RefugeConfig& config) {
  NAVBED_CHECK(config.speed_mps > 0.0 && config.reach_m > 0.0 && config.hold_s >= 0.0 &&
                   config.gap_m >= 0.0 && config.hold_step_s > 0.0,
               config.speed_mps, config.reach_m, config.hold_s, config.gap_m, config.hold_step_s);
  const std::optional<Cell> start = grid.CellContaining(from_m);
  if (!start) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double res = grid.resolution_m();
  std::vector<double> cost(grid.cell_count(), kInf);
  std::vector<std::size_t> parent(grid.cell_count(), grid.cell_count());
  using Entry = std::pair<double, std::size_t>;  // (metres along the way, cell index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::size_t first = grid.Index(*start);
  cost[first] = 0.0;
  open.push({0.0, first});
  while (!open.empty()) {
    const auto [g, index] = open.top();
    open.pop();
    if (g > cost[index]) continue;  // a stale entry
    const Cell cell = grid.CellAt(index);
    const Vec2 centre = index == first ? from_m : grid.CellCenter(cell);
    const double t = g / config.speed_mps;
    if (ClearFor(movers, centre, t, radius_m, config.gap_m, config.hold_s, config.hold_step_s)) {
      RefugeWay way;
      way.length_m = g;
      for (std::size_t k = index; k != first; k = parent[k])
        way.points_m.push_back(grid.CellCenter(grid.CellAt(k)));
      std::reverse(way.points_m.begin(), way.points_m.end());
      return way;
    }
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const Cell next{cell.i + di, cell.j + dj};
        if ((di == 0 && dj == 0) || !grid.InBounds(next) || grid.IsBlocked(next)) continue;
        // No corner cutting: a diagonal step needs both cells beside it free.
        if (di != 0 && dj != 0 &&
            (grid.IsBlocked(Cell{cell.i + di, cell.j}) ||
             grid.IsBlocked(Cell{cell.i, cell.j + dj})))
          continue;
        const double step = (di != 0 && dj != 0 ? std::sqrt(2.0) : 1.0) * res;
        const double g_next = g + step;
        const std::size_t n = grid.Index(next);
        if (g_next > config.reach_m || g_next >= cost[n]) continue;
        // The way must not run into a predicted disc: the step is checked at every tenth of a
        // second (a body and the robot cannot pass through each other between two checks).
        if (StepMeets(movers, centre, grid.CellCenter(next), t, g_next / config.speed_mps,
                      radius_m))
          continue;
        cost[n] = g_next;
        parent[n] = index;
        open.push({g_next, n});
      }
    }
  }
  return std::nullopt;
}

}  // namespace navbed::control
