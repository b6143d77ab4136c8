// The local planner registry: one line per planner (docs/extending.md, "A local planner").

#include "control/dwa_planner.hpp"
#include "control/local_planner.hpp"
#include "control/rpp_planner.hpp"
#include "core/registry.hpp"

namespace navbed::control {
namespace {

DwaConfig DwaConfigFrom(const LocalPlannerSettings& s, std::vector<CriticEntry> critics) {
  DwaConfig config;
  config.limits = s.limits;
  config.window.period_s = s.period_s;
  config.window.linear_samples = s.linear_samples;
  config.window.angular_samples = s.angular_samples;
  config.rollout = s.rollout;
  config.rollout.saturation_m = s.clearance_horizon_m;
  config.critics = std::move(critics);
  config.clearance_horizon_m = s.clearance_horizon_m;
  config.robot_radius_m = s.robot_radius_m;
  config.prediction = s.prediction;
  return config;
}

std::unique_ptr<LocalPlanner> MakeDwa(const LocalPlannerSettings& s) {
  return std::make_unique<DwaPlanner>(DwaConfigFrom(s, s.critics), "dwa");
}
std::unique_ptr<LocalPlanner> MakeDwaTraditional(const LocalPlannerSettings& s) {
  return std::make_unique<DwaPlanner>(DwaConfigFrom(s, TraditionalCritics(s.critics)),
                                      "dwa_traditional");
}
/// A planner whose constructor takes the settings alone.
template <typename T>
std::unique_ptr<LocalPlanner> Make(const LocalPlannerSettings& s) {
  return std::make_unique<T>(s);
}

}  // namespace

const std::vector<LocalPlannerInfo>& LocalPlannerTable() {
  static const std::vector<LocalPlannerInfo> table{
      {"dwa", "the paper's Dynamic Window Approach: heading, velocity, path and clearance critics",
       MakeDwa},
      {"dwa_traditional", "the DWA without the path term (the paper's baseline)",
       MakeDwaTraditional},
      {"rpp", "Regulated Pure Pursuit (Macenski et al. 2023)", Make<RppPlanner>},
  };
  return table;
}

std::vector<std::string> LocalPlannerNames() { return NamesOf(LocalPlannerTable()); }

std::unique_ptr<LocalPlanner> MakeLocalPlanner(std::string_view name,
                                               const LocalPlannerSettings& settings) {
  const LocalPlannerInfo* info = FindByName(LocalPlannerTable(), name);
  return info ? info->make(settings) : nullptr;
}

}  // namespace navbed::control
