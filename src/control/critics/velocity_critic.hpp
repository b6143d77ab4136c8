#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Velocity (vel(v, w)): prefers speed, cost max_speed - v.
class VelocityCritic : public Critic {
 public:
  std::string_view name() const override { return "velocity"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
