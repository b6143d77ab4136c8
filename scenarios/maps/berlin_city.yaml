# A large Moving AI map: Berlin_0_256 (256x256 city streets; assets/maps/movingai) at 0.5 m
# per cell, a 128 m square, crossed from the south edge to the north-east corner (about 160 m).
# The rolling window uses 0.1 m cells here, so the known map's fine field stays at 1.6 M cells.
name: berlin-city
seed: 1
map:
  file: ../../assets/maps/movingai/Berlin_0_256.map
  resolution_m: 0.5
start: {x_m: 18.25, y_m: 0.75}
goal: {x_m: 127.25, y_m: 127.25}
planner:
  global: jps
  window: {resolution_m: 0.1}
sim: {time_limit_s: 400}
