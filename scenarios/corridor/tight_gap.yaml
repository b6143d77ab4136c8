# A wall with one gap the robot fits through with 2 cm to spare on each side (0.44 m for the
# 0.2 m disc; the map's 0.01 m cells make the wall's edges exact, and so the rolling window's
# clearance at most a cell short). No path keeps the footprint's 5 cm margin: the global planner
# takes a tight passage (FusionConfig::tight_margin_m, 5 mm; searched so that it keeps the
# margin up to the gap and crosses it straight), and the local planner checks the disc with
# that margin near it, at no more than 0.25 m/s. With planner.tight_margin_m: 0 there is no
# path (tests/episode/episode_runner_test.cpp, which also comes at the gap from 0.5 m off its
# line).
name: tight-gap
seed: 1
map:
  resolution_m: 0.01
  extent: {origin_m: [0, 0], size_m: [5, 3]}
  shapes:
    boxes:
      - {center_m: [2.5, 0.64], size_m: [0.2, 1.28], yaw_rad: 0}
      - {center_m: [2.5, 2.36], size_m: [0.2, 1.28], yaw_rad: 0}
start: {x_m: 0.8, y_m: 1.5, yaw_rad: 0.0}
goal: {x_m: 4.2, y_m: 1.5, tolerance_m: 0.2}
robot: {radius_m: 0.2}
sim: {time_limit_s: 40}
