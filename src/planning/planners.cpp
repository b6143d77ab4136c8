#include "planning/planners.hpp"

#include "planning/jump_point.hpp"
#include "planning/theta_star.hpp"

namespace navbed::planning {

PlanResult PolicyPlanner::Plan(const map::OccupancyGrid& grid, const PlanRequest& request) {
  return search_.Search(grid, request, policy_);
}

PlanResult ImprovedAStar::Plan(const map::OccupancyGrid& grid, const PlanRequest& request) {
  SearchPolicy policy;
  policy.adaptive_h_weight = true;
  policy.five_directions = true;
  PlanResult five = search_.Search(grid, request, policy);
  if (five.status != PlanStatus::kNoPath) return five;
  // The five-direction search is incomplete; search again with all eight directions, within
  // what is left of the expansion budget.
  policy.five_directions = false;
  PlanRequest retry = request;
  if (retry.budget.max_expansions > 0) {
    retry.budget.max_expansions = std::max<std::int64_t>(1, request.budget.max_expansions - five.expanded);
  }
  PlanResult eight = search_.Search(grid, retry, policy);
  eight.expanded += five.expanded;
  eight.time_us += five.time_us;
  eight.fallback = true;
  return eight;
}

const std::vector<std::string>& GridPlannerNames() {
  static const std::vector<std::string> names{"dijkstra", "bfs", "astar", "improved", "jps",
                                              "theta"};
  return names;
}

std::unique_ptr<GlobalPlanner> MakeGridPlanner(std::string_view name, Connectivity connectivity) {
  SearchPolicy policy;
  policy.connectivity = connectivity;
  if (name == "dijkstra") {
    policy.h_weight = 0.0;
    return std::make_unique<PolicyPlanner>("dijkstra", policy);
  }
  if (name == "astar") return std::make_unique<PolicyPlanner>("astar", policy);
  if (name == "bfs") {
    policy.g_weight = 0.0;
    return std::make_unique<PolicyPlanner>("bfs", policy);
  }
  if (name == "improved" && connectivity == Connectivity::kEight) {
    return std::make_unique<ImprovedAStar>();
  }
  if (name == "theta" && connectivity == Connectivity::kEight) return std::make_unique<ThetaStar>();
  if (name == "jps" && connectivity == Connectivity::kEight) {
    return std::make_unique<JumpPointSearch>();
  }
  return nullptr;
}

PlanResult PlanForDisc(GlobalPlanner& planner, const map::OccupancyGrid& map,
                       const map::DistanceField& field, Cell start, Cell goal, double radius_m,
                       const PlanBudget& budget) {
  map::OccupancyGrid inflated = map::Inflate(map, field, radius_m);
  inflated.SetBlocked(start, false);
  if (map.IsFree(goal)) inflated.SetBlocked(goal, false);
  return planner.Plan(inflated, PlanRequest{start, goal, budget});
}

}  // namespace navbed::planning
