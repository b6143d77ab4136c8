# Benchmarks: plain timing harnesses that compare alternatives in one run and print figures
# (never asserted: timing belongs here, not in tests). Run them through the scripts beside
# this file, which build Release first.
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE navbed_planning navbed_options)
target_compile_definitions(planning_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(paper_table_bench paper_table_bench.cpp)
target_link_libraries(paper_table_bench PRIVATE navbed_planning navbed_options)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE navbed_sim navbed_scenario navbed_options)
target_compile_definitions(world_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(episode_bench episode_bench.cpp)
target_link_libraries(episode_bench PRIVATE navbed_episode navbed_options)
target_compile_definitions(episode_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE navbed_episode navbed_render navbed_options)
target_compile_definitions(render_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(step_env_bench step_env_bench.cpp)
target_link_libraries(step_env_bench PRIVATE navbed_episode Threads::Threads navbed_options)
target_compile_definitions(step_env_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(parallel_ceiling parallel_ceiling.cpp)
target_link_libraries(parallel_ceiling PRIVATE Threads::Threads navbed_options)

add_executable(scan_tracker_bench scan_tracker_bench.cpp)
target_link_libraries(scan_tracker_bench PRIVATE navbed_sim navbed_control navbed_options)

add_executable(lidar_bench lidar_bench.cpp)
target_link_libraries(lidar_bench PRIVATE navbed_sim navbed_scenario navbed_options)
target_compile_definitions(lidar_bench PRIVATE NAVBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE navbed_map navbed_scenario navbed_options)
