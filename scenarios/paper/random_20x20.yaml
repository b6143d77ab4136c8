# The paper family (section 4.2, "a randomly changing environment"): every seed draws its own
# 20x20 map of 1 m cells (20% blocked, redrawn until the robot can get through), plans with
# the improved A*, then puts 3 to 8 unknown obstacles (the count drawn from the seed too) on
# that first path. The lidar must find them and the fusion must go around them. The
# regression suite runs 200 seeds of it and requires at least 99% collision-free arrivals.
name: paper-random-20x20
seed: 1
map:
  resolution_m: 1.0
  random: {width: 20, height: 20, blocked: 0.2}
start: {x_m: 1.5, y_m: 1.5, yaw_rad: 0.0}
goal: {x_m: 18.5, y_m: 18.5, tolerance_m: 0.3}
robot: {radius_m: 0.2, max_speed_mps: 1.0, max_yaw_rate_radps: 2.0, max_accel_mps2: 1.0,
        max_yaw_accel_radps2: 3.0, wheel_radius_m: 0.05, wheel_base_m: 0.3}
lidar: {beams: 360, range_m: 6.0, rate_hz: 10, noise_std_m: 0.0}
planner:
  global: improved
  local: dwa
  dwa: {heading: 0.3, velocity: 0.2, path: 0.3, clearance: 0.2}
unknown_obstacles: {random_on_path: 3, random_on_path_max: 8}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 120}
