#include "crowd/social_force.hpp"

#include <cmath>

namespace navbed::crowd {

Vec2 SocialForceModel::Repulsion(const AgentView& self, const Disc& other) const {
  const Vec2 away = self.disc.p_m - other.p_m;
  const double distance = away.norm();
  const double gap = distance - self.disc.radius_m - other.radius_m;
  if (gap > config_.cutoff_m || distance == 0.0) return Vec2::Zero();
  const Vec2 n = away / distance;
  const double magnitude =
      config_.agent_strength_m2ps2 / config_.agent_range_m * std::exp(-gap / config_.agent_range_m);
  // Out of sight: the other is behind more than the half-angle off the agent's heading (its
  // preferred direction when it stands still).
  const Vec2 heading = self.disc.v_mps.squaredNorm() > 1e-12 ? self.disc.v_mps : self.preferred_mps;
  double weight = 1.0;
  if (heading.squaredNorm() > 1e-12 && (-n).dot(heading.normalized()) < cos_sight_) {
    weight = config_.out_of_sight_weight;
  }
  return weight * magnitude * n;
}

Vec2 SocialForceModel::Acceleration(std::size_t k, const CrowdView& crowd) const {
  const std::vector<AgentView>& agents = *crowd.agents;
  const AgentView& self = agents[k];
  Vec2 a = (self.preferred_mps - self.disc.v_mps) / config_.relaxation_s;
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (j != k) a += Repulsion(self, agents[j].disc);
  }
  if (crowd.robot) a += Repulsion(self, *crowd.robot);
  for (const NearObstacle& wall :
       crowd.obstacles->Near(self.disc.p_m, config_.cutoff_m + self.disc.radius_m)) {
    const Vec2 away = self.disc.p_m - wall.nearest_m;
    if (wall.distance_m == 0.0) continue;  // inside (never, with the hard walls): no normal
    const double gap = wall.distance_m - self.disc.radius_m;
    a += config_.wall_strength_m2ps2 / config_.wall_range_m *
         std::exp(-gap / config_.wall_range_m) * (away / wall.distance_m);
  }
  return a;
}

Vec2 SocialForceModel::Velocity(std::size_t k, const CrowdView& crowd, double dt_s) {
  const AgentView& self = (*crowd.agents)[k];
  Vec2 v = self.disc.v_mps + dt_s * Acceleration(k, crowd);
  const double top = config_.max_speed_factor * self.preferred_speed_mps;
  if (v.norm() > top) v *= top / v.norm();
  const std::vector<HalfPlane> walls =
      WallPlanes(self.disc, *crowd.obstacles, self.disc.radius_m + top * dt_s + 0.1, dt_s);
  return SolveVelocity(walls, walls.size(), top, v);
}

}  // namespace navbed::crowd
