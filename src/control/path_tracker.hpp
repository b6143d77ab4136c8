#pragma once
/// Path tracking for the fusion planner: where the robot is along the followed path, which
/// key point it heads for (the paper's key points: advance when within key_point_radius_m of
/// one or past it along the path) and the guide point (the key point, but no farther than
/// lookahead_m along the path). Pure; deterministic.

#include <cstddef>
#include <functional>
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
  void set_guide_point_m(const Vec2& p_m) { guide_m_ = p_m; }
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
};

}  // namespace navbed::control
