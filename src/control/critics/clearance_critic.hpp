#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Clearance (dist(v, w)): vetoes a rollout whose footprint touches an obstacle; otherwise the
/// cost is horizon - min(clearance, horizon), preferring room.
class ClearanceCritic : public Critic {
 public:
  std::string_view name() const override { return "clearance"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
