#include "crowd/spawn.hpp"

#include <cmath>

namespace navbed::crowd {
namespace {

/// Whether `p` keeps clear of every placed agent's point (`goal`: their goals, else their
/// starts) and of the robot's, for an agent of `radius_m`.
bool Clear(const Vec2& p, double radius_m, bool goal, const std::vector<AgentSpec>& placed,
           const SpawnClearance& clear) {
  if (clear.obstacles && clear.obstacles->Distance(p, radius_m) < radius_m) return false;
  const Vec2 robot = goal ? clear.robot_goal_m : clear.robot_start_m;
  if ((p - robot).norm() < radius_m + clear.robot_radius_m + clear.discomfort_m) return false;
  for (const AgentSpec& other : placed) {
    const Vec2 q = goal ? other.route_m.back() : other.route_m.front();
    if ((p - q).norm() < radius_m + other.radius_m + clear.discomfort_m) return false;
  }
  return true;
}

/// A point uniform in the rectangle [lo, hi].
Vec2 UniformIn(const Vec2& lo, const Vec2& hi, Rng& rng) {
  const double x = lo.x() + rng.Uniform01() * (hi.x() - lo.x());  // two statements: in order
  const double y = lo.y() + rng.Uniform01() * (hi.y() - lo.y());
  return Vec2(x, y);
}

/// A flow's speed, uniform in its range.
double DrawSpeed(const FlowRule& flow, Rng& rng) {
  return flow.min_speed_mps + rng.Uniform01() * (flow.max_speed_mps - flow.min_speed_mps);
}

/// start, the flow's via points, goal.
std::vector<Vec2> RouteThrough(const Vec2& start, const FlowRule& flow, const Vec2& goal) {
  std::vector<Vec2> route{start};
  route.insert(route.end(), flow.via_m.begin(), flow.via_m.end());
  route.push_back(goal);
  return route;
}

/// A point uniform in the rectangle [lo, hi] that keeps Clear(), or nullopt after `max_draws`.
std::optional<Vec2> ClearPointIn(const Vec2& lo, const Vec2& hi, double radius_m, bool goal,
                                 const std::vector<AgentSpec>& placed, const SpawnClearance& clear,
                                 Rng& rng, int max_draws) {
  for (int draw = 0; draw < max_draws; ++draw) {
    const Vec2 p = UniformIn(lo, hi, rng);
    if (Clear(p, radius_m, goal, placed, clear)) return p;
  }
  return std::nullopt;
}

}  // namespace

std::optional<AgentSpec> CircleCrossingAgent(const AgentSpec& prototype, Vec2 center_m,
                                             double radius_m, double noise_m,
                                             const std::vector<AgentSpec>& placed,
                                             const SpawnClearance& clear, Rng& rng,
                                             int max_draws) {
  constexpr double kTwoPi = 6.283185307179586;
  for (int draw = 0; draw < max_draws; ++draw) {
    const double angle = kTwoPi * rng.Uniform01();
    const double dx = (rng.Uniform01() - 0.5) * noise_m, dy = (rng.Uniform01() - 0.5) * noise_m;
    const Vec2 offset = radius_m * Vec2(std::cos(angle), std::sin(angle)) + Vec2(dx, dy);
    const Vec2 start = center_m + offset, goal = center_m - offset;
    // CrowdNav checks the draw against the others' starts and goals alike.
    if (Clear(start, prototype.radius_m, false, placed, clear) &&
        Clear(start, prototype.radius_m, true, placed, clear) &&
        Clear(goal, prototype.radius_m, true, placed, clear)) {
      AgentSpec agent = prototype;
      agent.route_m = {start, goal};
      return agent;
    }
  }
  return std::nullopt;
}

std::optional<AgentSpec> SquareCrossingAgent(const AgentSpec& prototype, Vec2 center_m,
                                             double width_m, const std::vector<AgentSpec>& placed,
                                             const SpawnClearance& clear, Rng& rng,
                                             int max_draws) {
  const double sign = rng.Uniform01() > 0.5 ? -1.0 : 1.0;
  std::optional<Vec2> start, goal;
  for (int draw = 0; draw < max_draws && !start; ++draw) {
    const double x = rng.Uniform01() * width_m * 0.5 * sign;  // two statements: draws in order
    const double y = (rng.Uniform01() - 0.5) * width_m;
    const Vec2 p = center_m + Vec2(x, y);
    if (Clear(p, prototype.radius_m, false, placed, clear)) start = p;
  }
  for (int draw = 0; draw < max_draws && start && !goal; ++draw) {
    const double x = -rng.Uniform01() * width_m * 0.5 * sign;
    const double y = (rng.Uniform01() - 0.5) * width_m;
    const Vec2 p = center_m + Vec2(x, y);
    if (Clear(p, prototype.radius_m, true, placed, clear)) goal = p;
  }
  if (!goal) return std::nullopt;
  AgentSpec agent = prototype;
  agent.route_m = {*start, *goal};
  return agent;
}

std::optional<AgentSpec> FlowAgent(const AgentSpec& prototype, const FlowRule& flow,
                                   const std::vector<AgentSpec>& placed,
                                   const SpawnClearance& clear, Rng& rng, int max_draws) {
  AgentSpec agent = prototype;
  agent.preferred_speed_mps = DrawSpeed(flow, rng);
  const std::optional<Vec2> start = ClearPointIn(flow.from_lo_m, flow.from_hi_m, agent.radius_m,
                                                 false, placed, clear, rng, max_draws);
  if (!start) return std::nullopt;
  const std::optional<Vec2> goal =
      ClearPointIn(flow.to_lo_m, flow.to_hi_m, agent.radius_m, true, placed, clear, rng, max_draws);
  if (!goal) return std::nullopt;
  agent.route_m = RouteThrough(*start, flow, *goal);
  return agent;
}

std::optional<std::vector<AgentSpec>> FlowGroup(const AgentSpec& prototype, const FlowRule& flow,
                                                int size, const std::vector<AgentSpec>& placed,
                                                const SpawnClearance& clear, Rng& rng,
                                                int max_draws) {
  const double speed = DrawSpeed(flow, rng);
  const double spacing = 2.0 * prototype.radius_m + clear.discomfort_m;
  for (int draw = 0; draw < max_draws; ++draw) {
    const Vec2 start = UniformIn(flow.from_lo_m, flow.from_hi_m, rng);
    const Vec2 goal = UniformIn(flow.to_lo_m, flow.to_hi_m, rng);
    const Vec2 first = flow.via_m.empty() ? goal : flow.via_m.front();
    const Vec2 last = flow.via_m.empty() ? start : flow.via_m.back();
    const auto across = [](const Vec2& from, const Vec2& to) {
      const Vec2 d = to - from;
      return d.norm() > 1e-9 ? Vec2(-d.y(), d.x()) / d.norm() : Vec2(0.0, 1.0);
    };
    const Vec2 side_start = across(start, first), side_goal = across(last, goal);
    std::vector<AgentSpec> group;
    std::vector<AgentSpec> with_group = placed;
    bool room = true;
    for (int m = 0; m < size && room; ++m) {
      const double offset = (m - 0.5 * (size - 1)) * spacing;
      AgentSpec agent = prototype;
      agent.preferred_speed_mps = speed;
      agent.route_m = RouteThrough(start + offset * side_start, flow, goal + offset * side_goal);
      room = Clear(agent.route_m.front(), agent.radius_m, false, with_group, clear) &&
             Clear(agent.route_m.back(), agent.radius_m, true, with_group, clear);
      group.push_back(agent);
      with_group.push_back(agent);
    }
    if (room) return group;
  }
  return std::nullopt;
}

}  // namespace navbed::crowd
