#pragma once
/// One episode, headless: the fixed-step loop of DESIGN.md's "one control cycle".
///
/// physics at sim.physics_hz -> every 1/lidar.rate_hz a scan -> rolling window -> the fusion
/// step (replan on the known map plus the sensed unknown cells when the window shows the path
/// blocked ahead) -> DWA picks (v, w) -> wheel targets -> motors ramp at every physics step ->
/// Bullet -> contact monitor. All on sim time; the same scenario and seed give the same run.
/// This is the first version of the runner (issue "Fusion navigation"): its success rate on
/// the scenario families has not been measured yet.

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace navbed::episode {

/// One row of the trace (DESIGN.md's `--trace` columns), one per control cycle.
struct TraceRow {
  double t_s, x_m, y_m, yaw_rad, v_mps, w_radps, wheel_left_radps, wheel_right_radps,
      cmd_v_mps, cmd_w_radps, clearance_m;
};

struct EpisodeResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string outcome;          ///< arrived | collision | timeout | stuck | no_path
  int collisions = 0;
  double time_s = 0.0;
  double path_length_m = 0.0;   ///< travelled, ground truth
  double min_clearance_m = 0.0;
  int replans = 0;
  int non_stoppable_cycles = 0;
  double control_ms_mean = 0.0;
  double control_ms_p99 = 0.0;
  double wall_s = 0.0;
  double real_time_factor = 0.0;
  std::vector<Cell> unknown_cells;  ///< where the unknown obstacles were placed
  std::uint64_t run_hash = 0;       ///< FNV-1a over the trajectory's bits
  std::vector<TraceRow> trace;
};

/// Runs the episode of `loaded` with `seed`. Deterministic apart from the wall-time fields.
EpisodeResult RunEpisode(const scenario::LoadedScenario& loaded, std::uint64_t seed);

}  // namespace navbed::episode
