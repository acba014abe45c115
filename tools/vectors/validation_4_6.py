#!/usr/bin/python3
"""Conformance vectors for the validation of §4.6 (spec/4.6-validation.md): ALG-cell-plane-cut,
ALG-contingency-table, EQ-4.16, ALG-sensitivity-index and ALG-ground-plane.

The expected outputs are computed here, independently of fovx: the cut from the signs at the cube's eight
corners, the table from Python sets of integer cell indices, eq. 4.16 in exact fractions, d' with
scipy's normal quantile.

Run from the repository root:  /usr/bin/python3 tools/vectors/validation_4_6.py > fixtures/vectors/4.6-validation.jsonl
Needs Debian's python3-numpy and python3-scipy. Deterministic: fixed seed, shortest round-trip floats.
"""
import itertools
import math
from fractions import Fraction

import numpy as np
from scipy.stats import norm

from vectorfile import VectorFile

SEED = 20261218
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit
EXACT = {"abs": 0, "why": "counts and flags"}

# ALG-cell-plane-cut: cut when the corners are not all strictly on one side; cases well clear of touching.
emitted = 0
while emitted < 10:
    c, m, n = rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3), rng.uniform(-1, 1, 3)
    d = float(rng.uniform(0.1, 2.0))
    unit = n / np.linalg.norm(n)
    sides = [unit @ (c + 0.5 * d * np.array(s) - m) for s in itertools.product((-1, 1), repeat=3)]
    if min(abs(min(sides)), abs(max(sides))) < 1e-6:
        continue
    emit("ALG-cell-plane-cut", {"centre": [float(x) for x in c], "edge_m": d, "plane_point": [float(x) for x in m],
                                "plane_normal": [float(x) for x in n]}, {"cut": bool(min(sides) <= 0 <= max(sides))}, EXACT)
    emitted += 1
emit("ALG-cell-plane-cut", {"centre": [0, 0, 0], "edge_m": 1.0, "plane_point": [0.5, 0.5, 0.5], "plane_normal": [1, 1, 1]},
     {"cut": True}, EXACT, note="the plane touches one corner")
emit("ALG-cell-plane-cut", {"centre": [0, 0, 0], "edge_m": 1.0, "plane_point": [0, 0, 0], "plane_normal": [0, 0, 0]},
     error="plane_normal")
emit("ALG-cell-plane-cut", {"centre": [0, 0, 0], "edge_m": -1.0, "plane_point": [0, 0, 0], "plane_normal": [0, 0, 1]},
     error="edge_m")

# ALG-contingency-table: cells by integer index in a 0.5 m grid; occupied at log-odds ≥ 0.
RES = 0.5


def cells_of(states):
    flat = []
    for (i, j, k), l in states.items():
        flat += [RES * i + 0.25, RES * j + 0.25, RES * k + 0.25, l]
    return flat


for case in range(5):
    box = range(-3, 3)
    test, signal = {}, {}
    for cell in itertools.product(box, box, box):
        for tree in (test, signal):
            state = rng.integers(0, 4)
            if state == 1:
                tree[cell] = -0.405
            elif state >= 2:
                tree[cell] = float(rng.choice([1.386, 0.2, 3.5]))
    occupied_test = {c for c, l in test.items() if l >= 0}
    occupied_signal = {c for c, l in signal.items() if l >= 0}
    known = set(test) | set(signal)
    volume = "known_volume" if case % 2 else "tree_leaves"
    height = 12 if case < 4 else 10
    n = len(known) if volume == "known_volume" else 8 ** height
    emit("ALG-contingency-table", {"resolution_m": RES, "test_cells": cells_of(test), "signal_cells": cells_of(signal),
                                   "volume": volume, "tree_height": height},
         {"n_hi": len(occupied_test & occupied_signal), "n_fa": len(occupied_test - occupied_signal),
          "n_tr": len(occupied_signal), "n_occ": len(occupied_test), "n": n}, EXACT)
