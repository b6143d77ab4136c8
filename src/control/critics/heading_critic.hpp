#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Heading (the paper's heading(v, w)): the angle between the rollout's final heading and the
/// direction from its end to the guide point, in [0, pi].
class HeadingCritic : public Critic {
 public:
  std::string_view name() const override { return "heading"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
