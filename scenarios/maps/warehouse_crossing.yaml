# A real warehouse map (Nav2's warehouse.pgm, 0.03 m cells; assets/maps/rosmaps) with a
# cylinder that walks back and forth across the cross aisle (y = -1 m) the robot must use.
name: warehouse-crossing
seed: 3
map:
  file: ../../assets/maps/rosmaps/warehouse.yaml
start: {x_m: -5.6, y_m: -20.0, yaw_rad: 1.5708}
goal: {x_m: 0.4, y_m: 13.5, tolerance_m: 0.3}
robot: {radius_m: 0.25, max_speed_mps: 0.8}
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.3
    motion: {type: waypoints, points_m: [[-8.0, -1.0], [2.0, -1.0]], speed_mps: 0.4, loop: pingpong}
sim: {time_limit_s: 180}
