# Moving and appearing obstacles on the paper's 20x20 map (every motion type navbed has):
#  - a cylinder walking back and forth across the middle (waypoints, pingpong);
#  - a box sliding at constant velocity that bounces off walls (linear);
#  - a cylinder wandering inside a 4 m x 4 m area (random_walk, its own seeded stream);
#  - a box that appears in the robot's way when the robot comes within 3 m (appear);
#  - a cylinder that appears at t = 20 s (appear).
name: moving-and-appearing
seed: 11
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
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.3
    motion: {type: waypoints, points_m: [[5.5, 8.5], [15.5, 8.5]], speed_mps: 0.4, loop: pingpong}
  - shape: box
    radius_m: 0.25
    motion: {type: linear, position_m: [12.5, 2.5], velocity_mps: [0.3, 0.2]}
  - shape: cylinder
    radius_m: 0.25
    motion: {type: random_walk, position_m: [16.0, 14.0], area_m: [[14.0, 12.0], [18.0, 16.0]],
             speed_mps: 0.3, turn_interval_s: 2.0}
  - shape: box
    radius_m: 0.4
    motion: {type: appear, position_m: [9.5, 11.5], within_m: 3.0}
  - shape: cylinder
    radius_m: 0.3
    motion: {type: appear, position_m: [17.5, 17.0], at_s: 20.0}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 120}
