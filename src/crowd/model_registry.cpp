// The pedestrian model registry: one line per model (docs/extending.md, "A pedestrian model").

#include "core/registry.hpp"
#include "crowd/model.hpp"
#include "crowd/orca.hpp"
#include "crowd/social_force.hpp"

namespace navbed::crowd {
namespace {

template <typename T>
std::unique_ptr<CrowdModel> Make() {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<CrowdModelInfo>& CrowdModelTable() {
  static const std::vector<CrowdModelInfo> table{
      {"orca", "optimal reciprocal collision avoidance (van den Berg et al. 2009)",
       Make<OrcaModel>},
      {"social_force", "social force (Helbing and Molnar 1995), hard walls",
       Make<SocialForceModel>},
  };
  return table;
}

std::vector<std::string> CrowdModelNames() { return NamesOf(CrowdModelTable()); }

std::unique_ptr<CrowdModel> MakeCrowdModel(std::string_view name) {
  const CrowdModelInfo* info = FindByName(CrowdModelTable(), name);
  return info ? info->make() : nullptr;
}

std::vector<HalfPlane> WallPlanes(const Disc& agent, const StaticObstacles& obstacles,
                                  double range_m, double horizon_s) {
  std::vector<HalfPlane> planes;
  for (const NearObstacle& wall : obstacles.Near(agent.p_m, range_m)) {
    if (wall.distance_m == 0.0) continue;  // centre inside: no separating plane
    const Vec2 n = (wall.nearest_m - agent.p_m) / wall.distance_m;  // towards the wall
    // v . n <= (gap) / horizon: left of the line through (gap / horizon) n along (-n.y, n.x).
    const double limit = (wall.distance_m - agent.radius_m) / horizon_s;
    planes.push_back({limit * n, Vec2(-n.y(), n.x())});
  }
  return planes;
}

}  // namespace navbed::crowd
