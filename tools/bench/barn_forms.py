#!/usr/bin/env python3
"""BARN worlds in the two forms the speed comparison of docs/results.md ("Speed: truth in the
mesh against unknown cells as bodies") runs side by side:
    tools/bench/barn_forms.py OUT_DIR 0 20 40 ...
writes OUT_DIR/old_N.yaml (every cylinder cell an unknown_obstacles cell on a free map: what a
navbed before commit f788da2 simulated as one Bullet body per cell) and OUT_DIR/new_N.yaml
(map.shapes, planner.prior none), both with a disc of 0.267 m, the paper's critics and no
window memory. Run each with its binary, one core, alternating; compare real_time_factor."""
import math, pathlib, re, sys

REPO = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
for n in sys.argv[2:]:
    t = (REPO / f'scenarios/barn/world_{n}.yaml').read_text()
    ox, oy = map(float, re.search(r'origin_m: \[([-\d.e]+), ([-\d.e]+)\]', t).groups())
    sx, sy = map(float, re.search(r'size_m: \[([-\d.e]+), ([-\d.e]+)\]\}', t).groups())
    res = 0.05; W = math.ceil(sx / res - 1e-9); H = math.ceil(sy / res - 1e-9)
    r = float(re.search(r'radius_m: ([\d.]+)\n', t).group(1))
    centres = [tuple(map(float, c)) for c in re.findall(r'\[([-\d.e]+), ([-\d.e]+)\]', t.split('centers_m:')[1].split('boxes')[0])]
    cells = set()
    for cx, cy in centres:
        for j in range(int((cy - r - oy) / res) - 1, int((cy + r - oy) / res) + 2):
            for i in range(int((cx - r - ox) / res) - 1, int((cx + r - ox) / res) + 2):
                lx, ly = ox + i * res, oy + j * res
                nx = min(max(cx, lx), lx + res); ny = min(max(cy, ly), ly + res)
                if math.hypot(nx - cx, ny - cy) < r - 1e-9 and 0 <= i < W and 0 <= j < H: cells.add((i, j))
    common = ("start: {x_m: -2, y_m: 3, yaw_rad: 1.5707963267948966}\ngoal: {x_m: -2, y_m: 13, tolerance_m: 1}\n"
              "robot: {radius_m: 0.267, max_speed_mps: 2.0, max_yaw_rate_radps: 2.0, max_accel_mps2: 2.0, max_yaw_accel_radps2: 4.0, wheel_radius_m: 0.098, wheel_base_m: 0.37}\n"
              "lidar: {beams: 720, fov_rad: 4.71238898038469, range_m: 30.0, rate_hz: 20}\nsim: {physics_hz: 240, control_hz: 10, time_limit_s: 100}\n")
    rows = '\n'.join('    ' + '.' * W for _ in range(H))
    # The old form: a free map at the origin shifted to (0, 0): shift everything by -origin.
    old = f"name: world_{n}\nmap:\n  resolution_m: 0.05\n  rows: |\n{rows}\n" + common.replace('x_m: -2,', f'x_m: {-2 - ox},').replace('y_m: 3,', f'y_m: {3 - oy},').replace('y_m: 13,', f'y_m: {13 - oy},')
    old += "unknown_obstacles:\n  cells: [" + ', '.join(f'[{i}, {j}]' for i, j in sorted(cells)) + "]\n"
    (out / f'old_{n}.yaml').write_text(old)
    new = t.split('start:')[0] + common + "planner: {prior: none}\n"
    (out / f'new_{n}.yaml').write_text(new)
