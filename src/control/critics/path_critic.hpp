#pragma once
#include "control/critic.hpp"

namespace navbed::control {

/// Path (the paper's added path(v, w)): the distance from the rollout's end to the nearest
/// point of the global path's polyline; 0 when there is no path.
class PathCritic : public Critic {
 public:
  std::string_view name() const override { return "path"; }
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;
};

}  // namespace navbed::control
