#include "control/recovery.hpp"

#include <cmath>

#include "control/rolling_window.hpp"
#include "control/rollout.hpp"
#include "core/angles.hpp"

namespace navbed::control {

void RecoveryMotion::Begin(Kind kind, const Pose2& pose, double t_s, const RollingWindow& window) {
  active_ = true;
  kind_ = kind;
  started_s_ = t_s;
  start_p_m_ = pose.p_m;
  // The way out: up the clearance (central differences over one window cell), else back.
  const double h = window.resolution_m();
  const Vec2 slope(
      window.Clearance(pose.p_m + Vec2(h, 0)) - window.Clearance(pose.p_m - Vec2(h, 0)),
      window.Clearance(pose.p_m + Vec2(0, h)) - window.Clearance(pose.p_m - Vec2(0, h)));
  away_heading_rad_ = slope.norm() > 1e-9 ? std::atan2(slope.y(), slope.x()) : pose.yaw_rad + kPi;
  away_aligned_ = false;
}

std::optional<Twist2> RecoveryMotion::Drive(const Pose2& pose, double t_s, const Vec2& guide_m,
                                            const RollingWindow& window) {
  if (!active_) return std::nullopt;
  const std::optional<Twist2> command =
      kind_ == Kind::kRotate ? Rotate(pose, t_s, guide_m, window) : BackOff(pose, t_s, window);
  active_ = command.has_value();
  return command;
}

bool RecoveryMotion::Clear(const Pose2& pose, const Twist2& command,
                           const RollingWindow& window) const {
  const Rollout ahead = Simulate(
      pose, command, RolloutConfig{0.5, 0.05, config_.robot_radius_m + 0.01, config_.polygon},
      [&window](const Vec2& p) { return window.Clearance(p); });
  return std::isinf(ahead.distance_to_collision_m);
}

std::optional<Twist2> RecoveryMotion::Rotate(const Pose2& pose, double t_s, const Vec2& guide_m,
                                             const RollingWindow& window) const {
  const Vec2 to_guide = guide_m - pose.p_m;
  const double error = AngleDifference(std::atan2(to_guide.y(), to_guide.x()), pose.yaw_rad);
  const Twist2 turn{0.0, std::copysign(config_.turn_speed_radps, error)};
  // A disc turns on the spot without touching anything; a polygon's corners sweep.
  if (config_.polygon && !Clear(pose, turn, window)) return std::nullopt;
  if (std::abs(error) > 0.2 && t_s - started_s_ < config_.rotate_max_s) return turn;
  return std::nullopt;
}

std::optional<Twist2> RecoveryMotion::BackOff(const Pose2& pose, double t_s,
                                              const RollingWindow& window) {
  // Away from the nearest obstacle: turn until the heading or its reverse (whichever is
  // nearer) points down the clearance's slope (or as far as a polygon can), then drive that
  // way. The footprint here is the robot's own: a robot pinned inside the margin must still
  // be able to leave.
  const Vec2 away(std::cos(away_heading_rad_), std::sin(away_heading_rad_));
  const Vec2 facing(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  const double sign = away.dot(facing) >= 0.0 ? 1.0 : -1.0;
  const double error = AngleDifference(std::atan2(sign * away.y(), sign * away.x()), pose.yaw_rad);
  if (!away_aligned_ && std::abs(error) > 0.3 && t_s - started_s_ < config_.rotate_max_s) {
    const Twist2 turn{0.0, std::copysign(config_.turn_speed_radps, error)};
    // A polygon whose corners would meet something as it turns backs off the way it faces
    // (or its reverse, whichever leads away) without turning.
    if (!config_.polygon || Clear(pose, turn, window)) return turn;
  }
  if (!away_aligned_) {
    away_aligned_ = true;
    start_p_m_ = pose.p_m;
    away_sign_ = sign;
  }
  const double moved = (pose.p_m - start_p_m_).norm();
  const Twist2 drive{away_sign_ * config_.back_off_speed_mps, 0.0};
  const bool clear = Clear(pose, drive, window);
  const double max_s = config_.rotate_max_s + config_.back_off_m / config_.back_off_speed_mps + 1.0;
  if (moved < config_.back_off_m && clear && t_s - started_s_ < max_s) return drive;
  return std::nullopt;
}

}  // namespace navbed::control