emit("ALG-contingency-table", {"resolution_m": RES, "test_cells": [], "signal_cells": [], "volume": "tree_leaves", "tree_height": 0},
     error="options.tree_height")

# EQ-4.16 in exact fractions.
for n_hi, n_fa, n_tr, n in ((90, 10, 100, 1100), (4831, 8716, 4831, 8 ** 12), (0, 0, 5, 6), (3, 2, 7, 9), (7, 0, 7, 8)):
    value = Fraction(n_hi, n_tr) - Fraction(n_fa, n - n_tr)
    emit("EQ-4.16", {"n_hi": n_hi, "n_fa": n_fa, "n_tr": n_tr, "n": n}, {"value": float(value)},
         {"abs": 2e-16, "why": "two quotients and a difference"})
emit("EQ-4.16", {"n_hi": 0, "n_fa": 0, "n_tr": 0, "n": 10}, error="n_tr", note="no signal: no hit rate")
emit("EQ-4.16", {"n_hi": 1, "n_fa": 0, "n_tr": 1, "n": 1e300}, error="n", note="n beyond any count of cells")

# ALG-sensitivity-index with the log-linear correction, scipy's norm.ppf.
for n_hi, n_fa, n_tr, n in ((19, 0, 19, 38), (90, 10, 100, 1100), (4831, 8716, 4831, 8 ** 12), (0, 0, 0, 10), (250, 3, 400, 100000),
                            (1, 999, 1000, 2000)):
    h = (n_hi + 0.5) / (n_tr + 1)
    f = (n_fa + 0.5) / (n - n_tr + 1)
    emit("ALG-sensitivity-index", {"n_hi": n_hi, "n_fa": n_fa, "n_tr": n_tr, "n": n},
         {"d_prime": float(norm.ppf(h) - norm.ppf(f)), "z_hit_rate": float(norm.ppf(h))},
         {"abs": 1e-12, "why": "scipy's ndtri against Acklam refined by Halley, both near 1e-15 relative"})
emit("ALG-sensitivity-index", {"n_hi": 5, "n_fa": 0, "n_tr": 4, "n": 10}, error="n_hi")

# ALG-ground-plane: the least-squares plane by numpy's SVD of the centred points, the statistics by
# np.percentile (linear interpolation, its default) and np.median.
for case in range(4):
    n_points = int(rng.integers(5, 60))
    tilt = rng.normal(0, 0.05, 2)
    xy = rng.uniform(-15, 15, (n_points, 2))
    z = tilt[0] * xy[:, 0] + tilt[1] * xy[:, 1] + rng.normal(0, 0.05, n_points) + (3 * rng.standard_normal(n_points) * (rng.uniform(size=n_points) < 0.05))
    P = np.column_stack([xy, z])
    centroid = P.mean(axis=0)
    normal = np.linalg.svd(P - centroid)[2][-1]
    d = np.abs((P - centroid) @ normal)
    total = n_points + int(rng.integers(0, 20))
    emit("ALG-ground-plane", {"ground_hits_o_m": [float(x) for x in P.ravel()], "total_hits": total},
         {"centroid_m": [float(x) for x in centroid], "count": n_points, "share": n_points / total, "max_m": float(d.max()),
          "median_m": float(np.median(d)), "upper_quartile_m": float(np.percentile(d, 75))},
         {"abs": 1e-9, "why": "SVD against Eigen's eigen-solver of the scatter matrix, distances over 30 m"})
emit("ALG-ground-plane", {"ground_hits_o_m": [0, 0, 0, 1, 1, 1, 2, 2, 2], "total_hits": 3}, error="ground_hits_o", note="on one line")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/validation_4_6.py: corner signs for the cut, Python sets "
              "for the contingency table, exact fractions for eq. 4.16, scipy's normal quantile for d', numpy's SVD and percentile for the ground plane",
    "generator": "tools/vectors/validation_4_6.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": __import__("scipy").__version__},
    "spec": "spec/4.6-validation.md"})
