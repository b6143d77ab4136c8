# libFuzzer targets (preset `fuzz`, clang only; tools/fuzz runs them). One executable per
# reader: fuzz_<name>, with the target function fuzz_targets.hpp names.
foreach(target MovingAiMap RosMap MovingAiScen Scenario)
  string(REGEX REPLACE "([a-z])([A-Z])" "\\1_\\2" snake "${target}")
  string(TOLOWER "fuzz_${snake}" executable)
  add_executable(${executable} fuzz_main.cpp fuzz_targets.cpp)
  target_link_libraries(${executable} PRIVATE navbed_map navbed_scenario navbed_options)
  target_compile_definitions(${executable} PRIVATE NAVBED_FUZZ_TARGET=${target}
                             NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${executable} PRIVATE -fsanitize=fuzzer)
endforeach()
