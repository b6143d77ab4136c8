#!/usr/bin/env python3
"""A Stage floorplan bitmap as a ROS map_server map (PGM + YAML) for navbed (tools/bench/peers).

    stage_cave_to_ros.py BITMAP.png SIZE_M RESOLUTION_M OUT_PREFIX

Stage stretches the bitmap over the floorplan's size (here a square SIZE_M a side, centred on
the origin, the image's top row at +y) and counts a pixel as an obstacle when its first channel
is at most 127. Each navbed cell takes the pixel under its centre (nearest-neighbour
resampling), so walls keep their place to within half a pixel at any resolution. Writes
OUT_PREFIX.pgm (0 blocked, 254 free) and OUT_PREFIX.yaml (trinary, origin at the lower-left
corner). Needs Debian's python3-pil.
"""

import pathlib
import sys

from PIL import Image

OBSTACLE_AT_MOST = 127


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    bitmap, size_m, resolution_m, prefix = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    image = Image.open(bitmap)
    width, height = image.size
    first_channel = image.getchannel(0) if len(image.getbands()) > 1 else image
    pixels = first_channel.load()
    cells = round(size_m / resolution_m)
    out = bytearray()
    for row in range(cells):  # PGM rows top first: row 0 is the highest y
        y_from_top = (row + 0.5) * resolution_m
        py = min(height - 1, int(y_from_top / size_m * height))
        for col in range(cells):
            px = min(width - 1, int((col + 0.5) * resolution_m / size_m * width))
            out.append(0 if pixels[px, py] <= OBSTACLE_AT_MOST else 254)
    prefix_path = pathlib.Path(prefix)
    with open(f"{prefix}.pgm", "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (cells, cells))
        f.write(out)
    half = size_m / 2
    pathlib.Path(f"{prefix}.yaml").write_text(
        f"image: {prefix_path.name}.pgm\nmode: trinary\nresolution: {resolution_m}\n"
        f"origin: [{-half}, {-half}, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


if __name__ == "__main__":
    main()
