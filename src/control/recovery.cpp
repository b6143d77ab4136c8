#include "control/recovery.hpp"

#include <algorithm>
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
  room_searched_ = false;
  room_.reset();
  planned_ = false;
  steps_.clear();
  step_ = 0;
  step_start_ = pose;
}

std::optional<Twist2> RecoveryMotion::Drive(const Pose2& pose, double t_s, const Vec2& guide_m,
                                            const RollingWindow& window) {
  if (!active_) return std::nullopt;
  std::optional<Twist2> command = kind_ == Kind::kRotate ? Rotate(pose, t_s, guide_m, window)
                                  : kind_ == Kind::kManoeuvre
                                      ? Manoeuvre(pose, t_s, guide_m, window)
                                      : BackOff(pose, t_s, window);
  // A polygon that backing off got nowhere (it could neither turn nor drive away) plans a
  // manoeuvre from where it is. (Planning one instead of backing off lost more BARN runs
  // than it gained: 433 against 436 arrivals of 450; after it, 440.)
  if (!command && kind_ == Kind::kBackOff && config_.polygon &&
      (pose.p_m - start_p_m_).norm() < 0.5 * config_.back_off_m) {
    kind_ = Kind::kManoeuvre;
    started_s_ = t_s;
    command = Manoeuvre(pose, t_s, guide_m, window);
  }
  active_ = command.has_value();
  return command;
}

namespace {

/// What RoomToTurn keeps beyond Clear's 1 cm, m: the drive ends a little off its plan.
constexpr double kRoomSlackM = 0.02;
/// Facing the guide this closely ends the rotation, rad.
constexpr double kFacingRad = 0.2;

}  // namespace

bool RecoveryMotion::Clear(const Pose2& pose, const Twist2& command, const RollingWindow& window,
                           double duration_s, double slack_m) const {
  const Rollout ahead =
      Simulate(pose, command,
               RolloutConfig{duration_s, 0.05, config_.robot_radius_m + slack_m, config_.polygon},
               [&window](const Vec2& p) { return window.Clearance(p); });
  return std::isinf(ahead.distance_to_collision_m);
}

std::optional<RecoveryMotion::Room> RecoveryMotion::RoomToTurn(const Pose2& pose,
                                                               const Vec2& guide_m,
                                                               const RollingWindow& window) const {
  const Vec2 facing(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  const double speed = config_.back_off_speed_mps, turn_speed = config_.turn_speed_radps;
  const int steps = static_cast<int>(std::floor(config_.room_max_m / config_.room_step_m + 1e-9));
  for (int k = 1; k <= steps; ++k) {
    const double d = k * config_.room_step_m;
    for (const double sign : {-1.0, 1.0}) {
      if (!Clear(pose, Twist2{sign * speed, 0.0}, window, d / speed)) continue;
      const Pose2 there{pose.p_m + sign * d * facing, pose.yaw_rad};
      const double error = HeadingErrorTo(there, guide_m);
      const Twist2 turn{0.0, std::copysign(turn_speed, error)};
      if (Clear(there, turn, window, std::abs(error) / turn_speed, 0.01 + kRoomSlackM))
        return Room{sign, d};
    }
  }
  return std::nullopt;
}

std::optional<Twist2> RecoveryMotion::Rotate(const Pose2& pose, double t_s, const Vec2& guide_m,
                                             const RollingWindow& window) {
  // However the motion goes (a drive the wheels do not make, say), it ends in time.
  const double max_s = config_.rotate_max_s + config_.room_max_m / config_.back_off_speed_mps;
  if (t_s - started_s_ >= max_s) return std::nullopt;
  // Making room first: straight on as planned, while that stays clear.
  if (room_ && (pose.p_m - start_p_m_).norm() < room_->distance_m) {
    const Twist2 drive{room_->sign * config_.back_off_speed_mps, 0.0};
    if (Clear(pose, drive, window)) return drive;
    room_.reset();  // something came in the way: turn from here if that is clear
  }
  const double error = HeadingErrorTo(pose, guide_m);
  if (std::abs(error) <= kFacingRad) return std::nullopt;
  const Twist2 turn{0.0, std::copysign(config_.turn_speed_radps, error)};
  // A disc turns on the spot without touching anything; a polygon's corners sweep.
  const double turn_until_s =
      config_.rotate_max_s + (room_ ? room_->distance_m / config_.back_off_speed_mps : 0.0);
  if (!config_.polygon || Clear(pose, turn, window))
    return t_s - started_s_ < turn_until_s ? std::optional<Twist2>(turn) : std::nullopt;
  // A polygon that cannot turn here looks once for room to; after that it is over.
  if (room_searched_) return std::nullopt;
  room_searched_ = true;
  start_p_m_ = pose.p_m;
  room_ = RoomToTurn(pose, guide_m, window);
  if (!room_) return std::nullopt;
  return Twist2{room_->sign * config_.back_off_speed_mps, 0.0};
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

std::optional<Twist2> RecoveryMotion::Manoeuvre(const Pose2& pose, double t_s, const Vec2& guide_m,
                                                const RollingWindow& window) {
  if (!planned_) {
    planned_ = true;
    std::optional<std::vector<ManoeuvreStep>> steps;
    if (config_.polygon && config_.margin_radius_m > 0.0) {
      ManoeuvreConfig manoeuvre;
      manoeuvre.robot_radius_m = config_.robot_radius_m;
      manoeuvre.margin_radius_m = std::max(config_.margin_radius_m, config_.robot_radius_m);
      manoeuvre.polygon = config_.polygon;
      steps = PlanManoeuvre(pose, guide_m, manoeuvre,
                            [&window](const Vec2& p) { return window.Clearance(p); });
    }
    if (!steps || steps->empty()) return std::nullopt;  // none found, or nothing to do
    steps_ = std::move(*steps);
    step_start_ = pose;
    ++manoeuvres_;
    // However the motion goes (a drive the wheels do not make, say), it ends in time.
    double planned_s = 0.0;
    for (const ManoeuvreStep& s : steps_)
      planned_s += s.amount / (s.turn ? config_.manoeuvre_turn_radps : config_.manoeuvre_speed_mps);
    manoeuvre_until_s_ = t_s + 2.0 * planned_s + 1.0;
  }
  if (t_s > manoeuvre_until_s_) return std::nullopt;
  while (step_ < steps_.size()) {
    const ManoeuvreStep& step = steps_[step_];
    const double rate = step.turn ? config_.manoeuvre_turn_radps : config_.manoeuvre_speed_mps;
    const double done = step.turn ? std::abs(AngleDifference(pose.yaw_rad, step_start_.yaw_rad))
                                  : (pose.p_m - step_start_.p_m).norm();
    const double left = step.amount - done;
    // Within half a control period's motion of the step's end: the next step.
    if (left <= 0.5 * config_.period_s * rate) {
      ++step_;
      step_start_ = pose;
      continue;
    }
    const Twist2 command =
        step.turn ? Twist2{0.0, step.sign * rate} : Twist2{step.sign * rate, 0.0};
    if (!Clear(pose, command, window, std::max(0.1, left / rate))) return std::nullopt;
    return command;
  }
  return std::nullopt;
}

}  // namespace navbed::control
