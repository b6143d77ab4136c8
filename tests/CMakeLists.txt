include(GoogleTest)

# navbed_test(NAME SOURCES... DEPS... [LABELS...]): one gtest executable; each TEST becomes a
# ctest test. Tests find the repository through NAVBED_SOURCE_DIR and the CLI through
# NAVBED_BINARY, so they run from any working directory.
function(navbed_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main navbed_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NAVBED_BINARY="$<TARGET_FILE:navbed>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # Labels are set by a script of our own that ctest runs after the discovered tests' script:
  # gtest_discover_tests(PROPERTIES LABELS "a;b") keeps only the first label (CMake 3.25,
  # https://gitlab.kitware.com/cmake/cmake/-/issues/17812). <name>_TESTS is its test list.
  set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${labels_script}"
    "if(DEFINED ${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"unit;${ARG_LABELS}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
endfunction()

navbed_test(core_test
  SOURCES core/rng_test.cpp core/core_test.cpp
  DEPS navbed_core)
navbed_test(map_test
  SOURCES map/distance_field_test.cpp map/map_io_test.cpp map/moving_ai_scen_test.cpp
          map/import_test.cpp map/rectangles_test.cpp map/incremental_inflation_test.cpp
          map/grid_traversal_test.cpp map/block_grid_test.cpp
          map/connectivity_test.cpp map/occupancy_grid_test.cpp
  DEPS navbed_map)
navbed_test(scenario_test
  SOURCES scenario/scenario_io_test.cpp
  DEPS navbed_scenario)
navbed_test(cli_test
  SOURCES cli/import_cli_test.cpp cli/validate_cli_test.cpp cli/run_cli_test.cpp
  DEPS navbed_core
  LABELS cli)
add_dependencies(cli_test navbed)
navbed_test(planning_test
  SOURCES planning/planners_test.cpp planning/smoothing_test.cpp
  DEPS navbed_planning
  LABELS planning)
navbed_test(crowd_test
  SOURCES crowd/crowd_test.cpp
  DEPS navbed_crowd
  LABELS crowd)
navbed_test(sim_test
  SOURCES sim/crowd_world_test.cpp sim/grid_lidar_test.cpp sim/lidar_test.cpp sim/sensor_test.cpp sim/unknown_obstacles_test.cpp
          sim/wheel_motors_test.cpp sim/world_test.cpp
  DEPS navbed_sim navbed_scenario Threads::Threads
  LABELS sim)
navbed_test(episode_test
  SOURCES episode/episode_runner_test.cpp episode/scan_tracker_test.cpp episode/social_metrics_test.cpp
          episode/world_builder_test.cpp
  DEPS navbed_episode
  LABELS episode)
navbed_test(regression_test
  SOURCES episode/regression_test.cpp episode/golden_hashes_test.cpp
  DEPS navbed_episode Threads::Threads
  LABELS "episode;regression")
navbed_test(control_test
  SOURCES control/critics_test.cpp control/dwa_test.cpp control/fusion_parts_test.cpp
          control/fusion_planner_test.cpp control/manoeuvre_test.cpp control/prediction_test.cpp
          control/local_planners_test.cpp control/rolling_window_test.cpp control/refuge_test.cpp
  DEPS navbed_control
  LABELS control)
navbed_test(render_test
  SOURCES render/render_test.cpp
  DEPS navbed_render
  LABELS render)
add_dependencies(render_test navbed)
navbed_test(batch_test
  SOURCES episode/batch_test.cpp
  DEPS navbed_episode
  LABELS "episode;batch")
add_dependencies(batch_test navbed)
navbed_test(fuzz_corpus_test
  SOURCES fuzz/corpus_replay_test.cpp fuzz/fuzz_targets.cpp
  DEPS navbed_map navbed_scenario
  LABELS fuzz)

# Lint: the layers of docs/design.md (tools/check_layers), and the checker rejecting a tree
# that breaks them (tests/lint/bad_layers: an upward include and Bullet outside sim).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME lint.layers COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers ${PROJECT_SOURCE_DIR})
add_test(NAME lint.layers_checker_rejects_violations
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers ${CMAKE_CURRENT_SOURCE_DIR}/lint/bad_layers)
set_tests_properties(lint.layers_checker_rejects_violations PROPERTIES WILL_FAIL TRUE)
set_tests_properties(lint.layers lint.layers_checker_rejects_violations PROPERTIES LABELS "unit;lint")

# tools/barn/mirror.py (a BARN world's mirror image) against geometry; it starts navbed (label cli).
add_test(NAME tools.barn_mirror COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/barn/mirror_test.py $<TARGET_FILE:navbed>)
set_tests_properties(tools.barn_mirror PROPERTIES LABELS "unit;cli")

# navbed does not link OSMesa: the renderer loads it when it first renders (14 ms of every
# process's start-up otherwise, src/render/renderer.cpp); label cli, as it needs the program.
add_test(NAME lint.osmesa_loaded_on_demand
         COMMAND sh -c "objdump -p \"$1\" | grep -q NEEDED && ! objdump -p \"$1\" | grep -q 'NEEDED.*OSMesa'"
                 sh $<TARGET_FILE:navbed>)
set_tests_properties(lint.osmesa_loaded_on_demand PROPERTIES LABELS "unit;cli")

# Slurm (label slurm): the sweep on a throwaway local cluster equals one navbed batch, and a
# cancelled task resubmitted resumes (tools/slurm/test; installs slurm-wlm and munge when
# missing; about 30 s; skipped without root or password-less sudo). Alone: it uses the cores.
add_test(NAME slurm.sweep_on_a_local_cluster COMMAND ${PROJECT_SOURCE_DIR}/tools/slurm/test $<TARGET_FILE:navbed>)
set_tests_properties(slurm.sweep_on_a_local_cluster PROPERTIES LABELS "slurm" RUN_SERIAL TRUE TIMEOUT 600
                     SKIP_RETURN_CODE 77)

# Browser (label browser): the HTML report and a replay page opened by headless chromium from
# files, their DOM checked after the scripts ran (tools/browser_test; about 10 s).
add_test(NAME browser.report_and_replay COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/browser_test $<TARGET_FILE:navbed>)
set_tests_properties(browser.report_and_replay PROPERTIES LABELS "browser" TIMEOUT 300)

# The Python package (python/navbed) with pytest from Debian, against the CLI; and its examples
# on a short budget, their outputs checked (tests/python/test_examples.py).
if(NAVBED_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES LABELS "unit;python" TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NAVBED_BINARY=$<TARGET_FILE:navbed>;MPLBACKEND=Agg")
endif()
if(NAVBED_PYTHON)
  # cmake --install into a scratch prefix, then import from there (and not from the build tree).
  set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/python_install)
  add_test(NAME python.install_and_import
           COMMAND sh -c "rm -rf '${install_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${install_prefix}' >/dev/null && cd / && PYTHONPATH='${install_prefix}/${NAVBED_PYTHON_INSTALL_DIR}' '${Python_EXECUTABLE}' -c 'import sys, navbed; assert navbed.__file__.startswith(sys.argv[1]), navbed.__file__; print(navbed.run(sys.argv[2])[\"outcome\"])' '${install_prefix}' '${PROJECT_SOURCE_DIR}/scenarios/paper/static_20x20.yaml'")
  set_tests_properties(python.install_and_import PROPERTIES LABELS "unit;python" PASS_REGULAR_EXPRESSION "arrived")
endif()
