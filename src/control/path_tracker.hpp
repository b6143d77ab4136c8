#pragma once
/// Path tracking for the fusion planner: where the robot is along the followed path, which
/// key point it heads for (the paper's key points: advance when within key_point_radius_m of
/// one or past it along the path) and the guide point (the key point, but no farther than
/// lookahead_m along the path). Pure; deterministic.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "planning/smoothing.hpp"

namespace navbed::control {

struct PathTrackerConfig {
  double spacing_m = 0.1;           ///< the path's sample spacing, > 0
  double key_point_radius_m = 0.5;  ///< a key point is reached this close, m
  double lookahead_m = 1.5;         ///< the guide is at most this far along the path, m
};

class PathTracker {
 public:
  explicit PathTracker(PathTrackerConfig config = {}) : config_(config) {}

  /// A new path (sampled every spacing_m) and its key points (the last is the goal); the
  /// robot starts at its beginning.
  void SetPath(std::vector<Vec2> points_m, std::vector<planning::KeyPoint> key_points);
  /// Moves the robot's closest point forwards (at most 200 samples a cycle), advances the key
  /// point (calling `on_key_point` with each index passed) and places the guide.
  void Update(const Pose2& pose, const std::function<void(std::size_t)>& on_key_point);

  const std::vector<Vec2>& path_m() const { return path_m_; }
  const std::vector<planning::KeyPoint>& key_points() const { return key_points_; }
  std::size_t next_key_point() const { return next_key_; }
  std::size_t closest() const { return closest_; }
  const Vec2& guide_point_m() const { return guide_m_; }
  /// A guide of the caller's own (until the next Update): GuideInSight() returns it as it is.
  void set_guide_point_m(const Vec2& p_m) {
    guide_m_ = p_m;
    guide_end_ = 0;
  }
  /// The guide as seen from `from_m`: the guide itself when `in_sight(from_m, guide)` holds (a
  /// straight line clear for the robot, say), else the farthest path sample between the robot's
  /// closest point and the guide that is in sight, else the guide. A key point past a corner
  /// (an arc's midpoint) can hide behind it: heading for it then turns the robot against the
  /// corner while the path critic pulls it along the path, and the two can hold it at rest.
  /// With `ahead_m`, no farther than that along the path from the closest point (the path
  /// sample there stands for a guide beyond it). With `max_deviation_m`, a point counts only
  /// when the path from the closest point to it keeps within that of the straight line to it
  /// (a guide in sight across a bend turns the robot off the path it must follow: the same
  /// pull between the heading and path critics). At most one test per path sample; the
  /// deviation costs a point-to-segment distance per sample between.
  template <typename InSight>
  Vec2 GuideInSight(const Vec2& from_m, const InSight& in_sight,
                    double ahead_m = std::numeric_limits<double>::infinity(),
                    double max_deviation_m = std::numeric_limits<double>::infinity()) const {
    std::size_t end = std::min(guide_end_, path_m_.size());
    if (std::isfinite(ahead_m))
      end = std::min(end, closest_ + 1 + static_cast<std::size_t>(ahead_m / config_.spacing_m));
    const auto follows = [&](std::size_t k, const Vec2& to) {
      if (!std::isfinite(max_deviation_m)) return true;
      const Vec2 d = to - from_m;
      const double length2 = d.squaredNorm();
      for (std::size_t q = closest_; q < k; ++q) {
        const Vec2& p = path_m_[q];
        const double t = length2 > 0.0 ? std::clamp((p - from_m).dot(d) / length2, 0.0, 1.0) : 0.0;
        if ((from_m + t * d - p).norm() > max_deviation_m) return false;
      }
      return true;
    };
    if (end == guide_end_ && follows(end, guide_m_) && in_sight(from_m, guide_m_)) return guide_m_;
    for (std::size_t k = end; k-- > closest_;) {
      if (follows(k, path_m_[k]) && in_sight(from_m, path_m_[k])) return path_m_[k];
    }
    return guide_m_;
  }
  /// Length of the path left from the robot's closest point on it, m.
  double remaining_m() const;
  /// remaining_m() plus the distance from `p_m` to that closest point.
  double RemainingFrom(const Vec2& p_m) const;
  /// The path ahead as the local planner sees it: from the closest point, lookahead_m plus 20
  /// samples, every second sample (chords of 2 x 0.1 m stay within a centimetre of arcs of
  /// radius 0.5 m, and the path critic costs half as much), the last always included. Empty
  /// when the path is a single point.
  std::vector<Vec2> PathAhead() const;

 private:
  PathTrackerConfig config_;
  std::vector<Vec2> path_m_;
  std::vector<planning::KeyPoint> key_points_;
  std::size_t closest_ = 0;   ///< index into path_m_ of the robot's closest point
  std::size_t next_key_ = 0;  ///< index into key_points_
  Vec2 guide_m_ = Vec2::Zero();
  std::size_t guide_end_ = 0;  ///< one past the path sample at (or just before) the guide
};

}  // namespace navbed::control
