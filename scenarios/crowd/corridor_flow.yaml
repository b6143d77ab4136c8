# A corridor with oncoming and overtaking walkers: 30 m long, 3.6 m wide (the map's border is
# its walls). Four pedestrians come towards the robot from the far end at 0.8-1.2 m/s, two walk
# ahead of it in its own direction at 0.3-0.5 m/s, to be overtaken; each seed draws their
# starts, goals and speeds (crowd.flows). The pedestrians run ORCA and see the robot; the
# planner has their tracks (ground truth) and predicts them.
# Variants: crowd.robot_visible=false, tracker.source=lidar, tracker.source=none.
name: corridor-flow
seed: 1
map:
  resolution_m: 0.1
  extent: {origin_m: [0, 0], size_m: [30, 3.6]}
start: {x_m: 1.0, y_m: 1.8, yaw_rad: 0.0}
goal: {x_m: 29.0, y_m: 1.8, tolerance_m: 0.3}
robot: {radius_m: 0.3, max_speed_mps: 1.0, max_yaw_rate_radps: 2.0, max_accel_mps2: 1.0,
        max_yaw_accel_radps2: 3.0}
lidar: {beams: 360, range_m: 6.0, rate_hz: 10}
crowd:
  model: orca
  robot_visible: true
  radius_m: 0.3
  preferred_speed_mps: 1.0
  flows:
    - {count: 4, from_m: [[20, 0.5], [29.5, 3.1]], to_m: [[0.5, 0.5], [4, 3.1]],
       min_speed_mps: 0.8, max_speed_mps: 1.2}
    - {count: 2, from_m: [[3, 0.5], [9, 3.1]], to_m: [[27, 0.5], [29.5, 3.1]],
       min_speed_mps: 0.3, max_speed_mps: 0.5}
tracker: {source: truth, rate_hz: 10}
planner:
  critics:
    - {name: heading, weight: 0.3}
    - {name: velocity, weight: 0.2}
    - {name: path, weight: 0.3}
    - {name: clearance, weight: 0.2}
    - {name: time_to_collision, weight: 0.5}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 90}
