#pragma once
/// ORCA, optimal reciprocal collision avoidance (van den Berg, Guy, Lin and Manocha, ISRR
/// 2009), written from the paper: for every neighbour within `neighbour_distance_m` (the
/// nearest `max_neighbours`), the velocity obstacle of the pair truncated at `time_horizon_s`,
/// and the half-plane that takes `responsibility` (1/2: reciprocal) of the smallest change u
/// of the relative velocity that leaves it; the walls as hard half-planes (model.hpp,
/// WallPlanes); the new velocity from the linear program (linear_program.hpp). The robot,
/// when the agents see it, is one more neighbour of responsibility 1/2, as in CrowdNav (whose
/// robot then counts on being avoided halfway). Defaults: CrowdNav's (RVO2's example values).

#include "crowd/model.hpp"

namespace navbed::crowd {

struct OrcaConfig {
  double neighbour_distance_m = 10.0;
  int max_neighbours = 10;
  double time_horizon_s = 5.0;
  double obstacle_time_horizon_s = 5.0;
  /// Walls are looked for within obstacle_time_horizon_s x the top speed plus the radius (RVO2's
  /// range), but no farther than this: a raster map's walls are many small rectangles, and one
  /// 2 m away allows 0.34 m/s towards it under a 5 s horizon, hardly a constraint.
  double max_wall_range_m = 2.0;
  double responsibility = 0.5;  ///< each agent's share of a pairwise avoidance
  /// Added to each pair's combined radius in the half-planes: where the program is infeasible
  /// (dense crowds: the 3-D fallback) or a neighbour is beyond max_neighbours, the pair may
  /// come closer than planned by a little; this keeps that little from being an overlap.
  double safety_margin_m = 0.01;
};

/// The ORCA half-plane of agent `a` against `b` (the velocities a may take), given the step:
/// when the discs already overlap, u undoes the overlap within one step. `margin_m` is added
/// to the combined radius.
HalfPlane OrcaPlane(const Disc& a, const Disc& b, double time_horizon_s, double dt_s,
                    double responsibility, double margin_m = 0.0);

class OrcaModel : public CrowdModel {
 public:
  explicit OrcaModel(OrcaConfig config = {}) : config_(config) {}
  std::string_view name() const override { return "orca"; }
  Vec2 Velocity(std::size_t k, const CrowdView& crowd, double dt_s) override;

 private:
  OrcaConfig config_;
};

}  // namespace navbed::crowd
