#pragma once
/// A scenario mapped onto navbed's components, in one place: the fusion planner's settings
/// (its local planner and critics), the sensors and the lidar's configuration. Every default
/// lives with the component (control/, sim/); this file only maps the scenario's keys.

#include <cstdint>
#include <memory>
#include <vector>

#include "control/fusion_planner.hpp"
#include "scenario/scenario.hpp"
#include "sim/lidar.hpp"
#include "sim/sensor.hpp"

namespace navbed::episode {

/// Added to the robot's radius in the local planner's footprint checks: room for the rolling
/// window's conservative clearance (it may read up to a window cell's diagonal short) and for
/// sensing an obstacle late.
inline constexpr double kFootprintMarginM = 0.05;

/// The DWA's critics for a scenario: `planner.critics` when given, else the paper's four at
/// `planner.dwa`'s weights, each with the registry's normalisation span.
std::vector<control::CriticEntry> CriticsFor(const scenario::PlannerConfig& planner);

/// The fusion planner's settings for a scenario: its robot, local planner (`planner.local`)
/// and critics, wheels and rolling window.
control::FusionConfig FusionConfigFor(const scenario::Scenario& scenario);

/// How the local planner predicts tracked obstacles (`planner.prediction`).
control::PredictionConfig PredictionConfigFor(const scenario::Scenario& scenario);

/// The lidar as the scenario describes it.
sim::LidarConfig LidarConfigFor(const scenario::Scenario& scenario);

/// The sensors of an episode with `seed`, each on its own seeded streams: today the lidar.
std::vector<std::unique_ptr<sim::Sensor>> SensorsFor(const scenario::Scenario& scenario,
                                                     std::uint64_t seed);

}  // namespace navbed::episode
