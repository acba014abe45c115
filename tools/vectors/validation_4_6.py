#!/usr/bin/python3
"""Conformance vectors for the validation of §4.6 (spec/4.6-validation.md): ALG-cell-plane-cut,
ALG-contingency-table, EQ-4.16, ALG-sensitivity-index, ALG-ground-plane, ALG-validation-trees (the ground
plane's cells), ALG-detection-curves (one increment's tables) and ALG-extension-ceiling (the plane cells beyond
OT_T that the camera saw).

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


def exact_cut(c, d, m, n):
    """The spec's test on the given doubles taken as rationals: touching cuts."""
    lhs = abs(sum(Fraction(n[i]) * (Fraction(c[i]) - Fraction(m[i])) for i in range(3)))
    return lhs <= Fraction(d) / 2 * sum(abs(Fraction(x)) for x in n)


# Ties and extreme normals, decided in exact rational arithmetic: a plane through the corner farthest
# along n, computed in floating point (the oracle decides whether the rounded corner lies on, inside or
# outside the cube), the same moved one ulp outwards, and normals of length 1e200 and 1e-200. A stream of
# their own, so that the vectors after them stay as they were.
tie_rng = np.random.default_rng(SEED + 1)
for k in range(6):
    c, n = tie_rng.uniform(-3, 3, 3), tie_rng.uniform(-1, 1, 3)
    d = float(tie_rng.uniform(0.1, 2.0))
    corner = [float(c[i] + 0.5 * d * math.copysign(1.0, n[i])) for i in range(3)]
    out = list(corner)
    out[k % 3] = math.nextafter(out[k % 3], math.copysign(math.inf, n[k % 3]))
    normal = [float(x) * (1e200, 1e-200, 1.0)[k % 3] for x in n]
    for m, what in ((corner, "through the corner farthest along n (rounded)"), (out, "one ulp outside that corner")):
        emit("ALG-cell-plane-cut", {"centre": [float(x) for x in c], "edge_m": d, "plane_point": m, "plane_normal": normal},
             {"cut": exact_cut(c, d, m, normal)}, EXACT, note=what + ", decided in exact fractions")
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
# h = 1 is a volume of 8 leaves: eight known cells fit, nine would leave fewer than no correct rejections.
for known, error in [(8, None), (9, "options.tree_height")]:
    test = {(i, 0, 0): 1.386 for i in range(known)}
    emit("ALG-contingency-table", {"resolution_m": RES, "test_cells": cells_of(test), "signal_cells": cells_of({(0, 0, 0): 1.386}),
                                   "volume": "tree_leaves", "tree_height": 1},
         None if error else {"n_hi": 1, "n_fa": known - 1, "n_tr": 1, "n_occ": known, "n": 8}, None if error else EXACT, error=error,
         note=f"{known} known cells in a volume of 8^1 leaves")
# Found by the fuzzer: OctoMap casts coordinate / resolution to int unchecked (undefined beyond int).
emit("ALG-contingency-table", {"resolution_m": RES, "test_cells": [0.25, 0.25, "-Infinity", 1.0], "signal_cells": [],
                               "volume": "tree_leaves", "tree_height": 12}, error="test_cells")
emit("ALG-contingency-table", {"resolution_m": RES, "test_cells": [], "signal_cells": [20000.25, 0.25, 0.25, 1.0],
                               "volume": "tree_leaves", "tree_height": 12}, error="signal_cells",
     note="beyond the tree's cube of 32768 cells of 0.5 m around the origin")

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

# ALG-validation-trees: the cells a ground plane cuts, by the signs at each candidate cube's corners, over
# columns whose centres lie in the box; well clear of touching, so that rounding decides nothing.
for case in range(4):
    m = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.6, 0.6)])
    n = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1.0])
    unit = n / np.linalg.norm(n)
    centres, clear = [], True
    for i, j in itertools.product(range(-4, 4), range(-3, 3)):
        for k in range(-12, 12):
            c = np.array([RES * i + 0.25, RES * j + 0.25, RES * k + 0.25])
            sides = [unit @ (c + 0.5 * RES * np.array(s_) - m) for s_ in itertools.product((-1, 1), repeat=3)]
            clear = clear and min(abs(min(sides)), abs(max(sides))) > 1e-6
            if min(sides) <= 0 <= max(sides):
                centres.append((float(c[0]), float(c[1]), float(c[2])))
    if not clear:
        continue
    centres.sort()
    emit("ALG-validation-trees", {"resolution_m": RES, "plane_point": [float(x) for x in m], "plane_normal": [float(x) for x in n],
                                  "north_m": [-1.75, 1.75], "east_m": [-1.25, 1.25]},
         {"count": len(centres), "centres_m": [x for c in centres for x in c]}, {"abs": 1e-12, "why": "cell centres on the 0.5 m grid"})
emit("ALG-validation-trees", {"resolution_m": RES, "plane_point": [0, 0, 0], "plane_normal": [1, 0, 0.2],
                              "north_m": [0, 1], "east_m": [0, 1]}, error="plane.normal", note="a wall is no ground plane")
emit("ALG-validation-trees", {"resolution_m": RES, "plane_point": [0, 0, 0], "plane_normal": [0, 0, 1],
                              "north_m": [-250, 249.5], "east_m": [-250, 250.5]}, error="north_m, east_m", limit=True,
     note="1000 x 1002 columns, above the protocol's 10^6")
emit("ALG-validation-trees", {"resolution_m": RES, "plane_point": [0, 0, 20000], "plane_normal": [0, 0, 1],
                              "north_m": [-250, 249.5], "east_m": [-250, 249.5]},
     {"count": 0, "centres_m": []}, {"abs": 0, "why": "no cell: the plane lies above the tree's cube, |z| < 16384 m"},
     note="exactly 10^6 columns, the protocol's limit, are evaluated")

