#pragma once
/// Motion models of the moving obstacles: deterministic, advanced once per physics step
/// before Bullet steps (kinematic bodies follow them exactly). Each random model draws only
/// from its own stream (Rng::ForStream(seed, "obstacle/<k>")).

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::sim {

/// What a motion model may look at while it advances.
struct MotionContext {
  const map::OccupancyGrid* grid = nullptr;  ///< for reflections at static obstacles
  double footprint_radius_m = 0.0;           ///< the body's radius (reflections)
};

/// Visits `points_m` in order at `speed_mps`. At the last point: `cycle` goes back to the
/// first, `pingpong` reverses, `once` stops there.
class WaypointMotion {
 public:
  enum class Loop { kCycle, kPingPong, kOnce };
  WaypointMotion(std::vector<Vec2> points_m, double speed_mps, Loop loop);

  void Advance(double dt_s, const MotionContext& context);
  Vec2 position_m() const { return position_; }
  Vec2 velocity_mps() const { return velocity_; }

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

/// Constant velocity, reflecting (per axis) where the body's footprint would overlap the
/// map's border or a static obstacle.
class LinearMotion {
 public:
  LinearMotion(Vec2 start_m, Vec2 velocity_mps) : position_(start_m), velocity_(velocity_mps) {}
  void Advance(double dt_s, const MotionContext& context);
  Vec2 position_m() const { return position_; }
  Vec2 velocity_mps() const { return velocity_; }

 private:
  Vec2 position_;
  Vec2 velocity_;
};

/// Moves at `speed_mps` on a heading redrawn uniformly every `turn_interval_s`, reflecting at
/// the edges of the area [lo, hi] (and, like LinearMotion, at static obstacles).
class RandomWalkMotion {
 public:
  RandomWalkMotion(Vec2 start_m, Vec2 area_lo_m, Vec2 area_hi_m, double speed_mps,
                   double turn_interval_s, Rng rng);
  void Advance(double dt_s, const MotionContext& context);
  Vec2 position_m() const { return walk_.position_m(); }
  Vec2 velocity_mps() const { return walk_.velocity_mps(); }

 private:
  void DrawHeading();
  LinearMotion walk_;
  Vec2 lo_, hi_;
  double speed_mps_, turn_interval_s_, until_turn_s_;
  Rng rng_;
};

/// Does not move (the `appear` obstacles: static once they are there).
class StillMotion {
 public:
  explicit StillMotion(Vec2 position_m) : position_(position_m) {}
  void Advance(double, const MotionContext&) {}
  Vec2 position_m() const { return position_; }
  Vec2 velocity_mps() const { return Vec2::Zero(); }

 private:
  Vec2 position_;
};

/// Where a pedestrian of a crowd is (crowd/crowd.hpp): the World sets it from the crowd
/// every step; it does not move by itself.
class AgentMotion {
 public:
  AgentMotion(Vec2 position_m, Vec2 velocity_mps)
      : position_(position_m), velocity_(velocity_mps) {}
  void Advance(double, const MotionContext&) {}
  Vec2 position_m() const { return position_; }
  Vec2 velocity_mps() const { return velocity_; }

 private:
  Vec2 position_;
  Vec2 velocity_;
};

/// Any of the models, by value.
class Motion {
 public:
  template <typename Model>
  Motion(Model model) : model_(std::move(model)) {}  // NOLINT: implicit on purpose
  void Advance(double dt_s, const MotionContext& context) {
    std::visit([&](auto& m) { m.Advance(dt_s, context); }, model_);
  }
  Vec2 position_m() const { return std::visit([](const auto& m) { return m.position_m(); }, model_); }
  Vec2 velocity_mps() const {
    return std::visit([](const auto& m) { return m.velocity_mps(); }, model_);
  }
  /// A StillMotion: the body never moves.
  bool still() const { return std::holds_alternative<StillMotion>(model_); }

 private:
  std::variant<WaypointMotion, LinearMotion, RandomWalkMotion, StillMotion, AgentMotion> model_;
};

/// The loop mode named in a scenario ("cycle", "pingpong", "once").
WaypointMotion::Loop ParseLoop(const std::string& name);

}  // namespace navbed::sim
