#include "cli/run_command.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "episode/episode_runner.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::cli {
namespace {

// Fails before the episode runs when an output's folder does not exist.
void CheckWritable(const std::string& path, const char* flag) {
  if (path.empty()) return;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder)) {
    throw InputError(Problem{SourceLocation{flag, 0, 0}, "", path, "its folder does not exist"});
  }
}

}  // namespace

int RunRun(const RunOptions& options) {
  CheckWritable(options.json_file, "--json");
  CheckWritable(options.trace_file, "--trace");
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back({text});
  const scenario::LoadedScenario loaded = scenario::LoadScenario(options.scenario, overrides);
  const std::uint64_t seed = options.seed.value_or(loaded.scenario.seed);
  const episode::EpisodeResult r = episode::RunEpisode(loaded, seed);

  if (!options.json_file.empty()) {
    nlohmann::json unknown = nlohmann::json::array();
    for (const Cell& c : r.unknown_cells) unknown.push_back({c.i, c.j});
    const nlohmann::json json = {
        {"scenario", r.scenario}, {"seed", r.seed}, {"outcome", r.outcome},
        {"collisions", r.collisions}, {"time_s", r.time_s}, {"path_length_m", r.path_length_m},
        {"min_clearance_m", r.min_clearance_m}, {"replans", r.replans},
        {"non_stoppable_cycles", r.non_stoppable_cycles}, {"control_ms_mean", r.control_ms_mean},
        {"control_ms_p99", r.control_ms_p99}, {"wall_s", r.wall_s},
        {"real_time_factor", r.real_time_factor}, {"run_hash", std::to_string(r.run_hash)},
        {"unknown_cells", unknown}};
    WriteFileAtomically(options.json_file, json.dump(2) + "\n");
  }
  if (!options.trace_file.empty()) {
    std::ostringstream csv;
    csv << "t_s,x_m,y_m,yaw_rad,v_mps,w_radps,wheel_left_radps,wheel_right_radps,cmd_v_mps,"
           "cmd_w_radps,clearance_m\n";
    csv.precision(9);
    for (const episode::TraceRow& row : r.trace) {
      csv << row.t_s << ',' << row.x_m << ',' << row.y_m << ',' << row.yaw_rad << ',' << row.v_mps
          << ',' << row.w_radps << ',' << row.wheel_left_radps << ',' << row.wheel_right_radps << ','
          << row.cmd_v_mps << ',' << row.cmd_w_radps << ',' << row.clearance_m << '\n';
    }
    WriteFileAtomically(options.trace_file, csv.str());
  }
  std::fprintf(stderr,
               "%s seed %llu: %s after %.1f s, %.2f m travelled, min clearance %.3f m, %d replans, "
               "%d collisions, control p99 %.3f ms, %.0fx real time\n",
               r.scenario.c_str(), static_cast<unsigned long long>(r.seed), r.outcome.c_str(),
               r.time_s, r.path_length_m, r.min_clearance_m, r.replans, r.collisions,
               r.control_ms_p99, r.real_time_factor);
  return options.require_arrival && r.outcome != "arrived" ? 1 : 0;
}

}  // namespace navbed::cli
