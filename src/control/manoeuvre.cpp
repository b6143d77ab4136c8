#include "control/manoeuvre.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <utility>

#include "core/angles.hpp"
#include "core/check.hpp"

namespace navbed::control {
namespace {

/// The nominal speeds a motion is simulated at (its sweep does not depend on them).
constexpr double kSpeedMps = 0.2;
constexpr double kTurnRadps = 1.0;

struct Node {
  Pose2 pose;
  int parent = -1;
  ManoeuvreStep step;  ///< the motion from the parent
};

/// Whether `step` from `from` sweeps the robot (plus `radius_m` - circumscribed) clear.
bool SweepClear(const Pose2& from, const ManoeuvreStep& step, double radius_m,
                const ManoeuvreConfig& config, const ClearanceFunction& clearance) {
  const Twist2 command =
      step.turn ? Twist2{0.0, step.sign * kTurnRadps} : Twist2{step.sign * kSpeedMps, 0.0};
  const double duration_s = step.amount / (step.turn ? kTurnRadps : kSpeedMps);
  const Rollout swept =
      Simulate(from, command, RolloutConfig{duration_s, 0.05, radius_m, config.polygon}, clearance);
  return std::isinf(swept.distance_to_collision_m);
}

Pose2 After(const Pose2& from, const ManoeuvreStep& step) {
  if (step.turn) return Pose2{from.p_m, from.yaw_rad + step.sign * step.amount};
  return Pose2{
      from.p_m + step.sign * step.amount * Vec2(std::cos(from.yaw_rad), std::sin(from.yaw_rad)),
      from.yaw_rad};
}

bool IsGoal(const Pose2& pose, const Vec2& guide_m, const ManoeuvreConfig& config,
            const ClearanceFunction& clearance) {
  if (std::abs(HeadingErrorTo(pose, guide_m)) > config.facing_rad) return false;
  return SweepClear(pose, ManoeuvreStep{false, 1.0, config.free_ahead_m}, config.margin_radius_m,
                    config, clearance);
}

/// The steps from the start to `index`, consecutive motions of one kind and sign merged.
std::vector<ManoeuvreStep> StepsTo(const std::vector<Node>& nodes, int index) {
  std::vector<ManoeuvreStep> reversed;
  for (int k = index; nodes[static_cast<std::size_t>(k)].parent >= 0;
       k = nodes[static_cast<std::size_t>(k)].parent) {
    reversed.push_back(nodes[static_cast<std::size_t>(k)].step);
  }
  std::vector<ManoeuvreStep> steps;
  for (auto it = reversed.rbegin(); it != reversed.rend(); ++it) {
    if (!steps.empty() && steps.back().turn == it->turn && steps.back().sign == it->sign) {
      steps.back().amount += it->amount;
    } else {
      steps.push_back(*it);
    }
  }
  return steps;
}

}  // namespace

std::optional<std::vector<ManoeuvreStep>> PlanManoeuvre(const Pose2& start, const Vec2& guide_m,
                                                        const ManoeuvreConfig& config,
                                                        const ClearanceFunction& clearance) {
  NAVBED_CHECK(config.step_m > 0.0 && config.turn_step_rad > 0.0 &&
                   config.margin_radius_m >= config.robot_radius_m,
               config.step_m, config.turn_step_rad, config.margin_radius_m);
  if (IsGoal(start, guide_m, config, clearance)) return std::vector<ManoeuvreStep>{};
  const int headings = static_cast<int>(std::lround(2.0 * kPi / config.turn_step_rad));
  const auto key = [&](const Pose2& pose) {
    const Vec2 d = (pose.p_m - start.p_m) / config.step_m;
    const int k = static_cast<int>(
        std::lround(AngleDifference(pose.yaw_rad, start.yaw_rad) / config.turn_step_rad));
    return std::array<long, 3>{std::lround(d.x()), std::lround(d.y()),
                               ((k % headings) + headings) % headings};
  };
  const std::array<ManoeuvreStep, 4> motions{ManoeuvreStep{false, -1.0, config.step_m},
                                             ManoeuvreStep{false, 1.0, config.step_m},
                                             ManoeuvreStep{true, 1.0, config.turn_step_rad},
                                             ManoeuvreStep{true, -1.0, config.turn_step_rad}};
  const double sweep_radius = config.robot_radius_m + config.slack_m;
  std::vector<Node> nodes{Node{start, -1, {}}};
  std::map<std::array<long, 3>, double> best{{key(start), 0.0}};
  // (cost, index): the cheapest first, the earlier found among equals.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({0.0, 0});
  for (int expansions = 0; !open.empty() && expansions < config.max_expansions;) {
    const auto [cost, index] = open.top();
    open.pop();
    const Node node = nodes[static_cast<std::size_t>(index)];
    if (cost > best.at(key(node.pose))) continue;  // reached more cheaply since
    if (index > 0 && IsGoal(node.pose, guide_m, config, clearance)) return StepsTo(nodes, index);
    ++expansions;
    for (const ManoeuvreStep& motion : motions) {
      const Pose2 next = After(node.pose, motion);
      if ((next.p_m - start.p_m).norm() > config.reach_m) continue;
      const double next_cost =
          cost + (motion.turn ? config.turn_cost_m_per_rad * motion.amount : motion.amount);
      const std::array<long, 3> next_key = key(next);
      const auto known = best.find(next_key);
      if (known != best.end() && known->second <= next_cost) continue;
      if (!SweepClear(node.pose, motion, sweep_radius, config, clearance)) continue;
      best[next_key] = next_cost;
      nodes.push_back(Node{next, index, motion});
      open.push({next_cost, static_cast<int>(nodes.size()) - 1});
    }
  }
  return std::nullopt;
}

}  // namespace navbed::control
