#pragma once
/// The fuzz targets: one function per reader of user input, each taking the raw bytes of one
/// input. libFuzzer drives them in the `fuzz` preset (tools/fuzz); the ordinary test suite
/// replays the committed corpus through the same functions (corpus_replay_test.cpp), so a
/// crash once found stays fixed under every build, the sanitizer build included.
///
/// The contract each target checks: an input is either accepted, or rejected with an
/// InputError whose every problem is one non-empty line. Any other exception, a crash, a
/// sanitizer report or a hang (libFuzzer's -timeout) is a finding.

#include <optional>
#include <string>
#include <string_view>

namespace navbed::fuzz {

using Target = void (*)(std::string_view input);

/// Moving AI `.map` text (map::ParseMovingAiMap).
void MovingAiMap(std::string_view input);
/// A ROS map_server map: the YAML's text, then a line "#pgm", then the PGM's bytes
/// (map::ParseRosMap; without the separator the whole input is the YAML and the image empty).
void RosMap(std::string_view input);
/// Moving AI `.scen` text (map::ParseScen).
void MovingAiScen(std::string_view input);
/// A scenario file (scenario::ParseScenario), read as if it stood in scenarios/paper/, so
/// relative map names resolve as they do for the shipped scenarios.
void Scenario(std::string_view input);

/// Runs `target` on `input`: nullopt when it accepted the input or rejected it with an
/// InputError of one-line problems, else what went wrong (a crash or hang is not caught).
std::optional<std::string> CheckOne(Target target, std::string_view input);

struct NamedTarget {
  const char* name;  ///< also the corpus folder's name: tests/fuzz/corpus/<name>
  Target target;
};
inline constexpr NamedTarget kTargets[] = {
    {"moving_ai_map", MovingAiMap},
    {"ros_map", RosMap},
    {"moving_ai_scen", MovingAiScen},
    {"scenario", Scenario},
};

/// The separator between the YAML and the PGM in a ros_map input.
inline constexpr std::string_view kRosMapSeparator = "\n#pgm\n";

}  // namespace navbed::fuzz
