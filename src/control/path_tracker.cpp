#include "control/path_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::control {

void PathTracker::SetPath(std::vector<Vec2> points_m, std::vector<planning::KeyPoint> key_points) {
  path_m_ = std::move(points_m);
  key_points_ = std::move(key_points);
  closest_ = 0;
  next_key_ = 0;
}

double PathTracker::remaining_m() const {
  if (path_m_.empty()) return 0.0;
  return config_.spacing_m *
         static_cast<double>(path_m_.size() - 1 - std::min(closest_, path_m_.size() - 1));
}

double PathTracker::RemainingFrom(const Vec2& p_m) const {
  return remaining_m() + (path_m_[closest_] - p_m).norm();
}

void PathTracker::Update(const Pose2& pose, const std::function<void(std::size_t)>& on_key_point) {
  // Where the robot is along the path: the closest sample, searched forwards.
  for (std::size_t k = closest_; k < path_m_.size() && k < closest_ + 200; ++k) {
    if ((path_m_[k] - pose.p_m).norm() < (path_m_[closest_] - pose.p_m).norm()) closest_ = k;
  }
  const double s_here = config_.spacing_m * static_cast<double>(closest_);
  while (next_key_ + 1 < key_points_.size() &&
         ((key_points_[next_key_].p_m - pose.p_m).norm() < config_.key_point_radius_m ||
          s_here >= key_points_[next_key_].s_m)) {
    on_key_point(next_key_);
    ++next_key_;
  }
  const planning::KeyPoint& key = key_points_[next_key_];
  if (key.s_m <= s_here + config_.lookahead_m || path_m_.size() == 1) {
    guide_m_ = key.p_m;
    guide_end_ = static_cast<std::size_t>(std::floor(key.s_m / config_.spacing_m)) + 1;
  } else {
    const auto ahead =
        static_cast<std::size_t>(std::lround((s_here + config_.lookahead_m) / config_.spacing_m));
    guide_end_ = std::min(ahead, path_m_.size() - 1) + 1;
    guide_m_ = path_m_[guide_end_ - 1];
  }
}

std::vector<Vec2> PathTracker::PathAhead() const {
  std::vector<Vec2> ahead;
  if (path_m_.size() <= 1) return ahead;
  const std::size_t span =
      static_cast<std::size_t>(std::ceil(config_.lookahead_m / config_.spacing_m)) + 20;
  const std::size_t end = std::min(path_m_.size(), closest_ + span);
  for (std::size_t k = closest_; k < end; k += 2) ahead.push_back(path_m_[k]);
  if ((end - 1 - closest_) % 2 != 0) ahead.push_back(path_m_[end - 1]);
  return ahead;
}

}  // namespace navbed::control
