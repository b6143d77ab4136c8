#include "cli/run_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "episode/episode_io.hpp"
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

  if (!options.json_file.empty()) WriteFileAtomically(options.json_file, episode::EpisodeJson(r) + "\n");
  if (!options.trace_file.empty()) WriteFileAtomically(options.trace_file, episode::TraceCsv(r));
  std::fprintf(stderr,
               "%s seed %llu: %s after %.1f s, %.2f m travelled (shortest %.2f m), min clearance "
               "%.3f m, %d replans, %d recoveries, %d collisions, control p99 %.3f ms, %.0fx real "
               "time\n",
               r.scenario.c_str(), static_cast<unsigned long long>(r.seed), r.outcome.c_str(),
               r.time_s, r.path_length_m, r.shortest_path_m, r.min_clearance_m, r.replans,
               r.recoveries, r.collisions, r.control_ms_p99, r.real_time_factor);
  return options.require_arrival && r.outcome != "arrived" ? 1 : 0;
}

}  // namespace navbed::cli
