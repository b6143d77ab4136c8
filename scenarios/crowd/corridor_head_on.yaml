# A known failure of the reactive DWA, now a regression case: scenarios/corridor/oncoming.yaml
# with the walker 0.2 m off the robot's line (y = 2.2) instead of 0.3 m. Without prediction the
# robot meets it head-on and the walker walks into the stopped robot; with the walker's track
# (ground truth) and prediction the robot steps aside early and arrives.
name: corridor-head-on
seed: 2
map:
  resolution_m: 0.5
  rows: |
    ##############################################################
    #............................................................#
    #............................................................#
    #............................................................#
    #............................................................#
    #............................................................#
    #............................................................#
    ##############################################################
start: {x_m: 1.5, y_m: 2.0, yaw_rad: 0.0}
goal: {x_m: 29.5, y_m: 2.0, tolerance_m: 0.3}
unknown_obstacles: {cells: [[50, 3]]}
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.3
    motion: {type: waypoints, points_m: [[28.0, 2.2], [3.0, 2.2]], speed_mps: 0.5, loop: once}
tracker: {source: truth, rate_hz: 10}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 90}
