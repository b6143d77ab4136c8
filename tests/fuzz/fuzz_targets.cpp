#include "fuzz_targets.hpp"

#include <exception>
#include <string>

#include "core/error.hpp"
#include "map/map_io.hpp"
#include "map/moving_ai_scen.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::fuzz {

void MovingAiMap(std::string_view input) {
  const map::OccupancyGrid grid = map::ParseMovingAiMap(input, "fuzz.map");
  if (grid.width() < 1 || grid.height() < 1) throw std::logic_error("accepted an empty map");
}

void RosMap(std::string_view input) {
  const std::size_t split = input.find(kRosMapSeparator);
  const std::string yaml(input.substr(0, split));
  const std::string_view image =
      split == std::string_view::npos ? std::string_view{}
                                      : input.substr(split + kRosMapSeparator.size());
  const map::OccupancyGrid grid = map::ParseRosMap(yaml, image, "fuzz.yaml");
  if (grid.width() < 1 || grid.height() < 1) throw std::logic_error("accepted an empty map");
}

void MovingAiScen(std::string_view input) { map::ParseScen(input, "fuzz.scen"); }

void Scenario(std::string_view input) {
  scenario::ParseScenario(std::string(input), NAVBED_SOURCE_DIR "/scenarios/paper/fuzz.yaml");
}

std::optional<std::string> CheckOne(Target target, std::string_view input) {
  try {
    target(input);
  } catch (const InputError& error) {
    if (error.problems().empty()) return "an InputError without a problem";
    for (const Problem& problem : error.problems()) {
      const std::string line = problem.ToString();
      if (line.empty() || line.find('\n') != std::string::npos) {
        return "a problem that is not one line: '" + line + "'";
      }
    }
  } catch (const std::exception& error) {
    return std::string("an exception other than InputError: ") + error.what();
  } catch (...) {
    return "an exception of unknown type";
  }
  return std::nullopt;
}

}  // namespace navbed::fuzz
