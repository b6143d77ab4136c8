# Moving obstacles crossing the path on the paper's 20x20 map: three cylinders walk back and
# forth across the diagonal the robot takes (0.3 to 0.5 m/s), one box slides and bounces,
# and two unknown static obstacles sit on the first path. The DWA sees the movers only as
# the lidar's latest returns (no prediction), so this tests reaction, not anticipation.
# (With the third walker's far end against the east border, at (19, 15.5), it pinned the
# robot there in 2 of 20 seeds: a body that walks into the robot's way faster than the robot
# can leave is beyond a DWA without prediction; see the README's limits.)
name: crossing-paths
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
    motion: {type: waypoints, points_m: [[12.5, 18.5], [17.0, 15.0]], speed_mps: 0.5, loop: pingpong}
  - shape: box
    radius_m: 0.25
    motion: {type: linear, position_m: [6.5, 10.5], velocity_mps: [0.25, -0.15]}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 150}
