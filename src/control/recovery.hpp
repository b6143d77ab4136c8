#pragma once
/// The fusion planner's recovery motions (after Nav2's behaviours): rotating on the spot
/// towards the guide (a polygon whose corners would meet something as it turns first drives
/// straight back, or on, the least distance from which the whole turn is clear), and backing
/// off from the nearest obstacle (turn until the heading or its reverse points up the
/// clearance's slope, then drive that way a little; a polygon that gets nowhere so plans a
/// manoeuvre of straight drives and turns instead). Which recovery runs when, and the
/// replanning that comes with the rotation, is the fusion planner's business; this class
/// only drives. Pure; deterministic.

#include <memory>
#include <optional>
#include <vector>

#include "control/manoeuvre.hpp"
#include "core/footprint.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

class RollingWindow;

struct RecoveryConfig {
  double rotate_max_s = 3.0;        ///< rotation in place, at most this long
  double back_off_m = 0.3;          ///< move away this far ...
  double back_off_speed_mps = 0.2;  ///< ... at this speed
  double turn_speed_radps = 1.0;    ///< how fast both turn
  double robot_radius_m = 0.2;      ///< backing off checks the robot itself (+1 cm) ...
  std::shared_ptr<const ConvexFootprint> polygon =
      nullptr;  ///< ... or this footprint (+1 cm), if set
  /// How far a polygon that cannot turn where it is may drive straight to make room for
  /// the turn, m (searched in steps of room_step_m).
  double room_max_m = 0.5;
  double room_step_m = 0.05;
  /// The local planner's footprint radius (the robot plus its margin): where a manoeuvre
  /// (Kind::kManoeuvre, polygons) must leave the robot able to drive on. 0: no manoeuvre.
  double margin_radius_m = 0.0;
  double manoeuvre_speed_mps = 0.1;   ///< a manoeuvre drives this fast ...
  double manoeuvre_turn_radps = 0.5;  ///< ... and turns this fast
  double period_s = 0.1;              ///< the control period: a step is done within half one
};

class RecoveryMotion {
 public:
  /// kManoeuvre: a polygon's planned sequence of straight drives and turns to where it faces
  /// the guide and can drive on with its margin (control/manoeuvre.hpp); over when none is
  /// found. A polygon's kBackOff that gets nowhere continues as one.
  enum class Kind { kRotate, kBackOff, kManoeuvre };

  explicit RecoveryMotion(RecoveryConfig config = {}) : config_(config) {}
  /// Starts a motion at `pose`, now; backing off reads the way out from `window`.
  void Begin(Kind kind, const Pose2& pose, double t_s, const RollingWindow& window);
  bool active() const { return active_; }
  /// How many manoeuvres were planned and started so far (a polygon's back-off that got
  /// nowhere plans one).
  int manoeuvres() const { return manoeuvres_; }
  /// The steps of the latest.
  const std::vector<ManoeuvreStep>& manoeuvre_steps() const { return steps_; }
  /// The command while the motion lasts; nullopt once it is over (then it is inactive).
  std::optional<Twist2> Drive(const Pose2& pose, double t_s, const Vec2& guide_m,
                              const RollingWindow& window);

 private:
  /// Where a straight drive makes room for a polygon's turn: `sign` forwards (1) or
  /// backwards (-1), `distance_m` along the heading.
  struct Room {
    double sign = -1.0;
    double distance_m = 0.0;
  };

  std::optional<Twist2> Rotate(const Pose2& pose, double t_s, const Vec2& guide_m,
                               const RollingWindow& window);
  /// The shortest straight drive (backwards first at each distance) after which the polygon's
  /// whole turn to face the guide is clear with `kRoomSlackM` to spare, the drive itself
  /// clear too; nullopt when none within room_max_m.
  std::optional<Room> RoomToTurn(const Pose2& pose, const Vec2& guide_m,
                                 const RollingWindow& window) const;
  /// Whether `command` for `duration_s` (half a second by default) keeps the robot plus
  /// `slack_m` (1 cm by default) off every obstacle.
  bool Clear(const Pose2& pose, const Twist2& command, const RollingWindow& window,
             double duration_s = 0.5, double slack_m = 0.01) const;
  std::optional<Twist2> BackOff(const Pose2& pose, double t_s, const RollingWindow& window);
  /// kManoeuvre: plans at its first cycle, then drives the steps one by one.
  std::optional<Twist2> Manoeuvre(const Pose2& pose, double t_s, const Vec2& guide_m,
                                  const RollingWindow& window);

  RecoveryConfig config_;
  bool active_ = false;
  Kind kind_ = Kind::kRotate;
  double started_s_ = 0.0;
  Vec2 start_p_m_ = Vec2::Zero();
  double away_heading_rad_ = 0.0;  ///< kBackOff: the direction up the clearance
  bool away_aligned_ = false;      ///< kBackOff: turned, now driving
  double away_sign_ = 1.0;         ///< kBackOff: forwards (1) or backwards (-1)
  bool room_searched_ = false;     ///< kRotate: RoomToTurn was asked
  std::optional<Room> room_;       ///< kRotate: its answer, driven before the turn
  bool planned_ = false;           ///< kManoeuvre: PlanManoeuvre was asked
  std::vector<ManoeuvreStep> steps_;  ///< kManoeuvre: its answer
  std::size_t step_ = 0;              ///< kManoeuvre: the step driven now ...
  Pose2 step_start_;                  ///< ... from here
  double manoeuvre_until_s_ = 0.0;    ///< kManoeuvre: over at this time at the latest
  int manoeuvres_ = 0;
};

}  // namespace navbed::control
