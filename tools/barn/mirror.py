#!/usr/bin/python3
"""Mirror images of BARN scenarios, left for right, as new worlds for a robustness check.

    tools/barn/mirror.py OUT_DIR scenarios/barn/world_*.yaml

Each scenario's cylinders, boxes, start, goal and map extent are reflected in the vertical
line through the start (BARN's start and goal share x), headings as yaw -> pi - yaw. That line
is a grid line of the map's cells (checked), so the rasterised world is the exact mirror image
of the original: the same difficulty and the same reference length, but another world to a
planner whose sampling, tie-breaking and floating point are not symmetric, and the runs differ.
Nothing else in the scenario changes. Written as `OUT_DIR/world_N_mirror.yaml`; exit 2 with a
message naming the file when a scenario is not of the form `navbed import barn` writes.
"""
import math
import os
import sys

import yaml


def fail(path, why):
    print(f"tools/barn/mirror.py: {path}: {why}", file=sys.stderr)
    sys.exit(2)


def mirror(path, scenario):
    try:
        start, goal, grid = scenario["start"], scenario["goal"], scenario["map"]
        axis = float(start["x_m"])
        extent, resolution = grid["extent"], float(grid["resolution_m"])
        shapes = grid["shapes"]
    except (KeyError, TypeError) as e:
        fail(path, f"no field {e} (not a scenario `navbed import barn` wrote)")
    if float(goal["x_m"]) != axis:
        fail(path, f"start.x_m {axis} and goal.x_m {goal['x_m']} differ: no mirror line through both")
    cells = (axis - float(extent["origin_m"][0])) / resolution
    if abs(cells - round(cells)) > 1e-9:
        fail(path, f"the line x = {axis} is not a grid line of map.extent at {resolution} m")
    x = lambda v: 2.0 * axis - float(v)
    extent["origin_m"][0] = x(float(extent["origin_m"][0]) + float(extent["size_m"][0]))
    for group in shapes.get("cylinders") or []:
        group["centers_m"] = [[x(c[0]), c[1]] for c in group["centers_m"]]
    for box in shapes.get("boxes") or []:
        box["center_m"] = [x(box["center_m"][0]), box["center_m"][1]]
        if "yaw_rad" in box:
            box["yaw_rad"] = -float(box["yaw_rad"])
    start["yaw_rad"] = math.atan2(math.sin(math.pi - float(start.get("yaw_rad", 0.0))),
                                  math.cos(math.pi - float(start.get("yaw_rad", 0.0))))
    scenario["name"] = f"{scenario.get('name', 'world')}_mirror"
    return scenario


def main():
    if len(sys.argv) < 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        sys.exit(2)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for path in sys.argv[2:]:
        try:
            with open(path) as f:
                scenario = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as e:
            fail(path, f"cannot read: {e}")
        mirrored = mirror(path, scenario)
        name = os.path.splitext(os.path.basename(path))[0] + "_mirror.yaml"
        with open(os.path.join(out, name), "w") as f:
            f.write(f"# The mirror image of {os.path.basename(path)} (tools/barn/mirror.py).\n")
            yaml.safe_dump(mirrored, f, sort_keys=False, default_flow_style=None, width=100)


if __name__ == "__main__":
    main()
