# A corridor 3 m wide and 30 m long with an obstacle walking towards the robot along it
# (0.5 m/s, 0.3 m off the robot's line), and an unknown box on the path near the far end.
# The robot must step aside by about half a metre without touching the walls or the walker.
# Known limit: the DWA has no motion prediction, so a walker 0.2 m off the robot's line
# (y = 2.2) is met head-on and walks into the stopped robot (the walker's fault, but not an
# arrival); see the README's limits.
name: corridor-oncoming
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
    motion: {type: waypoints, points_m: [[28.0, 2.3], [3.0, 2.3]], speed_mps: 0.5, loop: once}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 90}
