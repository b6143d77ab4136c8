#include "planning/planners.hpp"

#include "core/registry.hpp"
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

namespace {

SearchPolicy WithConnectivity(Connectivity connectivity) {
  SearchPolicy policy;
  policy.connectivity = connectivity;
  return policy;
}

std::unique_ptr<GlobalPlanner> MakeDijkstra(Connectivity connectivity) {
  SearchPolicy policy = WithConnectivity(connectivity);
  policy.h_weight = 0.0;
  return std::make_unique<PolicyPlanner>("dijkstra", policy);
}
std::unique_ptr<GlobalPlanner> MakeGreedy(Connectivity connectivity) {
  SearchPolicy policy = WithConnectivity(connectivity);
  policy.g_weight = 0.0;
  return std::make_unique<PolicyPlanner>("bfs", policy);
}
std::unique_ptr<GlobalPlanner> MakeAStar(Connectivity connectivity) {
  return std::make_unique<PolicyPlanner>("astar", WithConnectivity(connectivity));
}
std::unique_ptr<GlobalPlanner> MakeImproved(Connectivity) {
  return std::make_unique<ImprovedAStar>();
}
std::unique_ptr<GlobalPlanner> MakeJps(Connectivity) { return std::make_unique<JumpPointSearch>(); }
std::unique_ptr<GlobalPlanner> MakeTheta(Connectivity) { return std::make_unique<ThetaStar>(); }

/// The ends of a search on an inflated map: the start is freed (the robot stands there), the
/// goal where the map itself leaves it free.
void FreeEnds(const map::OccupancyGrid& map, map::OccupancyGrid& inflated, Cell start, Cell goal) {
  inflated.SetBlocked(start, false);
  if (map.IsFree(goal)) inflated.SetBlocked(goal, false);
}

}  // namespace

const std::vector<GlobalPlannerInfo>& GlobalPlannerTable() {
  // name, factory, {optimal, any_angle, four_connected}: the paper's table order.
  static const std::vector<GlobalPlannerInfo> table{
      {"dijkstra", MakeDijkstra, {true, false, true}},
      {"bfs", MakeGreedy, {false, false, true}},
      {"astar", MakeAStar, {true, false, true}},
      {"improved", MakeImproved, {false, false, false}},
      {"jps", MakeJps, {true, false, false}},
      {"theta", MakeTheta, {false, true, false}},
  };
  return table;
}

const GlobalPlannerInfo* FindGlobalPlanner(std::string_view name) {
  return FindByName(GlobalPlannerTable(), name);
}

std::vector<std::string> GlobalPlannerNames() { return NamesOf(GlobalPlannerTable()); }

const std::vector<std::string>& GridPlannerNames() {
  static const std::vector<std::string> names = GlobalPlannerNames();
  return names;
}

std::unique_ptr<GlobalPlanner> MakeGridPlanner(std::string_view name, Connectivity connectivity) {
  const GlobalPlannerInfo* info = FindGlobalPlanner(name);
  if (info == nullptr) return nullptr;
  if (connectivity == Connectivity::kFour && !info->capabilities.four_connected) return nullptr;
  return info->make(connectivity);
}

PlanResult PlanForDisc(GlobalPlanner& planner, const map::OccupancyGrid& map,
                       const map::DistanceField& field, Cell start, Cell goal, double radius_m,
                       const PlanBudget& budget) {
  return PlanOnInflated(planner, map, map::Inflate(map, field, radius_m), start, goal, budget,
                        ClearanceHint{&map, &field, radius_m});
}

PlanResult PlanAcrossBand(const map::OccupancyGrid& map, map::OccupancyGrid inflated,
                          const map::OccupancyGrid& band, Cell start, Cell goal, double band_cost,
                          const PlanBudget& budget) {
  FreeEnds(map, inflated, start, goal);
  GridSearch search;
  PlanResult result =
      search.Search(inflated, PlanRequest{start, goal, budget}, SearchPolicy{}, &band, band_cost);
  if (result.status == PlanStatus::kSuccess) result.length_cells = PathLengthCells(result.cells);
  return result;
}

PlanResult PlanOnInflated(GlobalPlanner& planner, const map::OccupancyGrid& map,
                          map::OccupancyGrid inflated, Cell start, Cell goal,
                          const PlanBudget& budget, const ClearanceHint& hint) {
  FreeEnds(map, inflated, start, goal);
  return planner.Plan(inflated, PlanRequest{start, goal, budget}, hint);
}

}  // namespace navbed::planning
