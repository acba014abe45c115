#!/usr/bin/python3
"""Measures how tight the flat-earth error bound of spec/2.2-frames.md (ALG-ned-flat-earth) is.

Evaluates, independently of fovx, the exact NED position (closed-form WGS84 ECEF, rotated into the
origin's NED axes) and the flat-earth model for random points in the bound's domain
(|lat0| <= 85 deg, horizontal distance <= 100 km, |dh| <= 1000 m), with extra weight on high
latitudes and long distances, and prints the largest ratio error / bound. The spec quotes its result.

Run: /usr/bin/python3 tools/oracles/flat_earth_bound.py [samples]
"""
import math
import sys

import numpy as np

A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)
R_MIN = A * (1 - E2)


def ecef(lat, lon, h):
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
                     (n * (1 - E2) + h) * math.sin(lat)])


def exact_ned(o, p):
    sl, cl, so, co = math.sin(o[0]), math.cos(o[0]), math.sin(o[1]), math.cos(o[1])
    rotation = np.array([[-sl * co, -sl * so, cl], [-so, co, 0], [-cl * co, -cl * so, -sl]])
    return rotation @ (ecef(*p) - ecef(*o))


def radii(lat0):
    w = math.sqrt(1 - E2 * math.sin(lat0) ** 2)
    return A * (1 - E2) / w ** 3, A / w


def flat_ned(o, p):
    m, n = radii(o[0])
    return np.array([(p[0] - o[0]) * (m + o[2]), (p[1] - o[1]) * math.cos(o[0]) * (n + o[2]), -(p[2] - o[2])])


def bound(lat0, d, dh):
    return 1.25 * (d * d * (1 + abs(math.tan(lat0))) / (2 * R_MIN) + abs(dh) * d / R_MIN) + 1e-6


def main(samples):
    rng = np.random.default_rng(2)
    worst = 0.0
    for k in range(samples):
        lat0 = math.radians(rng.choice([-1, 1]) * rng.uniform(70, 85) if k % 2 else rng.uniform(-85, 85))
        o = (lat0, math.radians(rng.uniform(-180, 180)), rng.uniform(-100, 3000))
        dist = rng.uniform(5e4, 1e5) if k % 3 else 10 ** rng.uniform(0, 5)
        azimuth, dh = rng.uniform(0, 2 * math.pi), rng.uniform(-1000, 1000)
        m, n = radii(lat0)
        p = (lat0 + dist * math.cos(azimuth) / (m + o[2]),
             o[1] + dist * math.sin(azimuth) / ((n + o[2]) * math.cos(lat0)), o[2] + dh)
        exact = exact_ned(o, p)
        d = math.hypot(exact[0], exact[1])
        if d > 1e5:
            continue
        worst = max(worst, np.linalg.norm(exact - flat_ned(o, p)) / bound(lat0, d, dh))
    print(f"{samples} samples: largest error/bound = {worst:.3f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100000)
