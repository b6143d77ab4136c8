# CrowdNav's square crossing (Chen et al. 2019): five pedestrians (radius 0.3 m, 1 m/s, ORCA,
# not seeing the robot) each start in one half of a 10 m square and walk to a point of the
# other half; the robot crosses from (0, -4) to (0, 4) in 25 s with ground-truth tracks and
# prediction, as in circle_crossing.yaml.
name: square-crossing
seed: 1
map:
  resolution_m: 0.1
  extent: {origin_m: [-6, -6], size_m: [12, 12]}
start: {x_m: 0.0, y_m: -4.0, yaw_rad: 1.5707963267948966}
goal: {x_m: 0.0, y_m: 4.0, tolerance_m: 0.3}
robot: {radius_m: 0.3, max_speed_mps: 1.0, max_yaw_rate_radps: 2.0, max_accel_mps2: 1.0,
        max_yaw_accel_radps2: 3.0}
lidar: {beams: 360, range_m: 6.0, rate_hz: 10}
crowd:
  model: orca
  robot_visible: false
  radius_m: 0.3
  preferred_speed_mps: 1.0
  square: {count: 5, width_m: 10.0}
tracker: {source: truth, rate_hz: 10}
planner:
  critics:
    - {name: heading, weight: 0.3}
    - {name: velocity, weight: 0.2}
    - {name: path, weight: 0.3}
    - {name: clearance, weight: 0.2}
    - {name: time_to_collision, weight: 0.5}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 25}
