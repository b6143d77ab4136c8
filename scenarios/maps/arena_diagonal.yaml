# A Moving AI benchmark map (Dragon Age: Origins "arena", 49x49; assets/maps/movingai) at
# 1 m per cell, crossed corner to corner.
name: arena-diagonal
map:
  file: ../../assets/maps/movingai/arena.map
  resolution_m: 1.0
start: {x_m: 3.5, y_m: 3.5}
goal: {x_m: 45.5, y_m: 45.5}
