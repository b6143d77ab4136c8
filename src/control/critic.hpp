#pragma once
/// One scoring term of the Dynamic Window Approach (after Nav2 DWB's critics): Prepare() once
/// per control cycle, Score() each candidate rollout (a cost: lower is better; nullopt vetoes
/// it). The planner normalises each critic's costs over the candidate set to [0, 1] before
/// weighting, so that the weights mean what they say (Fox et al.'s normalisation; DWB sums raw
/// scores in mixed units).

#include <optional>
#include <string_view>
#include <vector>

#include "control/rollout.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

/// What the critics may look at in one cycle.
struct CriticContext {
  Pose2 pose;                     ///< the robot now, world frame
  Vec2 guide_point_m;             ///< the key point (or goal) the robot heads for
  std::vector<Vec2> path_m;       ///< the global path ahead, world frame (may be empty)
  double max_speed_mps = 1.0;
  double clearance_horizon_m = 2.0;  ///< clearances beyond this count as this (saturation)
};

class Critic {
 public:
  virtual ~Critic() = default;
  virtual std::string_view name() const = 0;
  virtual void Prepare(const CriticContext&) {}
  virtual std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const = 0;
};

/// Heading (the paper's heading(v, w)): the angle between the rollout's final heading and the
/// direction from its end to the guide point, in [0, pi].
class HeadingCritic : public Critic {
 public:
  std::string_view name() const override { return "heading"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

/// Velocity (vel(v, w)): prefers speed, cost max_speed - v.
class VelocityCritic : public Critic {
 public:
  std::string_view name() const override { return "velocity"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

/// Path (the paper's added path(v, w)): the distance from the rollout's end to the nearest
/// point of the global path's polyline; 0 when there is no path.
class PathCritic : public Critic {
 public:
  std::string_view name() const override { return "path"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

/// Clearance (dist(v, w)): vetoes a rollout whose footprint touches an obstacle; otherwise the
/// cost is horizon - min(clearance, horizon), preferring room.
class ClearanceCritic : public Critic {
 public:
  std::string_view name() const override { return "clearance"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
