#include "cli/validate_command.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"
#include "map/map_io.hpp"
#include "map/moving_ai_scen.hpp"
#include "map/yaml_document.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::cli {
namespace {

std::string Describe(const map::OccupancyGrid& grid) {
  std::ostringstream out;
  out << grid.width() << "x" << grid.height() << " cells of " << grid.resolution_m() << " m, "
      << grid.BlockedCount() << " blocked";
  return out.str();
}

/// Validates one file and returns a one-line description of what it is.
std::string ValidateOne(const std::string& file, const ValidateOptions& options) {
  CheckRegularFileOrThrow(file);
  const std::string extension = std::filesystem::path(file).extension().string();
  if (extension == ".map") return "Moving AI map, " + Describe(map::LoadMovingAiMap(file));
  if (extension == ".scen") {
    const auto problems = map::LoadScen(file);
    const std::string map_file = map::ResolveScenMap(file, problems);
    const map::OccupancyGrid grid = map::LoadMovingAiMap(map_file);
    map::CheckScenAgainstMap(problems, grid, file);
    return "Moving AI scenarios, " + std::to_string(problems.size()) + " queries on " + map_file;
  }
  if (extension == ".yaml" || extension == ".yml") {
    // A ROS map_server file has an 'image' key and no 'start'; anything else is a scenario.
    const map::YamlDocument document = map::LoadYamlFile(file);
    if (document.root["image"] && !document.root["start"]) {
      return "ROS map, " + Describe(map::LoadRosMap(file));
    }
    std::vector<scenario::Override> overrides;
    for (const std::string& text : options.overrides) overrides.push_back({text});
    const scenario::LoadedScenario loaded = scenario::ReadScenario(document, overrides);
    return "scenario '" + loaded.scenario.name + "', " + Describe(loaded.grid);
  }
  throw InputError(Problem{SourceLocation{file, 0, 0}, "", "",
                           "unknown file kind: expected .yaml (scenario or ROS map), .map or "
                           ".scen"});
}

}  // namespace

int RunValidate(const ValidateOptions& options) {
  int exit_code = 0;
  for (const std::string& file : options.files) {
    try {
      const std::string what = ValidateOne(file, options);
      std::cout << "OK " << file << " (" << what << ")\n";
    } catch (const InputError& error) {
      std::cerr << error.what() << "\n";
      exit_code = 2;
    }
  }
  return exit_code;
}

}  // namespace navbed::cli
