#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Fox, Burgard and Thrun's dist(v, w) without a veto: the clearance critic's cost
/// (horizon - min(clearance, horizon)) for a rollout that stays clear, and for one whose
/// footprint meets an obstacle within the rollout's horizon, horizon + max(0, horizon - d), d
/// the distance travelled before the contact. Such a rollout stays a candidate: the DWA's
/// admissibility check (the robot can stop within d) is what keeps it safe, as in the original
/// DWA, so a robot in a cluttered space may creep towards an opening that a full-horizon veto
/// would close (the arc beyond the opening meets something). Worse than any clear rollout,
/// and the sooner the contact the worse.
class ObstacleDistanceCritic : public Critic {
 public:
  std::string_view name() const override { return "obstacle_distance"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
