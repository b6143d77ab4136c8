#pragma once
/// The Dynamic Window Approach with the paper's improved evaluation (its equation 5):
///   G(v, w) = a heading + b velocity + s path + d clearance,   a, b, s, d = 0.3, 0.2, 0.3, 0.2,
/// as costs (lower is better), each critic's cost normalised to [0, 1] over the candidates that
/// survive (min-max, with a floor on the span: NormaliseCosts), so the weights mean what they
/// say. The critics are a list by name (control/critic.hpp's registry); the traditional
/// three-term DWA is the same list with the path term dropped (TraditionalCritics()). Every
/// sample of the window is rolled out; a sample that could not stop before the obstacle its
/// rollout meets (Vd) or that a critic vetoes is dropped and counted. When every sample is
/// dropped the robot brakes along its current arc, never accelerating. Deterministic: ties go
/// to the first sample (lowest v, then lowest w). Cost: samples x horizon / step clearance
/// queries.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "control/critic.hpp"
#include "control/dynamic_window.hpp"
#include "control/local_planner.hpp"
#include "control/prediction.hpp"
#include "control/rollout.hpp"

namespace navbed::control {

/// The paper's "traditional DWA": `critics` with the path term's weight set to 0 and the rest
/// rescaled to sum to 1 (0.3 / 0.2 / 0.2 become 0.3 / 0.7, 0.2 / 0.7, 0.2 / 0.7). When nothing
/// else has a weight, the paper's three, rescaled alike.
std::vector<CriticEntry> TraditionalCritics(const std::vector<CriticEntry>& critics);

struct DwaConfig {
  RobotLimits limits;
  DynamicWindowConfig window;
  RolloutConfig rollout;
  /// The evaluation, summed in this order (the paper's four by default).
  std::vector<CriticEntry> critics = PaperCritics();
  /// Clearances beyond this count as this for the clearance critic, m (CriticContext).
  double clearance_horizon_m = 2.0;
  /// The robot's own radius, for `stoppable` (can the robot itself stop before the obstacle?);
  /// rollout.radius_m may add a margin to it. 0: rollout.radius_m.
  double robot_radius_m = 0.0;
  /// How the tracked obstacles (LocalPlanInput::obstacles) are predicted along the rollouts.
  PredictionConfig prediction;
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
  /// Raw cost per candidate and critic, candidate-major: costs[k * critics + c] (the order of
  /// DwaConfig::critics; 0 where dropped).
  std::vector<double> costs;
  /// Candidates dropped per reason: "wheels" (WheelFeasible; such candidates have no poses),
  /// "admissible" (Vd), a critic's name, and with tracked obstacles "moving" (last: the
  /// moving obstacles' Vd, KeepLatestMovingContact in dwa_planner.cpp).
  std::vector<std::pair<std::string, int>> dropped;
  /// The raw cost of candidate `k` under critic `c`.
  double Cost(std::size_t k, std::size_t c) const {
    return costs[k * (costs.size() / candidates.size()) + c];
  }
};

class DwaPlanner : public LocalPlanner {
 public:
  explicit DwaPlanner(DwaConfig config, std::string name = "dwa");
  /// One control cycle from the robot's pose and twist; `footprint_radius_m` > 0 replaces the
  /// rollouts' radius for this cycle.
  DwaResult Plan(const Pose2& pose, const Twist2& current, const CriticContext& context,
                 const ClearanceFunction& clearance, double footprint_radius_m = 0.0,
                 const Prediction* prediction = nullptr);
  const DwaConfig& config() const { return config_; }

  std::string_view name() const override { return name_; }
  LocalPlan Compute(const LocalPlanInput& input) override;
  double clearance_reach_m() const override { return config_.clearance_horizon_m; }
  bool memoryless() const override { return true; }

 private:
  /// Plan with any callable clearance (Compute passes the rolling window's, inlined);
  /// `spare`, if any: rollouts whose memory the candidates reuse (taken).
  template <typename Clearance>
  DwaResult PlanWith(const Pose2& pose, const Twist2& current, const CriticContext& context,
                     const Clearance& clearance, double footprint_radius_m,
                     const Prediction* prediction, const RobotLimits& limits,
                     std::vector<Rollout>* spare = nullptr);

  DwaConfig config_;
  std::string name_;
  std::vector<std::unique_ptr<Critic>> critics_;  ///< config_.critics, built
};

}  // namespace navbed::control
