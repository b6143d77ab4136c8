#pragma once
#include <utility>
#include <vector>

#include "control/critic.hpp"

namespace navbed::control {

/// Path (the paper's added path(v, w)): the distance from the rollout's end to the nearest
/// point of the global path's polyline; 0 when there is no path.
///
/// Every rollout ends near the robot, and a segment d from the robot is at least d - r from a
/// point r from it: Prepare() orders the segments by their distance from the robot, and Score()
/// reads them in that order until no farther one can be nearer (a 1e-9 m guard against
/// rounding), so a path of hundreds of points costs a few segments a rollout. The minimum is
/// the same to the bit as over every segment (without a Prepare() for this pose and path, it
/// is taken over every segment).
class PathCritic : public Critic {
 public:
  std::string_view name() const override { return "path"; }
  void Prepare(const CriticContext& context) override;
  std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const override;

 private:
  /// (distance from the prepared pose, index of the segment's first point), nearest first.
  std::vector<std::pair<double, std::size_t>> segments_;
  Vec2 prepared_at_m_ = Vec2::Zero();
  const std::vector<Vec2>* prepared_path_ = nullptr;
  std::size_t prepared_size_ = 0;
};

}  // namespace navbed::control
