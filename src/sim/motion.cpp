#include "sim/motion.hpp"

#include "core/check.hpp"

namespace navbed::sim {

WaypointMotion::WaypointMotion(std::vector<Vec2> points_m, double speed_mps, Loop loop)
    : points_(std::move(points_m)), speed_mps_(speed_mps), loop_(loop) {
  NAVBED_CHECK(points_.size() >= 2 && speed_mps > 0.0, points_.size(), speed_mps);
  position_ = points_.front();
}

Vec2 WaypointMotion::Advance(double dt_s) {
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
  return position_;
}

WaypointMotion::Loop ParseLoop(const std::string& name) {
  if (name == "cycle") return WaypointMotion::Loop::kCycle;
  if (name == "once") return WaypointMotion::Loop::kOnce;
  NAVBED_CHECK(name == "pingpong", name);
  return WaypointMotion::Loop::kPingPong;
}

}  // namespace navbed::sim
