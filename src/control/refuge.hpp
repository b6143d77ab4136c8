#pragma once
/// Yielding to a mover that does not yield (the paper's bouncing bodies; CrowdNav's invisible
/// robot): a robot that stops in a passage for a body coming down it is walked into, at rest
/// and so not at fault, but the episode is lost. A refuge is a place out of the movers' way:
/// FindRefuge searches the planning grid outwards from the robot (Dijkstra over free cells,
/// 8-connected) for the nearest cell it can reach, at a nominal speed, through cells no
/// predicted disc covers when it gets there, and where no predicted disc comes within a
/// comfort gap of it for a hold time after. The fusion planner drives there and waits until its
/// local planner finds a way on free of predicted contact (control/fusion_planner.hpp).
///
/// The movers are the local planner's Prediction (constant velocity, discs grown with time):
/// what they do not foresee (a bounce off a wall) a refuge does not either. Pure; SI units;
/// deterministic.

#include <optional>
#include <vector>

#include "control/prediction.hpp"
#include "core/geometry.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::control {

/// Whether a fusion planner yields unless told otherwise (FusionConfig::yield, the scenario's
/// planner.yield).
inline constexpr bool kYieldByDefault = true;
/// A robot this near its refuge's centre is there (and holds still).
inline constexpr double kRefugeReachedM = 0.15;

struct RefugeConfig {
  double speed_mps = 0.5;     ///< the nominal speed of the way there (arrival times), > 0
  double reach_m = 4.0;       ///< the farthest a refuge may be along the way, > 0
  double hold_s = 5.0;        ///< no predicted disc near a refuge this long after arrival, >= 0
  double gap_m = 0.2;         ///< ... within this gap (CrowdNav's discomfort distance), >= 0
  double hold_step_s = 0.25;  ///< the hold is checked at this spacing, > 0
};

/// A way to a refuge: cell centres from the robot's cell (excluded) to the refuge (included).
struct RefugeWay {
  std::vector<Vec2> points_m;
  double length_m = 0.0;
};

/// The nearest refuge from `from_m` for a disc of `radius_m` on `grid` (already inflated for the
/// robot: a free cell is a place its centre may be), against `movers`; nullopt when none is
/// within reach, or when `from_m` is off the grid. The robot's own cell counts as a refuge
/// when it is one (the way is then empty).
std::optional<RefugeWay> FindRefuge(const map::OccupancyGrid& grid, const Vec2& from_m,
                                    double radius_m, const Prediction& movers,
                                    const RefugeConfig& config = {});

}  // namespace navbed::control
