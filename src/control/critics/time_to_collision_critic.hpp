#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Time to collision with the predicted moving obstacles: 1 / (1 + t), t the first time along
/// the rollout that its footprint comes within the prediction's comfort distance of a predicted
/// disc (Rollout::time_to_conflict_s; 0 when it never does, and for every rollout without
/// tracks). Prefers the arcs that put off a conflict, or avoid it. Contact itself is Vd's and
/// the clearance critic's business: a predicted contact is in the rollout's clearance.
class TimeToCollisionCritic : public Critic {
 public:
  std::string_view name() const override { return "time_to_collision"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
