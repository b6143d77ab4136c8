#pragma once
/// The outputs of an episode as text: the JSON result (DESIGN.md's `navbed run` fields and
/// more) and the per-cycle trace CSV. `navbed run` writes them; `navbed batch` will write the
/// JSON one per line.

#include <string>

#include "episode/episode_runner.hpp"

namespace navbed::episode {

/// The result as a JSON object (the trace is not in it). `indent` < 0 gives one line (JSON
/// Lines). Wall-time fields: wall_s, real_time_factor, control_ms_mean, control_ms_p99.
std::string EpisodeJson(const EpisodeResult& result, int indent = 2);

/// The trace with DESIGN.md's header, one row per control cycle.
std::string TraceCsv(const EpisodeResult& result);

}  // namespace navbed::episode
