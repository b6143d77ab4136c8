// The critic registry: one line per critic (docs/extending.md, "A critic").

#include "control/critic.hpp"
#include "control/critics/clearance_critic.hpp"
#include "control/critics/heading_critic.hpp"
#include "control/critics/obstacle_distance_critic.hpp"
#include "control/critics/path_critic.hpp"
#include "control/critics/time_to_collision_critic.hpp"
#include "control/critics/velocity_critic.hpp"
#include "core/registry.hpp"

namespace navbed::control {
namespace {

template <typename T>
std::unique_ptr<Critic> Make() {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<CriticInfo>& CriticTable() {
  // name, paper weight (the paper's alpha, beta, sigma, delta), min span, veto rule, factory
  static const std::vector<CriticInfo> table{
      {"heading", 0.3, 0.1, VetoRule::kNever, Make<HeadingCritic>},                     // rad
      {"velocity", 0.2, 0.1, VetoRule::kNever, Make<VelocityCritic>},                   // m/s
      {"path", 0.3, 0.1, VetoRule::kNever, Make<PathCritic>},                           // m
      {"clearance", 0.2, 0.1, VetoRule::kOnContact, Make<ClearanceCritic>},             // m
      {"obstacle_distance", 0.0, 0.1, VetoRule::kNever, Make<ObstacleDistanceCritic>},  // m
      {"time_to_collision", 0.0, 0.1, VetoRule::kNever, Make<TimeToCollisionCritic>},   // 1/(1+s)
  };
  return table;
}

const CriticInfo* FindCritic(std::string_view name) { return FindByName(CriticTable(), name); }

std::vector<std::string> CriticNames() { return NamesOf(CriticTable()); }

std::vector<CriticEntry> PaperCritics() {
  std::vector<CriticEntry> entries;
  for (const CriticInfo& info : CriticTable()) {
    if (info.paper_weight > 0.0)
      entries.push_back({std::string(info.name), info.paper_weight, info.min_span});
  }
  return entries;
}

}  // namespace navbed::control
