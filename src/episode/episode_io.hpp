#pragma once
/// The outputs of an episode as text: the JSON result (DESIGN.md's `navbed run` fields and
/// more) and the per-cycle trace CSV. `navbed run` writes them; `navbed batch` will write the
/// JSON one per line.

#include <array>
#include <string>
#include <string_view>

#include "episode/episode_runner.hpp"

namespace navbed::episode {

/// The result as a JSON object (the trace is not in it). `indent` < 0 gives one line (JSON
/// Lines). Wall-time fields (machine-dependent): wall_s, setup_s, metric_s, real_time_factor,
/// cpu_s, control_ms_mean, control_ms_p99, control_overruns.
std::string EpisodeJson(const EpisodeResult& result, int indent = 2);

/// The trace's columns (DESIGN.md's `--trace` header), in TraceValues' order.
inline constexpr std::array<std::string_view, 11> kTraceColumns = {
    "t_s",           "x_m",       "y_m",       "yaw_rad",    "v_mps",      "w_radps",
    "wheel_left_radps", "wheel_right_radps", "cmd_v_mps", "cmd_w_radps", "clearance_m"};
/// One trace row's values, in kTraceColumns' order.
std::array<double, kTraceColumns.size()> TraceValues(const TraceRow& row);

/// The trace with DESIGN.md's header, one row per control cycle.
std::string TraceCsv(const EpisodeResult& result);

}  // namespace navbed::episode
