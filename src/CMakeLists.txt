navbed_module(core
  SOURCES core/error.cpp core/file_io.cpp core/footprint.cpp core/rng.cpp core/text.cpp
  DEPS Eigen3::Eigen)
navbed_module(map
  SOURCES map/block_grid.cpp map/connectivity.cpp map/distance_field.cpp map/incremental_inflation.cpp map/map_io.cpp map/moving_ai_scen.cpp
          map/npy.cpp map/occupancy_grid.cpp map/rectangles.cpp map/sdf_world.cpp map/shapes.cpp
          map/yaml_document.cpp
  DEPS navbed_core
  PRIVATE_DEPS yaml-cpp PkgConfig::TINYXML2)
navbed_module(scenario
  SOURCES scenario/field_rules.cpp scenario/scenario_io.cpp scenario/world_import.cpp
  DEPS navbed_map navbed_control navbed_crowd
  PRIVATE_DEPS yaml-cpp)
navbed_module(planning
  SOURCES planning/grid_search.cpp planning/jump_point.cpp planning/line_of_sight.cpp
          planning/path_metrics.cpp planning/planners.cpp planning/smoothing.cpp
          planning/theta_star.cpp
  DEPS navbed_map)
navbed_module(control
  SOURCES control/critic_registry.cpp control/critics/clearance_critic.cpp
          control/critics/heading_critic.cpp control/critics/obstacle_distance_critic.cpp control/critics/path_critic.cpp control/critics/time_to_collision_critic.cpp
          control/critics/velocity_critic.cpp control/dwa_planner.cpp control/dynamic_window.cpp
          control/fusion_planner.cpp control/local_planner.cpp control/local_planner_registry.cpp
          control/manoeuvre.cpp control/path_tracker.cpp control/progress.cpp control/recovery.cpp
          control/refuge.cpp
          control/rolling_window.cpp control/rollout.cpp control/rpp_planner.cpp control/scan_tracker.cpp
  DEPS navbed_planning)
# Pedestrians (no Bullet): the agents, their models and the static world they see.
navbed_module(crowd
  SOURCES crowd/crowd.cpp crowd/linear_program.cpp crowd/model_registry.cpp crowd/orca.cpp
          crowd/social_force.cpp crowd/spawn.cpp crowd/static_obstacles.cpp
  DEPS navbed_map)
navbed_module(sim
  SOURCES sim/bullet_info.cpp sim/grid_lidar.cpp sim/lidar.cpp sim/motion.cpp
          sim/sensor.cpp sim/unknown_obstacles.cpp sim/wheel_motors.cpp sim/world.cpp
  DEPS navbed_crowd navbed_map
  PRIVATE_DEPS PkgConfig::BULLET)

# The only module that includes GL: OSMesa alone (never -lGL beside it), loaded when it first
# renders (its headers only at build time), libpng, and the ffmpeg program at run time.
navbed_module(render
  SOURCES render/font.cpp render/image_io.cpp render/renderer.cpp render/scene.cpp
  DEPS navbed_map
  PRIVATE_DEPS PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(navbed_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(navbed_render PRIVATE NAVBED_OSMESA_SONAME="${NAVBED_OSMESA_SONAME}")

navbed_module(episode
  SOURCES episode/batch.cpp episode/components.cpp episode/episode_io.cpp episode/episode_runner.cpp
          episode/metrics.cpp episode/replay.cpp episode/report.cpp episode/social_metrics.cpp
          episode/statistics.cpp episode/step_env.cpp episode/world_builder.cpp
  DEPS navbed_scenario navbed_sim navbed_control navbed_render nlohmann_json::nlohmann_json Threads::Threads)

add_executable(navbed cli/main.cpp cli/batch_command.cpp cli/import_command.cpp cli/interrupt.cpp cli/plan_command.cpp cli/plan_figure.cpp cli/run_command.cpp
               cli/scen_command.cpp
               cli/validate_command.cpp)
target_link_libraries(navbed PRIVATE navbed_episode navbed_render navbed_scenario navbed_planning navbed_sim CLI11::CLI11
                      nlohmann_json::nlohmann_json navbed_options)
target_compile_definitions(navbed PRIVATE NAVBED_VERSION="${PROJECT_VERSION}")
