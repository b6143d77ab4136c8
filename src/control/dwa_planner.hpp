#pragma once
/// The Dynamic Window Approach with the paper's improved evaluation (its equation 5):
///   G(v, w) = a heading + b velocity + s path + d clearance,   a, b, s, d = 0.3, 0.2, 0.3, 0.2,
/// as costs (lower is better), each critic's cost normalised to [0, 1] over the candidates that
/// survive (min-max, with a floor on the span: NormaliseCosts), so the weights mean what they say. The traditional three-term DWA is the
/// same with the path weight 0 (DwaWeights::Traditional()). Every sample of the window is
/// rolled out; a sample that could not stop before the obstacle its rollout meets (Vd) or that
/// a critic vetoes is dropped and counted. When every sample is dropped the robot brakes along
/// its current arc, never accelerating. Deterministic: ties go to the first sample (lowest v,
/// then lowest w). Cost: samples x horizon / step clearance queries.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "control/critics/clearance_critic.hpp"
#include "control/critics/heading_critic.hpp"
#include "control/critics/path_critic.hpp"
#include "control/critics/velocity_critic.hpp"
#include "control/dynamic_window.hpp"
#include "control/rollout.hpp"

namespace navbed::control {

struct DwaWeights {
  double heading = 0.3;
  double velocity = 0.2;
  double path = 0.3;
  double clearance = 0.2;
  /// Heading, velocity and clearance only, as the paper's "traditional DWA" (weights of the
  /// same proportions: 0.3 / 0.2 / 0.2, renormalised).
  static DwaWeights Traditional() { return DwaWeights{0.3 / 0.7, 0.2 / 0.7, 0.0, 0.2 / 0.7}; }
};

/// The smallest span each critic's costs are normalised over (see NormaliseCosts): a spread
/// below it is noise, not preference. Without it, a window spanning 7 mm of clearance weighs
/// those 7 mm like the whole speed range, and a robot at rest prefers to stay at rest.
struct CriticSpans {
  double heading_rad = 0.1;
  double velocity_mps = 0.1;
  double path_m = 0.1;
  double clearance_m = 0.1;
};

struct DwaConfig {
  RobotLimits limits;
  DynamicWindowConfig window;
  RolloutConfig rollout;
  DwaWeights weights;
  CriticSpans spans;
  /// The robot's own radius, for `stoppable` (can the robot itself stop before the obstacle?);
  /// rollout.radius_m may add a margin to it. 0: rollout.radius_m.
  double robot_radius_m = 0.0;
};

/// One critic's costs normalised over the candidates still alive: (c - lo) / max(hi - lo,
/// min_span), lo and hi their smallest and largest costs, so the best is 0 and the worst 1
/// (less when the spread is below min_span). Dead candidates get +inf.
std::vector<double> NormaliseCosts(const std::vector<double>& costs, const std::vector<bool>& alive,
                                   double min_span);

struct DwaResult {
  Twist2 command;                   ///< what to send to the wheels
  int chosen = -1;                  ///< index into candidates; -1 when braking
  bool braking = false;             ///< every candidate was dropped
  /// Whether the robot (its own radius, not the footprint's margin) can still stop before the
  /// obstacle its current arc meets. False only when every sample was dropped and braking
  /// could not avoid it: the "non-stoppable cycle" the episode counts.
  bool stoppable = true;
  std::vector<Rollout> candidates;
  std::vector<double> totals;       ///< weighted normalised cost per candidate (inf: dropped)
  /// Raw cost per candidate and critic (heading, velocity, path, clearance; 0 where dropped).
  std::vector<std::array<double, 4>> costs;
  /// Candidates dropped per reason: "wheels" (WheelFeasible; such candidates have no poses),
  /// "admissible" (Vd) or a critic's name.
  std::vector<std::pair<std::string, int>> dropped;
};

class DwaPlanner {
 public:
  explicit DwaPlanner(DwaConfig config);
  /// One control cycle from the robot's pose and twist; `footprint_radius_m` > 0 replaces the
  /// rollouts' radius for this cycle.
  DwaResult Plan(const Pose2& pose, const Twist2& current, const CriticContext& context,
                 const ClearanceFunction& clearance, double footprint_radius_m = 0.0);
  const DwaConfig& config() const { return config_; }

 private:
  DwaConfig config_;
  HeadingCritic heading_;
  VelocityCritic velocity_;
  PathCritic path_;
  ClearanceCritic clearance_;
};

}  // namespace navbed::control
