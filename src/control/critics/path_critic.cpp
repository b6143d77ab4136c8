#include "control/critics/path_critic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navbed::control {

void PathCritic::Prepare(const CriticContext& context) {
  const std::vector<Vec2>& path = context.path_m;
  segments_.clear();
  for (std::size_t k = 1; k < path.size(); ++k) {
    segments_.emplace_back(PointSegmentDistance(context.pose.p_m, path[k - 1], path[k]), k - 1);
  }
  std::sort(segments_.begin(), segments_.end());
  prepared_at_m_ = context.pose.p_m;
  prepared_path_ = &path;
  prepared_size_ = path.size();
}

std::optional<double> PathCritic::Score(const Rollout& rollout, const CriticContext& context) const {
  const std::vector<Vec2>& path = context.path_m;
  if (path.empty()) return 0.0;
  const Vec2& p = RolloutEnd(rollout, context).p_m;
  if (path.size() == 1) return (p - path[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  const bool prepared = prepared_path_ == &path && prepared_size_ == path.size() &&
                        prepared_at_m_ == context.pose.p_m;
  if (!prepared) {
    for (std::size_t k = 1; k < path.size(); ++k)
      best = std::min(best, PointSegmentDistance(p, path[k - 1], path[k]));
    return best;
  }
  const double from_robot = (p - prepared_at_m_).norm();
  for (const auto& [distance, k] : segments_) {
    if (distance - from_robot > best + 1e-9) break;  // this one and every later one are farther
    best = std::min(best, PointSegmentDistance(p, path[k], path[k + 1]));
  }
  return best;
}

}  // namespace navbed::control
