# A known failure of the reactive DWA, now a regression case: scenarios/dynamic/crossing_paths.yaml
# with the third walker's far end against the east border, at (19, 15.5), where it pinned the
# reactive robot against the wall in 2 of 20 seeds (a body walking into the robot's way faster
# than the robot can leave). With the walkers' tracks (ground truth) and prediction the robot
# keeps out of its way.
name: pinned-walker
seed: 5
map:
  resolution_m: 1.0
  rows: |
    ....................
    ....................
    ...##.......###.....
    ...##.........#.....
    ......#####...#..#..
    ..........#......#..
    .###......#......#..
    ...#......#####..#..
    ...#.............#..
    ...#....##..........
    ........##....###...
    ..............#.....
    .....####.....#.....
    ........#.....#.##..
    ..##....#.......#...
    ..#.....#####...#...
    ..#.............#...
    ..#....##...........
    .......##...........
    ....................
start: {x_m: 1.5, y_m: 1.5, yaw_rad: 0.0}
goal: {x_m: 18.5, y_m: 18.5, tolerance_m: 0.3}
unknown_obstacles: {random_on_path: 2}
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.25
    motion: {type: waypoints, points_m: [[4.5, 8.5], [9.5, 3.0]], speed_mps: 0.4, loop: pingpong}
  - shape: cylinder
    radius_m: 0.25
    motion: {type: waypoints, points_m: [[11.5, 14.0], [16.0, 10.5]], speed_mps: 0.3, loop: pingpong}
  - shape: cylinder
    radius_m: 0.25
    motion: {type: waypoints, points_m: [[12.5, 18.5], [19.0, 15.5]], speed_mps: 0.5, loop: pingpong}
  - shape: box
    radius_m: 0.25
    motion: {type: linear, position_m: [6.5, 10.5], velocity_mps: [0.25, -0.15]}
tracker: {source: truth, rate_hz: 10}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 150}
