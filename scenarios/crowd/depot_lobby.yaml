# A dense lobby on a real map (Nav2's depot.pgm, 0.05 m cells, 30 m x 15 m; assets/maps/rosmaps):
# 24 pedestrians (ORCA, seeing the robot) cross a 9 m square of its open west half back and
# forth (CrowdNav's square crossing, walked in ping-pong), among its pillars; the robot crosses
# the square from south to north with the pedestrians' tracks (ground truth) and prediction.
name: depot-lobby
seed: 1
map:
  file: ../../assets/maps/rosmaps/depot.yaml
start: {x_m: 5.0, y_m: 1.5, yaw_rad: 1.5707963267948966}
goal: {x_m: 5.0, y_m: 13.5, tolerance_m: 0.3}
robot: {radius_m: 0.3, max_speed_mps: 1.0, max_yaw_rate_radps: 2.0, max_accel_mps2: 1.0,
        max_yaw_accel_radps2: 3.0}
lidar: {beams: 360, range_m: 6.0, rate_hz: 10}
crowd:
  model: orca
  robot_visible: true
  radius_m: 0.3
  preferred_speed_mps: 1.0
  spawned_route_end: pingpong
  square: {count: 24, width_m: 9.0, center_m: [6.5, 7.5]}
tracker: {source: truth, rate_hz: 10}
planner:
  critics:
    - {name: heading, weight: 0.3}
    - {name: velocity, weight: 0.2}
    - {name: path, weight: 0.3}
    - {name: clearance, weight: 0.2}
    - {name: time_to_collision, weight: 0.5}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 60}
