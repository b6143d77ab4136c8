#!/usr/bin/python3
"""tools/barn/mirror.py against geometry: every cylinder of a shipped world reflected in the
start's vertical line, start, goal and reference length kept, the extent reflected, navbed
validating the mirror, the mirror of the mirror the original; a scenario without a mirror line
exits 2 naming its file.

    tools/barn/mirror_test.py NAVBED
"""
import os
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
MIRROR = os.path.join(ROOT, "tools", "barn", "mirror.py")
WORLD = os.path.join(ROOT, "scenarios", "barn", "world_0.yaml")


def cylinders(scenario):
    return sorted((g["radius_m"], c[0], c[1]) for g in scenario["map"]["shapes"]["cylinders"]
                  for c in g["centers_m"])


def close(a, b):
    return len(a) == len(b) and all(abs(p - q) < 1e-12 for u, v in zip(a, b) for p, q in zip(u, v))


def mirror(out, path):
    return subprocess.run([sys.executable, MIRROR, out, path], capture_output=True, text=True)


def main():
    navbed = sys.argv[1]
    original = yaml.safe_load(open(WORLD))
    axis = original["start"]["x_m"]
    with tempfile.TemporaryDirectory() as tmp:
        once, twice = os.path.join(tmp, "once"), os.path.join(tmp, "twice")
        assert mirror(once, WORLD).returncode == 0
        path = os.path.join(once, "world_0_mirror.yaml")
        m = yaml.safe_load(open(path))
        reflected = sorted((r, 2 * axis - x, y) for r, x, y in cylinders(original))
        assert close(cylinders(m), reflected), "cylinders not reflected"
        assert m["start"] == original["start"] and m["goal"] == original["goal"]
        assert m["benchmark"] == original["benchmark"]
        ox, w = original["map"]["extent"]["origin_m"][0], original["map"]["extent"]["size_m"][0]
        assert abs(m["map"]["extent"]["origin_m"][0] - (2 * axis - (ox + w))) < 1e-12
        check = subprocess.run([navbed, "validate", path], capture_output=True, text=True)
        assert check.returncode == 0, check.stdout + check.stderr
        assert mirror(twice, path).returncode == 0
        back = yaml.safe_load(open(os.path.join(twice, "world_0_mirror_mirror.yaml")))
        assert close(cylinders(back), cylinders(original)), "the mirror's mirror is not the original"
        # No mirror line: start and goal at different x.
        bad = os.path.join(tmp, "bad.yaml")
        original["goal"]["x_m"] = axis + 1.0
        yaml.safe_dump(original, open(bad, "w"))
        run = mirror(os.path.join(tmp, "bad_out"), bad)
        assert run.returncode == 2 and bad in run.stderr and "differ" in run.stderr, run.stderr
    print("mirror: OK")


if __name__ == "__main__":
    main()
