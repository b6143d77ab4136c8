#include "control/dwa_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/rolling_window.hpp"
#include "core/check.hpp"

namespace navbed::control {

std::vector<CriticEntry> TraditionalCritics(const std::vector<CriticEntry>& critics) {
  const auto rest_of = [](const std::vector<CriticEntry>& list) {
    double rest = 0.0;
    for (const CriticEntry& c : list) rest += c.name == "path" ? 0.0 : c.weight;
    return rest;
  };
  std::vector<CriticEntry> out = rest_of(critics) > 0.0 ? critics : PaperCritics();
  const double rest = rest_of(out);
  for (CriticEntry& c : out) c.weight = c.name == "path" ? 0.0 : c.weight / rest;
  return out;
}

namespace {

/// The smallest of the live candidates' costs costs[k * stride] and the span they are
/// normalised over (NormaliseCosts); `costs` strided so that a critic's column of the
/// candidate-major table needs no copy.
struct CostScale {
  double lo = 0.0, span = 0.0;
  double Normalised(double cost) const { return span > 0.0 ? (cost - lo) / span : 0.0; }
};
CostScale ScaleOf(const double* costs, std::size_t stride, const std::vector<bool>& alive,
                  double min_span) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < alive.size(); ++k) {
    if (!alive[k]) continue;
    lo = std::min(lo, costs[k * stride]);
    hi = std::max(hi, costs[k * stride]);
  }
  return CostScale{lo, std::max(hi - lo, min_span)};
}

}  // namespace

std::vector<double> NormaliseCosts(const std::vector<double>& costs, const std::vector<bool>& alive,
                                   double min_span) {
  NAVBED_CHECK(costs.size() == alive.size() && min_span >= 0.0, costs.size(), alive.size(),
               min_span);
  const CostScale scale = ScaleOf(costs.data(), 1, alive, min_span);
  std::vector<double> out(costs.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < costs.size(); ++k) {
    if (alive[k]) out[k] = scale.Normalised(costs[k]);
  }
  return out;
}

namespace {

/// Each critic's costs (candidate-major, `critics.size()` a candidate) normalised over the
/// surviving candidates, then weighted and summed in the critics' order; +inf for the dropped.
std::vector<double> WeightedTotals(const std::vector<double>& costs, const std::vector<bool>& alive,
                                   const std::vector<CriticEntry>& critics) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n_critics = critics.size(), n = alive.size();
  std::vector<double> totals(n, 0.0);
  for (std::size_t c = 0; c < n_critics; ++c) {
    const double* column = costs.data() + c;
    const CostScale scale = ScaleOf(column, n_critics, alive, critics[c].min_span);
    for (std::size_t k = 0; k < n; ++k) {
      totals[k] =
          alive[k] ? totals[k] + critics[c].weight * scale.Normalised(column[k * n_critics]) : kInf;
    }
  }
  if (n_critics == 0) {
    for (std::size_t k = 0; k < n; ++k) totals[k] = alive[k] ? 0.0 : kInf;
  }
  return totals;
}

/// The moving obstacles' Vd. Stopping in time does not help when the obstacle comes to the
/// robot: of the candidates alive only those that meet no predicted disc within the
/// prediction's horizon stay; when none is free of them, those that meet one latest (within one
/// step), putting the contact off as far as the robot can, unless even that comes sooner than
/// the robot could stop (`brake_s`): then none stays and the robot brakes, so that it is at rest,
/// not at fault, when it is hit (passive safety). (Judging a candidate's contact by the later of
/// holding and of braking after one period did worse: 4 % arrivals against 31 % on 40 circle
/// crossings, the braking robot being walked into.) Returns how many it dropped.
int KeepLatestMovingContact(const std::vector<Rollout>& candidates, std::vector<bool>& alive,
                            double step_s, double brake_s) {
  double latest = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (alive[k]) latest = std::max(latest, candidates[k].time_to_moving_contact_s);
  }
  const bool brake = latest < brake_s;
  const double keep_from = std::isinf(latest) ? latest : latest - step_s;
  int dropped = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (alive[k] && (brake || candidates[k].time_to_moving_contact_s < keep_from)) {
      alive[k] = false;
      ++dropped;
    }
  }
  return dropped;
}

}  // namespace

DwaPlanner::DwaPlanner(DwaConfig config, std::string name)
    : config_(std::move(config)), name_(std::move(name)) {
  for (const CriticEntry& entry : config_.critics) {
    const CriticInfo* info = FindCritic(entry.name);
    NAVBED_CHECK(info != nullptr, entry.name);
    critics_.push_back(info->make());
  }
}

DwaResult DwaPlanner::Plan(const Pose2& pose, const Twist2& current, const CriticContext& context,
                           const ClearanceFunction& clearance, double footprint_radius_m,
                           const Prediction* prediction) {
  return PlanWith(pose, current, context, clearance, footprint_radius_m, prediction,
                  config_.limits);
}

