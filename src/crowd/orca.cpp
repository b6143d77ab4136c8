#include "crowd/orca.hpp"

#include <algorithm>
#include <cmath>

namespace navbed::crowd {

HalfPlane OrcaPlane(const Disc& a, const Disc& b, double time_horizon_s, double dt_s,
                    double responsibility, double margin_m) {
  const Vec2 p = b.p_m - a.p_m;      // relative position
  const Vec2 v = a.v_mps - b.v_mps;  // relative velocity
  const double r = a.radius_m + b.radius_m + margin_m;
  const double distance_sq = p.squaredNorm();
  HalfPlane plane;
  Vec2 u;
  if (distance_sq > r * r) {
    // The velocity obstacle: the cone of the disc of radius r around p, cut off by the disc of
    // radius r / tau around p / tau. w: from the cut-off centre to v.
    const Vec2 w = v - p / time_horizon_s;
    const double w_sq = w.squaredNorm();
    const double along = w.dot(p);
    if (along < 0.0 && along * along > r * r * w_sq) {  // nearest the cut-off circle
      const double w_length = std::sqrt(w_sq);
      const Vec2 unit = w / w_length;
      plane.direction = Vec2(unit.y(), -unit.x());
      u = (r / time_horizon_s - w_length) * unit;
    } else {  // nearest one of the legs
      const double leg = std::sqrt(distance_sq - r * r);
      if (Det(p, w) > 0.0) {  // the left leg
        plane.direction = Vec2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / distance_sq;
      } else {  // the right leg
        plane.direction = -Vec2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / distance_sq;
      }
      u = v.dot(plane.direction) * plane.direction - v;
    }
  } else {  // overlapping: leave within one step
    const Vec2 w = v - p / dt_s;
    const double w_length = w.norm();
    const Vec2 unit = w_length > 0.0 ? Vec2(w / w_length) : Vec2(-p.normalized());
    plane.direction = Vec2(unit.y(), -unit.x());
    u = (r / dt_s - w_length) * unit;
  }
  plane.point = a.v_mps + responsibility * u;
  return plane;
}

Vec2 OrcaModel::Velocity(std::size_t k, const CrowdView& crowd, double dt_s) {
  const std::vector<AgentView>& agents = *crowd.agents;
  const AgentView& self = agents[k];
  const double wall_range =
      config_.obstacle_time_horizon_s * self.max_speed_mps + self.disc.radius_m;
  std::vector<HalfPlane> planes = WallPlanes(self.disc, *crowd.obstacles, wall_range,
                                             std::max(config_.obstacle_time_horizon_s, dt_s));
  const std::size_t hard = planes.size();
  // The nearest neighbours first (ties by index): which ones are kept does not depend on order
  // of discovery.
  std::vector<std::pair<double, std::size_t>> near;
  const double reach_sq = config_.neighbour_distance_m * config_.neighbour_distance_m;
  for (std::size_t j = 0; j < agents.size(); ++j) {
    const double d_sq = (agents[j].disc.p_m - self.disc.p_m).squaredNorm();
    if (j != k && d_sq < reach_sq) near.emplace_back(d_sq, j);
  }
  std::sort(near.begin(), near.end());
  if (near.size() > static_cast<std::size_t>(config_.max_neighbours))
    near.resize(config_.max_neighbours);
  for (const auto& [d_sq, j] : near) {
    planes.push_back(OrcaPlane(self.disc, agents[j].disc, config_.time_horizon_s, dt_s,
                               config_.responsibility, config_.safety_margin_m));
  }
  if (crowd.robot && (crowd.robot->p_m - self.disc.p_m).squaredNorm() < reach_sq) {
    planes.push_back(OrcaPlane(self.disc, *crowd.robot, config_.time_horizon_s, dt_s,
                               config_.responsibility, config_.safety_margin_m));
  }
  return SolveVelocity(planes, hard, self.max_speed_mps, self.preferred_mps);
}

}  // namespace navbed::crowd
