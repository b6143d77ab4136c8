# The same wall for BARN's Jackal (0.42 m x 0.33 m): a gap of 0.37 m, 2 cm to spare on each side
# of the rectangle driven square through it, started in line with the gap (a rectangle that
# must first line up with such a gap is not yet handled: docs/limits.md). The BARN settings
# otherwise, with the map known.
name: tight-gap-jackal
seed: 1
map:
  resolution_m: 0.01
  extent: {origin_m: [0, 0], size_m: [5, 3]}
  shapes:
    boxes:
      - {center_m: [2.5, 0.6575], size_m: [0.2, 1.315], yaw_rad: 0}
      - {center_m: [2.5, 2.3425], size_m: [0.2, 1.315], yaw_rad: 0}
start: {x_m: 0.8, y_m: 1.5, yaw_rad: 0}
goal: {x_m: 4.2, y_m: 1.5, tolerance_m: 0.2}
robot: {footprint_m: [[-0.21, -0.165], [0.21, -0.165], [0.21, 0.165], [-0.21, 0.165]],
        max_speed_mps: 2.0, max_yaw_rate_radps: 2.0,
        max_accel_mps2: 2.0, max_yaw_accel_radps2: 4.0, wheel_radius_m: 0.098,
        wheel_base_m: 0.37}
lidar: {beams: 720, fov_rad: 4.71238898038469, range_m: 30.0, rate_hz: 20}
planner:
  window: {memory: true}
  critics:
    - {name: heading, weight: 0.3}
    - {name: velocity, weight: 0.2}
    - {name: path, weight: 0.3}
    - {name: obstacle_distance, weight: 0.2}
sim: {time_limit_s: 40}