template <typename Clearance>
DwaResult DwaPlanner::PlanWith(const Pose2& pose, const Twist2& current,
                               const CriticContext& context, const Clearance& clearance,
                               double footprint_radius_m, const Prediction* prediction,
                               const RobotLimits& limits, std::vector<Rollout>* spare) {
  RolloutConfig rollout_config = config_.rollout;
  if (footprint_radius_m > 0.0) rollout_config.radius_m = footprint_radius_m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n_critics = critics_.size();
  const VelocityWindow window = ReachableWindow(limits, current, config_.window.period_s);
  const std::vector<Twist2> samples = SampleWindow(window, config_.window);
  for (const auto& critic : critics_) critic->Prepare(context);
  DwaResult result;
  result.dropped = {{"wheels", 0}, {"admissible", 0}};
  for (const auto& critic : critics_) result.dropped.emplace_back(std::string(critic->name()), 0);
  result.costs.assign(samples.size() * n_critics, 0.0);
  std::vector<bool> alive(samples.size(), false);
  if (spare) result.candidates = std::move(*spare);
  result.candidates.resize(samples.size());
  const double cos_yaw = std::cos(pose.yaw_rad), sin_yaw = std::sin(pose.yaw_rad);
  std::vector<double> step_w(static_cast<std::size_t>(config_.window.angular_samples),
                             std::numeric_limits<double>::quiet_NaN());
  std::vector<std::pair<double, double>> step_trig(step_w.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Twist2& sample = samples[k];
    Rollout& rollout = result.candidates[k];
    if (!WheelFeasible(sample, current, limits, config_.window.period_s)) {
      ++result.dropped[0].second;
      ResetRollout(rollout);  // not simulated: no poses
      rollout.command = sample;
      continue;
    }
    // The samples repeat the same angular speeds on every linear row: one sincos per column.
    const std::size_t column = k % step_trig.size();
    if (!(step_w[column] == sample.w_radps)) {
      step_w[column] = sample.w_radps;
      step_trig[column] = {std::cos(sample.w_radps * config_.rollout.step_s), std::sin(sample.w_radps * config_.rollout.step_s)};
    }
    const RolloutTrig trig{cos_yaw, sin_yaw, step_trig[column].first, step_trig[column].second};
    SimulateInto(pose, sample, rollout_config, clearance, trig, prediction, rollout);
    // A polygon sweeps when it turns: its admissibility is in time as well.
    bool ok =
        Admissible(sample, rollout.distance_to_collision_m, limits, config_.window.period_s) &&
        (!rollout_config.polygon ||
         AdmissibleInTime(sample, rollout.time_to_collision_s, limits, config_.window.period_s));
    if (!ok) ++result.dropped[1].second;
    for (std::size_t c = 0; c < n_critics && ok; ++c) {
      const std::optional<double> score = critics_[c]->Score(rollout, context);
      if (!score) {
        ++result.dropped[c + 2].second;
        ok = false;
      } else {
        result.costs[k * n_critics + c] = *score;
      }
    }
    alive[k] = ok;
  }
  if (prediction && !prediction->empty()) {
    // The time to stop from the current twist, and the period before braking starts.
    const double brake_s =
        std::abs(current.v_mps) / limits.max_brake_mps2 + config_.window.period_s;
    result.dropped.emplace_back("moving", KeepLatestMovingContact(result.candidates, alive,
                                                                  rollout_config.step_s, brake_s));
  }
  result.totals = WeightedTotals(result.costs, alive, config_.critics);
  double best = kInf;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (result.totals[k] < best) {
      best = result.totals[k];
      result.chosen = static_cast<int>(k);
    }
  }
  if (result.chosen >= 0) {
    result.command = samples[static_cast<std::size_t>(result.chosen)];
    return result;
  }
  // Every candidate dropped: brake along the current arc (same curvature), never speeding up.
  result.braking = true;
  result.command = BrakingCommand(current, limits, config_.window.period_s);
  result.stoppable = CanStop(pose, current, result.command, rollout_config, config_.robot_radius_m,
                             limits, ClearanceFunction(clearance));
  return result;
}

LocalPlan DwaPlanner::Compute(const LocalPlanInput& input) {
  NAVBED_CHECK(input.window != nullptr);
  CriticContext context;
  context.pose = input.pose;
  context.guide_point_m = input.guide_point_m;
  context.path_m = input.path_m;
  context.max_speed_mps = config_.limits.max_speed_mps;
  context.clearance_horizon_m = config_.clearance_horizon_m;
  const RollingWindow& window = *input.window;
  const Prediction prediction(input.obstacles, PredictionFor(input, config_.prediction));
  // Inlined into the rollouts and the polygon's outline bound, where it is called (the paper
  // family 2027x -> 2058x).
  const auto clearance = [&window](const Vec2& p) __attribute__((always_inline)) {
    return window.Clearance(p);
  };
  const RobotLimits limits = LimitsFor(input, config_.limits, config_.window.period_s);
  DwaResult r = PlanWith(input.pose, input.twist, context, clearance, input.footprint_radius_m,
                         &prediction, limits, input.spare_arcs);
  LocalPlan plan;
  plan.command = r.command;
  plan.chosen = r.chosen;
  plan.braking = r.braking;
  if (r.braking) plan.brake_reason = "every sample of the window was dropped";
  plan.stoppable = r.stoppable;
  for (std::size_t k = 0; k < r.candidates.size() && !plan.can_translate; ++k) {
    plan.can_translate = std::isfinite(r.totals[k]) && r.candidates[k].command.v_mps != 0.0;
  }
  plan.arcs = std::move(r.candidates);
  plan.arc_costs = std::move(r.totals);
  plan.rejected = std::move(r.dropped);
  return plan;
}

}  // namespace navbed::control
