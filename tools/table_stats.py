"""Statistics the tools' tables share (tools/barn/summarise.py, tools/crowd/social.py); the C++
side has its own in src/episode/statistics.hpp, which `navbed report` uses."""
import math


def wilson(k, n, z=1.959964):
    """The Wilson score interval of k successes in n trials, (lo, hi); (nan, nan) for n = 0."""
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))
