# The paper family with moving obstacles as well (the second set of the paper's comparative
# experiment, tools/experiments/paper_fusion.sh; kept out of scenarios/, whose every file the
# regression suite requires to arrive): every seed draws its own 20x20 map (20%
# blocked) and 3 to 8 unknown obstacles on the first path, and three bodies move about: two
# slide at constant velocity and bounce off walls, one wanders (its own seeded stream). The
# bodies do not avoid the robot.
name: paper-random-20x20-moving
seed: 1
map:
  resolution_m: 1.0
  random: {width: 20, height: 20, blocked: 0.2}
start: {x_m: 1.5, y_m: 1.5, yaw_rad: 0.0}
goal: {x_m: 18.5, y_m: 18.5, tolerance_m: 0.3}
unknown_obstacles: {random_on_path: 3, random_on_path_max: 8}
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.25
    motion: {type: linear, position_m: [10.5, 5.5], velocity_mps: [0.25, 0.3]}
  - shape: box
    radius_m: 0.25
    motion: {type: linear, position_m: [5.5, 12.5], velocity_mps: [-0.3, 0.2]}
  - shape: cylinder
    radius_m: 0.25
    motion: {type: random_walk, position_m: [14.5, 14.5], area_m: [[10.0, 10.0], [19.0, 19.0]],
             speed_mps: 0.3, turn_interval_s: 2.0}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 120}
