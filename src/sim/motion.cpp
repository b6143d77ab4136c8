#include "sim/motion.hpp"

#include <cmath>

#include "core/check.hpp"
#include "map/distance_field.hpp"

namespace navbed::sim {

WaypointMotion::WaypointMotion(std::vector<Vec2> points_m, double speed_mps, Loop loop)
    : points_(std::move(points_m)), speed_mps_(speed_mps), loop_(loop) {
  NAVBED_CHECK(points_.size() >= 2 && speed_mps > 0.0, points_.size(), speed_mps);
  position_ = points_.front();
}

void WaypointMotion::Advance(double dt_s, const MotionContext&) {
  const Vec2 before = position_;
  double budget = speed_mps_ * dt_s;  // distance left to travel in this step
  while (budget > 0.0 && !stopped_) {
    const Vec2 to_target = points_[target_] - position_;
    const double distance = to_target.norm();
    if (distance > budget) {
      position_ += to_target * (budget / distance);
      break;
    }
    position_ = points_[target_];
    budget -= distance;
    // Choose the next target.
    const std::size_t last = points_.size() - 1;
    if (direction_ > 0 && target_ == last) {
      if (loop_ == Loop::kCycle) {
        target_ = 0;
      } else if (loop_ == Loop::kPingPong) {
        direction_ = -1;
        target_ = last - 1;
      } else {
        stopped_ = true;
      }
    } else if (direction_ < 0 && target_ == 0) {
      direction_ = 1;
      target_ = 1;
    } else if (loop_ == Loop::kCycle && target_ == 0) {
      target_ = 1;
    } else {
      target_ = static_cast<std::size_t>(static_cast<long>(target_) + direction_);
    }
  }
  velocity_ = dt_s > 0.0 ? Vec2((position_ - before) / dt_s) : Vec2(Vec2::Zero());
}

namespace {

// Whether a disc of `radius` at p overlaps a blocked cell or the outside of the grid.
bool Overlaps(const MotionContext& context, const Vec2& p) {
  if (context.grid == nullptr) return false;
  const double r = context.footprint_radius_m;
  return map::PointClearance(*context.grid, p, r) < r;
}

}  // namespace

void LinearMotion::Advance(double dt_s, const MotionContext& context) {
  // Reflect each axis whose move alone would run the footprint into something.
  if (Overlaps(context, position_ + Vec2(velocity_.x() * dt_s, 0.0))) velocity_.x() = -velocity_.x();
  if (Overlaps(context, position_ + Vec2(0.0, velocity_.y() * dt_s))) velocity_.y() = -velocity_.y();
  const Vec2 next = position_ + velocity_ * dt_s;
  if (!Overlaps(context, next)) position_ = next;  // a corner both ways: wait one step
}

RandomWalkMotion::RandomWalkMotion(Vec2 start_m, Vec2 area_lo_m, Vec2 area_hi_m, double speed_mps,
                                   double turn_interval_s, Rng rng)
    : walk_(start_m, Vec2::Zero()), lo_(area_lo_m), hi_(area_hi_m), speed_mps_(speed_mps),
      turn_interval_s_(turn_interval_s), until_turn_s_(0.0), rng_(rng) {
  NAVBED_CHECK(speed_mps > 0.0 && turn_interval_s > 0.0, speed_mps, turn_interval_s);
}

void RandomWalkMotion::DrawHeading() {
  const double heading = rng_.Uniform(-3.14159265358979323846, 3.14159265358979323846);
  walk_ = LinearMotion(walk_.position_m(), speed_mps_ * Vec2(std::cos(heading), std::sin(heading)));
}

void RandomWalkMotion::Advance(double dt_s, const MotionContext& context) {
  until_turn_s_ -= dt_s;
  if (until_turn_s_ <= 0.0) {
    DrawHeading();
    until_turn_s_ += turn_interval_s_;
  }
  // Reflect at the area's edges before moving, so the walk never leaves it.
  Vec2 velocity = walk_.velocity_mps();
  const Vec2 next = walk_.position_m() + velocity * dt_s;
  if (next.x() < lo_.x() || next.x() > hi_.x()) velocity.x() = -velocity.x();
  if (next.y() < lo_.y() || next.y() > hi_.y()) velocity.y() = -velocity.y();
  walk_ = LinearMotion(walk_.position_m(), velocity);
  walk_.Advance(dt_s, context);
}

WaypointMotion::Loop ParseLoop(const std::string& name) {
  if (name == "cycle") return WaypointMotion::Loop::kCycle;
  if (name == "once") return WaypointMotion::Loop::kOnce;
  NAVBED_CHECK(name == "pingpong", name);
  return WaypointMotion::Loop::kPingPong;
}

}  // namespace navbed::sim
