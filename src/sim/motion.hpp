#pragma once
/// Motion models of the moving obstacles: pure, deterministic functions of sim time, advanced
/// once per physics step before Bullet steps (kinematic bodies follow them exactly).

#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace navbed::sim {

/// Visits `points_m` in order at `speed_mps`. At the last point: `cycle` goes back to the
/// first, `pingpong` reverses, `once` stops there.
class WaypointMotion {
 public:
  enum class Loop { kCycle, kPingPong, kOnce };
  WaypointMotion(std::vector<Vec2> points_m, double speed_mps, Loop loop);

  /// Moves along the route by speed * dt_s; returns the new position.
  Vec2 Advance(double dt_s);
  Vec2 position_m() const { return position_; }
  /// Velocity over the last Advance, m/s.
  Vec2 velocity_mps() const { return velocity_; }
  /// Index of the point being headed for.
  std::size_t target() const { return target_; }

 private:
  std::vector<Vec2> points_;
  double speed_mps_;
  Loop loop_;
  Vec2 position_;
  Vec2 velocity_ = Vec2::Zero();
  std::size_t target_ = 1;
  int direction_ = 1;  // +1 forwards along the list, -1 backwards (pingpong)
  bool stopped_ = false;
};

/// The loop mode named in a scenario ("cycle", "pingpong", "once").
WaypointMotion::Loop ParseLoop(const std::string& name);

}  // namespace navbed::sim
