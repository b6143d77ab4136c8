# The paper's 20x20 map (scenarios/paper/static_20x20.yaml) with four pedestrians that react:
# each walks back and forth along one of the map's open lanes that cross the robot's way (two
# rows, two columns), from a uniform point at one end to a uniform point at the other, at
# 0.4-0.8 m/s drawn per seed (crowd.flows). ORCA, seeing the robot; the planner has their tracks
# (ground truth) and predicts them; the paper's robot (radius 0.2 m) and its four critics, with
# time_to_collision.
# Variants: crowd.robot_visible=false, tracker.source=lidar, tracker.source=none.
name: paper-walkers-20x20
seed: 1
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
robot: {radius_m: 0.2}
crowd:
  model: orca
  robot_visible: true
  radius_m: 0.25
  spawned_route_end: pingpong
  flows:
    - {count: 1, from_m: [[4.3, 11.4], [5.5, 11.6]], to_m: [[15.5, 11.4], [16.7, 11.6]],
       min_speed_mps: 0.4, max_speed_mps: 0.8}
    - {count: 1, from_m: [[12.5, 8.4], [13.7, 8.6]], to_m: [[0.3, 8.4], [1.5, 8.6]],
       min_speed_mps: 0.4, max_speed_mps: 0.8}
    - {count: 1, from_m: [[13.4, 0.3], [13.6, 1.5]], to_m: [[13.4, 10.5], [13.6, 11.7]],
       min_speed_mps: 0.4, max_speed_mps: 0.8}
    - {count: 1, from_m: [[5.4, 18.5], [5.6, 19.7]], to_m: [[5.4, 8.3], [5.6, 9.5]],
       min_speed_mps: 0.4, max_speed_mps: 0.8}
tracker: {source: truth, rate_hz: 10}
planner:
  critics:
    - {name: heading, weight: 0.3}
    - {name: velocity, weight: 0.2}
    - {name: path, weight: 0.3}
    - {name: clearance, weight: 0.2}
    - {name: time_to_collision, weight: 0.5}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 120}
