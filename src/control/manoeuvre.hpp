#pragma once
/// A manoeuvre for a robot its local planner cannot move (a rectangle in a pocket, or beside a
/// gap it must line up with): a short sequence of straight drives (forwards or backwards) and
/// turns on the spot, found by a uniform-cost search over a lattice (position steps of
/// `step_m` along the heading, heading steps of `turn_step_rad`), from the robot's pose to one
/// that faces the guide, keeps the local planner's margin and can drive `free_ahead_m` straight
/// on with it. Each motion is checked along its sweep (control::Simulate with the footprint
/// plus `slack_m`) against a clearance function. Pure; deterministic (ties broken by order of
/// discovery); SI units.

#include <memory>
#include <optional>
#include <vector>

#include "control/rollout.hpp"
#include "core/footprint.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

struct ManoeuvreConfig {
  double step_m = 0.05;              ///< a straight motion of the lattice, m (> 0)
  double turn_step_rad = 0.3927;     ///< a turn of the lattice (22.5 degrees), rad (> 0)
  double turn_cost_m_per_rad = 0.2;  ///< a turn's cost in metres of driving, per radian
  double reach_m = 0.6;              ///< states farther than this from the start are not searched
  int max_expansions = 3000;      ///< the search's budget (a manoeuvre is a recovery, not a plan)
  double facing_rad = 0.3;        ///< the goal faces the guide within this
  double free_ahead_m = 0.3;      ///< ... and can drive this far on, keeping the margin
  double slack_m = 0.02;          ///< every motion keeps the robot plus this off obstacles
  double robot_radius_m = 0.2;    ///< the robot (a polygon's circumscribed radius) ...
  double margin_radius_m = 0.25;  ///< ... and the local planner's footprint radius (>= it)
  std::shared_ptr<const ConvexFootprint> polygon = nullptr;  ///< the footprint, or a disc
};

/// One motion of a manoeuvre: a straight drive of `amount` metres or a turn of `amount`
/// radians on the spot, `sign` +1 (forwards, counter-clockwise) or -1.
struct ManoeuvreStep {
  bool turn = false;
  double sign = 1.0;
  double amount = 0.0;
};

/// The cheapest manoeuvre within the budget (consecutive lattice motions of one kind and sign
/// merged into one step); an empty vector when `start` already is a goal; nullopt when none
/// was found.
std::optional<std::vector<ManoeuvreStep>> PlanManoeuvre(const Pose2& start, const Vec2& guide_m,
                                                        const ManoeuvreConfig& config,
                                                        const ClearanceFunction& clearance);

}  // namespace navbed::control
