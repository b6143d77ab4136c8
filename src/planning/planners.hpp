#pragma once
/// The grid planners by name (DESIGN.md "Planner names"), each a policy of GridSearch:
///
/// - `dijkstra`: priority g. Optimal.
/// - `astar`: priority g + h with the octile distance, which is the exact cost on an empty
///   8-connected grid, hence admissible and consistent: optimal, with fewer expansions than
///   Manhattan would allow. (The paper mentions Manhattan because its grid is 4-way; on an
///   8-connected grid Manhattan overestimates diagonal moves and loses optimality.)
/// - `bfs`: greedy best-first, priority h: few expansions, paths not optimal (the paper's BFS).
/// - `improved`: the paper's improved A* (section 3.3): five search directions and
///   f = g + (1 + r/R) h; when the five-direction search finds no path it searches again with
///   all eight directions and reports fallback = true. Not optimal (the weight exceeds 1).
///   Its smoothing is a separate step (planning/smoothing, issue "Global planning").

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "map/distance_field.hpp"
#include "planning/grid_search.hpp"

namespace navbed::planning {

/// A planner that runs GridSearch under one fixed policy.
class PolicyPlanner : public GlobalPlanner {
 public:
  PolicyPlanner(std::string name, SearchPolicy policy)
      : name_(std::move(name)), policy_(policy) {}
  std::string_view name() const override { return name_; }
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) override;

 private:
  std::string name_;
  SearchPolicy policy_;
  GridSearch search_;
};

/// The paper's improved A*: five directions with an eight-direction fallback.
class ImprovedAStar : public GlobalPlanner {
 public:
  std::string_view name() const override { return "improved"; }
  PlanResult Plan(const map::OccupancyGrid& grid, const PlanRequest& request) override;

 private:
  GridSearch search_;
};

/// What a global planner can do; the CLI, the scenario's rule and the conformance tests
/// read it (tests/planning/planners_test.cpp holds each planner to what it claims).
struct PlannerCapabilities {
  bool optimal = false;         ///< its length equals the 8- (or 4-) connected optimum
  bool any_angle = false;       ///< its path is a polyline of clear segments, not grid moves
  bool four_connected = false;  ///< it also plans on the 4-neighbourhood (Connectivity::kFour)
};

/// One registered global planner (docs/extending.md, "A global planner").
struct GlobalPlannerInfo {
  std::string_view name;
  std::unique_ptr<GlobalPlanner> (*make)(Connectivity connectivity);
  PlannerCapabilities capabilities;
};

/// Every registered global planner, in the paper's table order: the one list of names.
const std::vector<GlobalPlannerInfo>& GlobalPlannerTable();
/// The entry named `name`, or nullptr.
const GlobalPlannerInfo* FindGlobalPlanner(std::string_view name);
/// The table's names, in order.
std::vector<std::string> GlobalPlannerNames();
/// The same names (kept for callers that hold a reference).
const std::vector<std::string>& GridPlannerNames();

/// A new planner by name, or nullptr for an unknown name and for kFour where the planner's
/// capabilities say it has no 4-connected form (the improved A*'s five directions are
/// defined on the eight-neighbourhood).
std::unique_ptr<GlobalPlanner> MakeGridPlanner(std::string_view name,
                                               Connectivity connectivity = Connectivity::kEight);

/// Plans for a disc of `radius_m`: on `map` inflated by the radius (`field` is map's distance
/// field), with the start cell freed (the robot is where it is, even if close to a wall) and
/// the goal cell freed when it is free on `map`, within `budget`.
PlanResult PlanForDisc(GlobalPlanner& planner, const map::OccupancyGrid& map,
                       const map::DistanceField& field, Cell start, Cell goal, double radius_m,
                       const PlanBudget& budget = {});
/// The same on `inflated`, map inflated already (map::Inflate, map::IncrementalInflation),
/// with `hint` for the planner (PlanForDisc gives the map's field and the radius).
PlanResult PlanOnInflated(GlobalPlanner& planner, const map::OccupancyGrid& map,
                          map::OccupancyGrid inflated, Cell start, Cell goal,
                          const PlanBudget& budget = {}, const ClearanceHint& hint = {});

/// A* (octile, eight directions, no corner cutting) on `inflated` with the ends freed as
/// PlanOnInflated frees them, each move into a blocked cell of `band` costing `band_cost`
/// times its length: the path keeps out of the band unless going round is more than band_cost
/// times as long, and where it must cross it, crosses it shortest.
/// Its length_cells is the path's plain length. (A tight passage: the band is the map inflated
/// by the footprint with its margin, so the path keeps the margin wherever it can and crosses
/// where it cannot straight, not along a jamb.)
PlanResult PlanAcrossBand(const map::OccupancyGrid& map, map::OccupancyGrid inflated,
                          const map::OccupancyGrid& band, Cell start, Cell goal, double band_cost,
                          const PlanBudget& budget = {});

}  // namespace navbed::planning
