#pragma once
/// The social force model (Helbing and Molnar, "Social force model for pedestrian dynamics",
/// Phys. Rev. E 51, 1995), in its circular form: an agent relaxes towards its preferred
/// velocity in `relaxation_s`, is repelled by each other agent (and the robot, when it sees it)
/// with acceleration (V0 / sigma) exp(-gap / sigma) along the line between them, weighted
/// `out_of_sight_weight` when the other is more than `sight_half_angle_rad` off its heading,
/// and by each wall with (U0 / R) exp(-gap / R) along the wall's normal (gaps between the
/// discs' and the walls' surfaces, from the exact rectangles of static_obstacles.hpp). The
/// paper's values: V0 = 2.1 m^2/s^2, sigma = 0.3 m, U0 = 10 m^2/s^2, R = 0.2 m, tau = 0.5 s,
/// 2 phi = 200 degrees, c = 0.5; speed capped at 1.3 x the preferred speed. A force model lets
/// a fast agent overshoot; walls are therefore also hard: the velocity is projected onto the
/// wall half-planes of model.hpp (WallPlanes) after the forces, so an agent never enters a wall.

#include <cmath>

#include "crowd/model.hpp"

namespace navbed::crowd {

struct SocialForceConfig {
  double relaxation_s = 0.5;
  double agent_strength_m2ps2 = 2.1;  ///< V0
  double agent_range_m = 0.3;         ///< sigma
  double wall_strength_m2ps2 = 10.0;  ///< U0
  double wall_range_m = 0.2;          ///< R
  double sight_half_angle_rad = 100.0 * 3.14159265358979323846 / 180.0;
  double out_of_sight_weight = 0.5;
  double max_speed_factor = 1.3;
  double cutoff_m = 3.0;  ///< agents and walls farther than this (gap) exert nothing
};

class SocialForceModel : public CrowdModel {
 public:
  explicit SocialForceModel(SocialForceConfig config = {})
      : config_(config), cos_sight_(std::cos(config.sight_half_angle_rad)) {}
  std::string_view name() const override { return "social_force"; }
  Vec2 Velocity(std::size_t k, const CrowdView& crowd, double dt_s) override;
  /// The acceleration on agent `k` (exposed for tests).
  Vec2 Acceleration(std::size_t k, const CrowdView& crowd) const;

 private:
  Vec2 Repulsion(const AgentView& self, const Disc& other) const;
  SocialForceConfig config_;
  double cos_sight_;  ///< of config_.sight_half_angle_rad, once
};

}  // namespace navbed::crowd
