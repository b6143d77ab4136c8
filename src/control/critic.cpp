#include "control/critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace navbed::control {
namespace {

const Pose2& End(const Rollout& rollout, const CriticContext& context) {
  return rollout.poses.empty() ? context.pose : rollout.poses.back();
}


}  // namespace

std::optional<double> HeadingCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  const Pose2& end = End(rollout, context);
  const Vec2 to_guide = context.guide_point_m - end.p_m;
  if (to_guide.norm() < 1e-9) return 0.0;
  return std::abs(AngleDifference(std::atan2(to_guide.y(), to_guide.x()), end.yaw_rad));
}

std::optional<double> VelocityCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  return context.max_speed_mps - rollout.command.v_mps;
}

std::optional<double> PathCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  if (context.path_m.empty()) return 0.0;
  const Vec2& p = End(rollout, context).p_m;
  if (context.path_m.size() == 1) return (p - context.path_m[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < context.path_m.size(); ++k) {
    best = std::min(best, PointSegmentDistance(p, context.path_m[k - 1], context.path_m[k]));
  }
  return best;
}

std::optional<double> ClearanceCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  if (rollout.min_clearance_m <= 0.0) return std::nullopt;
  return context.clearance_horizon_m - std::min(rollout.min_clearance_m, context.clearance_horizon_m);
}

}  // namespace navbed::control
