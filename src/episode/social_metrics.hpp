#pragma once
/// The crowd-navigation metrics of an episode with pedestrians (CrowdNav, SocNavBench), per
/// physics step on the ground truth: the distance between the robot's disc (its circumscribed
/// radius) and each agent's, its minimum, the time and the number of entries below the
/// personal-space distance (0.5 m) and below CrowdNav's discomfort distance (0.2 m); path
/// irregularity (the time-mean of |heading - bearing to the goal|, Guzzi et al. 2013); and the
/// agents' delay caused by the robot: a shadow crowd, the same agents without the robot, steps
/// beside the real one (navbed is deterministic, so it is exactly the episode without the
/// robot), and each agent's arrival time in the real crowd (or the episode's end) is compared
/// with the shadow's. Agents that do not see the robot are not delayed by it: no shadow then.

#include <memory>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "crowd/crowd.hpp"

namespace navbed::episode {

inline constexpr double kPersonalSpaceM = 0.5;
inline constexpr double kDiscomfortM = 0.2;

/// The fields an episode with a crowd adds to its result (EpisodeResult::social).
struct SocialResult {
  int person_collisions = 0;           ///< collisions with an agent
  int person_collisions_at_fault = 0;  ///< ... where the robot moved into it
  double min_person_distance_m = 0.0;  ///< surface to surface, every physics step
  double personal_space_s = 0.0;       ///< time under kPersonalSpaceM of some agent
  int personal_space_intrusions = 0;   ///< entries into it
  double discomfort_s = 0.0;           ///< time under kDiscomfortM
  int discomfort_intrusions = 0;
  double path_irregularity_rad = 0.0;
  /// Mean over the agents that arrive without the robot within the episode of (arrival with
  /// the robot, or the episode's end) - (arrival without), s; 0 when the agents do not see it.
  double agent_delay_s = 0.0;
};

class SocialMetrics {
 public:
  /// `shadow`: the same crowd to be stepped without the robot (null: the agents do not see it).
  SocialMetrics(double robot_radius_m, Vec2 goal_m, double dt_s, std::unique_ptr<crowd::Crowd> shadow);
  /// After each physics step.
  void OnPhysicsStep(double t_s, const Pose2& robot, const crowd::Crowd& crowd);
  /// The result; `collisions`: each collision's agent (-1: not an agent) and fault.
  SocialResult Finish(double t_s, const std::vector<std::pair<int, bool>>& collisions) const;

 private:
  static void Arrivals(double t_s, const crowd::Crowd& crowd, std::vector<std::optional<double>>& at);
  double robot_radius_m_, dt_s_;
  Vec2 goal_m_;
  std::unique_ptr<crowd::Crowd> shadow_;
  double min_distance_ = std::numeric_limits<double>::infinity();
  double personal_s_ = 0.0, discomfort_s_ = 0.0, irregularity_ = 0.0, time_ = 0.0;
  int personal_entries_ = 0, discomfort_entries_ = 0;
  bool in_personal_ = false, in_discomfort_ = false;
  std::vector<std::optional<double>> arrived_, shadow_arrived_;
};

}  // namespace navbed::episode