# ALG-detection-curves: one increment against OT_T, OT_S = OT_T + plane cells, OT_G, by Python sets.
def points_of(cells):
    return [RES * x + 0.25 for cell in sorted(cells) for x in cell]


for case in range(4):
    box = list(itertools.product(range(-3, 3), range(-3, 3), range(0, 2)))
    pick = lambda p: {c for c in box if rng.uniform() < p}
    ot_t = pick(0.2)
    ot_s = ot_t | pick(0.3)
    ot_g = pick(0.4)
    laser, fused = pick(0.2), pick(0.35)
    n = 8 ** 12
    n_pl = len(fused & (ot_s - ot_t))
    s_hi, s_fa = len(fused & ot_s), len(fused - ot_s)
    emit("ALG-detection-curves", {"resolution_m": RES, "laser_cells": points_of(laser), "fused_cells": points_of(fused),
                                  "ot_t_cells": points_of(ot_t), "ot_s_cells": points_of(ot_s), "ot_g_cells": points_of(ot_g),
                                  "tree_height": 12},
         {"t_l_n_hi": len(laser & ot_t), "t_l_n_fa": len(laser - ot_t), "t_f_n_hi": len(fused & ot_t), "t_f_n_fa": len(fused - ot_t),
          "s_f_n_hi": s_hi, "s_f_n_fa": s_fa, "s_f_n_tr": len(ot_s), "g_f_n_hi": len(fused & ot_g), "n_pl": n_pl,
          "d_s_f_printed": float(Fraction(s_hi, len(ot_t)) - Fraction(s_fa, n - len(ot_t)))},
         {"abs": 2e-16, "why": "counts, and two quotients and a difference"})
emit("ALG-detection-curves", {"resolution_m": RES, "laser_cells": [], "fused_cells": [], "ot_t_cells": [0.25, 0.25, 0.25],
                              "ot_s_cells": [0.75, 0.25, 0.25], "ot_g_cells": [], "tree_height": 12},
     error="ot_s_cells", note="OT_S must hold OT_T")
emit("ALG-detection-curves", {"resolution_m": RES, "laser_cells": [], "fused_cells": points_of({(i, 0, 0) for i in range(9)}),
                              "ot_t_cells": [], "ot_s_cells": [], "ot_g_cells": [], "tree_height": 1},
     error="tree_height", note="nine fused cells in a volume of 8^1 leaves")

# ALG-extension-ceiling: the plane cells beyond OT_T that the camera saw, by Python sets; the attainable
# d'_S,F as printed in exact fractions, the share as a fraction.
for case in range(4):
    box = list(itertools.product(range(-3, 3), range(-3, 3), range(0, 2)))
    pick = lambda p: {c for c in box if rng.uniform() < p}
    ot_t = pick(0.2) | {(0, 0, 0)}
    ot_s = ot_t | pick(0.4)
    camera = pick(0.5)
    camera_obstacles = {c for c in camera if c[2] == 1}
    laser = pick(0.3)
    fused = pick(0.4)
    seen = (ot_s - ot_t) & camera
    out = {"plane_beyond_ot_t": len(ot_s - ot_t), "seen_plane": len(seen),
           "camera_only_obstacles": len(camera_obstacles - laser),
           "attainable_d_s_f_printed": float(1 + Fraction(len(seen), len(ot_t))), "share_defined": bool(seen)}
    if seen:
        out["share_of_ceiling"] = float(Fraction(len(seen & fused), len(seen)))
    emit("ALG-extension-ceiling", {"resolution_m": RES, "ot_t_cells": points_of(ot_t), "ot_s_cells": points_of(ot_s),
                                   "camera_cells": points_of(camera), "camera_obstacle_cells": points_of(camera_obstacles),
                                   "laser_true_cells": points_of(laser), "fused_cells": points_of(fused)},
         out, {"abs": 5e-16, "why": "counts, and a quotient each, the attainable d' with a sum after it: two roundings near 2"})
emit("ALG-extension-ceiling", {"resolution_m": RES, "ot_t_cells": points_of({(0, 0, 0)}), "ot_s_cells": points_of({(0, 0, 0), (1, 0, 0)}),
                               "camera_cells": points_of({(0, 0, 0)}), "camera_obstacle_cells": [], "laser_true_cells": [],
                               "fused_cells": points_of({(1, 0, 0)})},
     {"plane_beyond_ot_t": 1, "seen_plane": 0, "camera_only_obstacles": 0, "attainable_d_s_f_printed": 1.0, "share_defined": False},
     EXACT, note="the camera saw none of the plane beyond OT_T: no share")
emit("ALG-extension-ceiling", {"resolution_m": RES, "ot_t_cells": points_of({(0, 0, 0)}), "ot_s_cells": points_of({(1, 0, 0)}),
                               "camera_cells": [], "camera_obstacle_cells": [], "laser_true_cells": [], "fused_cells": []},
     error="ot_s_cells", note="OT_S must hold OT_T")
emit("ALG-extension-ceiling", {"resolution_m": RES, "ot_t_cells": [], "ot_s_cells": points_of({(1, 0, 0)}),
                               "camera_cells": [], "camera_obstacle_cells": [], "laser_true_cells": [], "fused_cells": []},
     error="ot_t_cells", note="d'_S,F as printed divides by n_T")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/validation_4_6.py: corner signs for the cut, Python sets "
              "for the contingency table, the curves and the ceiling, exact fractions for eq. 4.16, scipy's normal quantile for d', numpy's SVD and percentile for the ground plane, corner signs for its cells",
    "generator": "tools/vectors/validation_4_6.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": __import__("scipy").__version__},
    "spec": "spec/4.6-validation.md"})
