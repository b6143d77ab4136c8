#include "episode/social_metrics.hpp"

#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace navbed::episode {

SocialMetrics::SocialMetrics(double robot_radius_m, Vec2 goal_m, double dt_s,
                             std::unique_ptr<crowd::Crowd> shadow)
    : robot_radius_m_(robot_radius_m), dt_s_(dt_s), goal_m_(goal_m), shadow_(std::move(shadow)) {}

void SocialMetrics::Arrivals(double t_s, const crowd::Crowd& crowd,
                             std::vector<std::optional<double>>& at) {
  at.resize(crowd.agents().size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (!at[k] && crowd.agents()[k].arrived) at[k] = t_s;
  }
}

void SocialMetrics::OnPhysicsStep(double t_s, const Pose2& robot, const crowd::Crowd& crowd) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const crowd::AgentState& a : crowd.agents()) {
    nearest = std::min(nearest, (a.disc.p_m - robot.p_m).norm() - a.disc.radius_m - robot_radius_m_);
  }
  min_distance_ = std::min(min_distance_, nearest);
  const bool personal = nearest < kPersonalSpaceM, discomfort = nearest < kDiscomfortM;
  personal_entries_ += personal && !in_personal_;
  discomfort_entries_ += discomfort && !in_discomfort_;
  in_personal_ = personal;
  in_discomfort_ = discomfort;
  personal_s_ += personal ? dt_s_ : 0.0;
  discomfort_s_ += discomfort ? dt_s_ : 0.0;
  const Vec2 to_goal = goal_m_ - robot.p_m;
  if (to_goal.norm() > 1e-9) {
    irregularity_ += std::abs(AngleDifference(robot.yaw_rad, std::atan2(to_goal.y(), to_goal.x()))) * dt_s_;
  }
  time_ += dt_s_;
  Arrivals(t_s, crowd, arrived_);
  if (shadow_) {
    shadow_->Step(dt_s_, std::nullopt);
    Arrivals(t_s, *shadow_, shadow_arrived_);
  }
}

SocialResult SocialMetrics::Finish(double t_s, const std::vector<std::pair<int, bool>>& collisions) const {
  SocialResult r;
  for (const auto& [agent, at_fault] : collisions) {
    if (agent < 0) continue;
    ++r.person_collisions;
    r.person_collisions_at_fault += at_fault;
  }
  r.min_person_distance_m = std::isfinite(min_distance_) ? min_distance_ : 0.0;
  r.personal_space_s = personal_s_;
  r.personal_space_intrusions = personal_entries_;
  r.discomfort_s = discomfort_s_;
  r.discomfort_intrusions = discomfort_entries_;
  r.path_irregularity_rad = time_ > 0.0 ? irregularity_ / time_ : 0.0;
  double delay = 0.0;
  int counted = 0;
  for (std::size_t k = 0; k < shadow_arrived_.size(); ++k) {
    if (!shadow_arrived_[k]) continue;
    const double with = k < arrived_.size() && arrived_[k] ? *arrived_[k] : t_s;
    delay += with - *shadow_arrived_[k];
    ++counted;
  }
  r.agent_delay_s = counted > 0 ? delay / counted : 0.0;
  return r;
}

}  // namespace navbed::episode
