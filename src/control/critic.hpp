#pragma once
/// One scoring term of the Dynamic Window Approach (after Nav2 DWB's critics): Prepare() once
/// per control cycle, Score() each candidate rollout (a cost: lower is better; nullopt vetoes
/// it). The planner normalises each critic's costs over the candidate set to [0, 1] before
/// weighting, so that the weights mean what they say (Fox et al.'s normalisation; DWB sums raw
/// scores in mixed units).
///
/// Critics are registered by name in control/critic_registry.cpp, one line each
/// (docs/extending.md): the scenario names them (`planner.dwa: {heading: 0.3, ...}` for the
/// paper's four, `planner.critics: [{name, weight, min_span}]` for any list), the DWA builds
/// them from CriticTable() and tallies its vetoes under their names.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/rollout.hpp"
#include "core/geometry.hpp"

namespace navbed::control {

/// What the critics may look at in one cycle.
struct CriticContext {
  Pose2 pose;                     ///< the robot now, world frame
  Vec2 guide_point_m;             ///< what the robot heads for (LocalPlanInput)
  std::vector<Vec2> path_m;       ///< the global path ahead, world frame (may be empty)
  double max_speed_mps = 1.0;
  double clearance_horizon_m = 2.0;  ///< clearances beyond this count as this (saturation)
};

/// Where a rollout ends (the robot's pose for an empty one): what heading and path score.
inline const Pose2& RolloutEnd(const Rollout& rollout, const CriticContext& context) {
  return rollout.poses.empty() ? context.pose : rollout.poses.back();
}

class Critic {
 public:
  virtual ~Critic() = default;
  virtual std::string_view name() const = 0;
  /// Once per control cycle, before any Score() of that cycle.
  virtual void Prepare(const CriticContext&) {}
  virtual std::optional<double> Score(const Rollout& rollout, const CriticContext& context) const = 0;
};

/// When a critic may veto a rollout (the conformance test holds every critic to it).
enum class VetoRule {
  kNever,      ///< always a finite cost
  kOnContact,  ///< nullopt exactly when the rollout's footprint touches (min_clearance_m <= 0)
};

/// One registered critic.
struct CriticInfo {
  std::string_view name;
  /// Its weight in the paper's evaluation (0 for a critic the paper does not have): what
  /// `planner.dwa` and DwaConfig default to.
  double paper_weight;
  /// The smallest span its costs are normalised over (NormaliseCosts), in its cost's unit: a
  /// spread below it is noise, not preference. Without it, a window spanning 7 mm of
  /// clearance weighs those 7 mm like the whole speed range, and a robot at rest prefers to
  /// stay at rest.
  double min_span;
  VetoRule veto;
  std::unique_ptr<Critic> (*make)();
};

/// Every registered critic, in the order the DWA sums them by default.
const std::vector<CriticInfo>& CriticTable();
/// The entry named `name`, or nullptr.
const CriticInfo* FindCritic(std::string_view name);
/// The registered names, in table order.
std::vector<std::string> CriticNames();

/// A critic as a DWA uses it: which, how much it weighs, its normalisation span.
struct CriticEntry {
  std::string name;
  double weight = 0.0;
  double min_span = 0.0;
};

/// The paper's evaluation: every registered critic with a paper weight, at that weight.
std::vector<CriticEntry> PaperCritics();

}  // namespace navbed::control
