# A body that does not avoid comes down a 1 m corridor towards the robot (the paper's bouncing
# bodies in its lanes): a robot that stops for it in the corridor is walked into. With
# tracks, the fusion planner yields (control/refuge.hpp): it drives into the alcove, waits
# there until the body has passed, and goes on. With `--set planner.yield=false` it stops in
# the corridor and is hit (RunEpisode.ABodyComingDownACorridorIsYieldedToInTheAlcove).
name: yield-alcove
seed: 1
map:
  resolution_m: 1.0
  rows: |
    ##############
    ######.#######
    ######.#######
    ..............
    ##############
start: {x_m: 1.5, y_m: 1.5, yaw_rad: 0.0}
goal: {x_m: 12.5, y_m: 1.5, tolerance_m: 0.3}
dynamic_obstacles:
  - shape: cylinder
    radius_m: 0.25
    motion: {type: waypoints, points_m: [[13.5, 1.5], [0.5, 1.5]], speed_mps: 0.4, loop: once}
tracker: {source: truth, rate_hz: 10}
sim: {physics_hz: 240, control_hz: 10, time_limit_s: 90}
