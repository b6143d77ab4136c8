#pragma once
/// A moving obstacle as a tracker (or the ground truth) reports it, world frame: what a
/// tracking sensor reads (sim::SensorReading::tracks) and a local planner is given
/// (control::LocalPlanInput::obstacles).

#include "core/geometry.hpp"

namespace navbed {

struct TrackedObstacle {
  int id = 0;
  Vec2 p_m = Vec2::Zero();
  Vec2 v_mps = Vec2::Zero();
  double radius_m = 0.0;
  /// One standard deviation of the position and of the velocity (a tracker's covariance,
  /// its trace's root over the two axes); 0 for the ground truth.
  double position_std_m = 0.0;
  double velocity_std_mps = 0.0;
};

}  // namespace navbed
