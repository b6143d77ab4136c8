#pragma once
/// Defaults that two layers share, defined once: the simulator's components (sim::WorldConfig,
/// sim::LidarConfig) and the scenario file (scenario::SimSpec, scenario::LidarSpec) cannot see
/// each other, so both read them here. Defaults of one component stay with it.

namespace navbed::defaults {

inline constexpr double kPhysicsHz = 240.0;             ///< fixed physics step rate
inline constexpr int kLidarBeams = 360;                 ///< rays per scan
inline constexpr double kLidarFovRad = 6.283185307179586;  ///< all round
inline constexpr double kLidarRangeM = 6.0;             ///< maximum range
inline constexpr double kLidarRateHz = 10.0;            ///< scans per second

}  // namespace navbed::defaults
