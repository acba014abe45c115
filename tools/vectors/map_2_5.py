#!/usr/bin/python3
"""Conformance vectors for spec/2.5-occupancy.md and EQ-3.6, and for ALG-snapshot-cell-update of
spec/4.5-competitive-fusion.md, which folds ALG-ray-update's updates of one snapshot.

Computed independently of fovx: numpy for the grid index and centre, OctoMap's key formula written
out, a Python voxel traversal (Amanatides & Woo) in numpy float32 — the arithmetic OctoMap uses —
math.log/exp for log-odds and the Bayes update (exact fractions where its odds leave the doubles), Python integers for the node count; the counts of
§3.2.5 (1,227,133,513 and 78,536,544,841) are the printed values.

Run from the repository root:  /usr/bin/python3 tools/vectors/map_2_5.py > fixtures/vectors/2.5-occupancy.jsonl
Needs Debian's python3-numpy. Deterministic: fixed seed.
"""
import math
import sys
from fractions import Fraction

import numpy as np

from vectorfile import VectorFile

SEED = 20261215
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit
EXACT = {"abs": 0, "why": "integers, or a few exactly rounded operations"}
CLOSE = {"abs": 1e-12, "why": "a logarithm or exponential of values near 1"}


# EQ-2.54 / EQ-2.55: cell index and centre.
for p, t, d in [((1.24, 0.26, -0.5), (1.0, 0.0, -0.5), 0.5), ((0.74, -0.26, -1.0), (1.0, 0.0, -0.5), 0.5),
                (tuple(rng.uniform(-50, 50, 3)), tuple(rng.uniform(-1, 1, 3)), 0.1)]:
    index = np.floor((np.array(p) - np.array(t)) / d + 0.5).astype(int)
    emit("EQ-2.54", {"p_i": list(p), "t_mi": list(t), "d_m": d}, {"p_m": [int(i) for i in index]}, EXACT)
    emit("EQ-2.55", {"p_m": [int(i) for i in index], "t_mi": list(t), "d_m": d},
         {"p_i": [float(x) for x in index * d + np.array(t)]}, {"abs": 1e-12, "why": "a product and a sum"})
emit("EQ-2.54", {"p_i": [0, 0, 0], "t_mi": [0, 0, 0], "d_m": 0}, error="d_m")
emit("EQ-2.55", {"p_m": [0.5, 0, 0], "t_mi": [0, 0, 0], "d_m": 1}, error="p_m")


# ALG-octomap-key: floor(p·(1/res)) + 2^15, as OcTreeBaseImpl::coordToKey writes it.
def key(p, res):
    return [int(math.floor((1.0 / res) * c)) + 32768 for c in p]


for p, res in [((0.0, 0.05, -0.05), 0.1), ((0.1, 0.0, 0.0), 0.1), ((-856.45, 12.3, 1000.0), 0.05)]:
    emit("ALG-octomap-key", {"p": list(p), "resolution_m": res}, {"key": key(p, res)}, EXACT)
emit("ALG-octomap-key", {"p": [4000, 0, 0], "resolution_m": 0.1}, error="p")


# ALG-ray-traversal: the DDA in float32 points, direction and length, double tMax, as OctoMap.
def ray(origin, end, res):
    f32 = np.float32
    o = np.array(origin, dtype=f32)
    e = np.array(end, dtype=f32)
    k0, k1 = key(o.astype(float), res), key(e.astype(float), res)
    if k0 == k1:
        return [], k1
    cells = [list(k0)]
    d = e - o
    length = f32(math.sqrt(float(f32(f32(d[0] * d[0]) + f32(d[1] * d[1])) + f32(d[2] * d[2]))))
    direction = d / length
    step, t_max, t_delta = [0] * 3, [0.0] * 3, [0.0] * 3
    for a in range(3):
        step[a] = 1 if direction[a] > 0 else (-1 if direction[a] < 0 else 0)
        if step[a] == 0:
            t_max[a] = t_delta[a] = sys.float_info.max
            continue
        border = (k0[a] - 32768 + 0.5) * res + float(f32(step[a] * res * 0.5))
        t_max[a] = (border - float(o[a])) / float(direction[a])
        t_delta[a] = res / float(abs(direction[a]))
    current = list(k0)
    while True:
        a = (0 if t_max[0] < t_max[2] else 2) if t_max[0] < t_max[1] else (1 if t_max[1] < t_max[2] else 2)
        current[a] += step[a]
        t_max[a] += t_delta[a]
        if current == k1 or min(t_max) > float(length):
            break
        cells.append(list(current))
    return cells, k1


def inside_cell(res, n):
    return [float(np.float32((rng.integers(-n, n) + rng.uniform(0.01, 0.99)) * res)) for _ in range(3)]


for origin, end, res in [((0.05, 0.05, 0.05), (0.35, 0.05, 0.05), 0.1), ((0.01, 0.01, 0.01), (0.02, 0.03, 0.04), 0.1),
                         (tuple(inside_cell(0.1, 40)), tuple(inside_cell(0.1, 40)), 0.1),
                         (tuple(inside_cell(0.25, 40)), tuple(inside_cell(0.25, 40)), 0.25)]:
    cells, end_cell = ray(origin, end, res)
    emit("ALG-ray-traversal", {"origin": list(origin), "end": list(end), "resolution_m": res},
         {"traversed": cells, "end_cell": end_cell}, EXACT)
emit("ALG-ray-traversal", {"origin": [0, 0, 0], "end": [1e6, 0, 0], "resolution_m": 0.1}, error="end")

# ALG-ray-update and ALG-octree-integration: the inverse sensor model at each cell's chord midpoint,
# summed per cell in log-odds (eq. 2.61, prior 0.5, no clamping).
MODEL = {"p_free": 0.4, "p_unknown": 0.5, "sigma_m": 0.03, "eta": 0.3 * 0.03 * math.sqrt(2 * math.pi), "z_max_m": 30.0}


def inverse_model(z, z_p, m):
    base = m["p_free"] if z < z_p else m["p_unknown"]
    g = math.exp(-(z - z_p) ** 2 / (2 * m["sigma_m"] ** 2))
    return base + (m["eta"] / (m["sigma_m"] * math.sqrt(2 * math.pi)) + m["p_unknown"] - base) * g


def chord_midpoint(cell, origin, direction, length, res):
    lo = [(c - 32768) * res for c in cell]
    t0, t1 = 0.0, length
    for a in range(3):
        if direction[a] == 0:
            continue
        ta, tb = (lo[a] - origin[a]) / direction[a], (lo[a] + res - origin[a]) / direction[a]
        t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
    return 0.5 * (t0 + t1) if t1 >= t0 else t0


def updates_of(origin, end, res, m):
    z_p = math.dist(origin, end)
    direction = [(e - o) / z_p for o, e in zip(origin, end)]
    beyond = z_p > m["z_max_m"]
    cut = [o + m["z_max_m"] * d for o, d in zip(origin, direction)] if beyond else list(end)
    length = m["z_max_m"] if beyond else z_p
    cells, end_cell = ray(origin, cut, res)
    out = []
    for c in cells:
        z = min(chord_midpoint(c, origin, direction, length, res), length)
        out.append({"key": c, "z_m": z, "p": m["p_free"] if beyond else min(1.0, inverse_model(z, z_p, m))})
    if not beyond:
        out.append({"key": end_cell, "z_m": z_p, "p": inverse_model(z_p, z_p, m)})
    return out


for origin, end, res, m in [((0.05, 0.05, 0.05), (0.35, 0.05, 0.05), 0.1, MODEL),
                            ((0.05, 0.05, 0.05), (3.05, 0.05, 0.05), 0.1, dict(MODEL, z_max_m=1.0)),
                            (tuple(inside_cell(0.1, 20)), tuple(inside_cell(0.1, 20)), 0.1, MODEL)]:
    emit("ALG-ray-update", dict(m, origin=list(origin), end=list(end), resolution_m=res),
         {"updates": updates_of(origin, end, res, m)}, {"abs": 1e-12, "why": "the model at a distance found by slabs"})
emit("ALG-ray-update", dict(MODEL, eta=0.5 * 0.03 * math.sqrt(2 * math.pi), origin=[0, 0, 0], end=[1, 0, 0],
                            resolution_m=0.1), error="eta", note="p = 1 at the hit has infinite log-odds")
for n_rays, res in [(2, 0.1), (5, 0.1), (6, 0.25)]:
    origin = inside_cell(res, 4)
    rays = [{"origin": origin, "end": inside_cell(res, 16)} for _ in range(n_rays)]
    if n_rays == 2:
        rays = [{"origin": [0.05, 0.05, 0.05], "end": [0.35, 0.05, 0.05]}] * 2
    totals = {}
    for r in rays:
        for u in updates_of(r["origin"], r["end"], res, MODEL):
            key_t = tuple(u["key"])
            totals[key_t] = totals.get(key_t, 0.0) + math.log(u["p"] / (1 - u["p"]))
    keys = sorted(totals)[:12] + [(40000, 40000, 40000)]
    emit("ALG-octree-integration", dict(MODEL, rays=rays, resolution_m=res, clamping=False, query=[{"key": list(k)} for k in keys]),
         {"cells": [{"known": True, "log_odds": totals[k]} if k in totals else {"known": False} for k in keys]},
         {"abs": 1e-5, "why": "OctoMap stores and sums log-odds in float"})

# EQ-2.56 ... EQ-2.61: states, log-odds, decision, Bayes update.
for o in [0, 1, 1]:
    emit("EQ-2.56", {"o_m": o}, {"o_m": o}, EXACT)
emit("EQ-2.56", {"o_m": 2}, error="o_m")
for p in [0.0, 0.5, 1.0]:
    emit("EQ-2.57", {"p_m": p}, {"p_m": p}, EXACT)
emit("EQ-2.57", {"p_m": 1.5}, error="p_m")
for p in [0.5, 0.8, 0.12, 0.97]:
    emit("EQ-2.58", {"p_m": p}, {"l_m": math.log(p / (1 - p)), "p_m_back": p}, CLOSE)
emit("EQ-2.58", {"p_m": 1.0}, error="p_m")
for p, pu in [(0.5, 0.5), (0.51, 0.5), (0.6, 0.7)]:
    emit("EQ-2.59", {"p_m": p, "p_unknown": pu}, {"o_m": int(p > pu)}, EXACT)
emit("EQ-2.59", {"p_m": 0.6, "p_unknown": 0.0}, error="p_unknown")
for a, b, c in [(0.8, 0.8, 0.5), (0.3, 0.6, 0.6), (0.12, 0.97, 0.4), (0.55, 0.2, 0.5)]:
    odds = a / (1 - a) * b / (1 - b) * (1 - c) / c
    emit("EQ-2.60", {"p_previous": a, "p_measurement": b, "p_prior": c}, {"p": odds / (1 + odds)}, CLOSE)
    logit = lambda p: math.log(p / (1 - p))
    emit("EQ-2.61", {"l_previous": logit(a), "l_measurement": logit(b), "l_prior": logit(c)},
         {"l": logit(a) + logit(b) - logit(c)}, CLOSE)
emit("EQ-2.60", {"p_previous": 1.0, "p_measurement": 0.5, "p_prior": 0.5}, error="p_previous")
# Where the odds leave the doubles (an overflowing quotient, an underflowing product), in exact rational
# arithmetic on the inputs' binary values: p = ab(1 − c) / (ab(1 − c) + (1 − a)(1 − b)c), rounded once.
ODDS_OUTSIDE_DOUBLES = {"abs": 0, "rel": 1e-12,
                        "why": "where the odds leave the doubles: a quotient above DBL_MAX gives 1, a product "
                               "below DBL_MIN is taken as a sum of log-odds of magnitude up to 745"}
for a, b, c in [(0.5, 0.7, 5e-324), (1e-200, 1e-200, 1e-300), (5e-324, 0.5, 0.5)]:
    a_, b_, c_ = Fraction(a), Fraction(b), Fraction(c)
    hits = a_ * b_ * (1 - c_)
    emit("EQ-2.60", {"p_previous": a, "p_measurement": b, "p_prior": c},
         {"p": float(hits / (hits + (1 - a_) * (1 - b_) * c_))}, ODDS_OUTSIDE_DOUBLES)

# EQ-2.62 / EQ-2.63: parent aggregation.
for children in [[3, 1, 0, 0, 0, 0, 0, -2], [2, 0, 0, 0, 0, 0, 0, -6], list(rng.uniform(-4, 4, 8))]:
    children = [float(c) for c in children]
    emit("EQ-2.62", {"children": children}, {"mean": sum(children) / 8}, CLOSE)
    emit("EQ-2.63", {"children": children}, {"max": max(children)}, EXACT)
emit("EQ-2.63", {"children": [0, 0, 0, 0, 0, 0, 0, "NaN"]}, error="children")

# EQ-3.6: complete octrees; h = 10 and 12 are the values printed in §3.2.5.
for h, n, expected in [(10, 8, 1227133513), (12, 8, 78536544841), (3, 2, 15), (0, 8, 1)]:
    assert expected == (n ** (h + 1) - 1) // (n - 1)
    emit("EQ-3.6", {"height": h, "children_per_node": n}, {"nodes": expected}, EXACT)
emit("EQ-3.6", {"height": 40, "children_per_node": 8}, error="height", limit=True)
assert 49 ** 11 <= 2 ** 62 < 50 ** 11
emit("EQ-3.6", {"height": 10, "children_per_node": 50}, error="height", limit=True, note="50^11 exceeds 2^62 (49^11 does not)")


# ALG-snapshot-cell-update (spec/4.5-competitive-fusion.md, beyond the print): after the rays of `before`
# (one Bayes update each), one snapshot. Weighed per point, each of its rays adds its log-odds as before;
# per cell, every cell the snapshot reaches takes one update, the largest p any of its rays gives it
# (EQ-3.4's rising-only grid), whatever the number of rays.
def logit(p):
    return math.log(p / (1 - p))


def snapshot_totals(before, rays, res, weight):
    totals = {}
    for r in before:
        for u in updates_of(r["origin"], r["end"], res, MODEL):
            totals[tuple(u["key"])] = totals.get(tuple(u["key"]), 0.0) + logit(u["p"])
    largest = {}
    for r in rays:
        for u in updates_of(r["origin"], r["end"], res, MODEL):
            k = tuple(u["key"])
            if weight == "point":
                totals[k] = totals.get(k, 0.0) + logit(u["p"])
            else:
                largest[k] = max(largest.get(k, 0.0), u["p"])
    for k, p in largest.items():
        totals[k] = totals.get(k, 0.0) + logit(p)
    return totals


O = [0.05, 0.05, 0.05]
FAN = [{"origin": O, "end": [1.05, 0.05 + dy, 0.05]} for dy in (-0.04, 0.0, 0.03, 0.07, 0.12)] + [{"origin": O, "end": [0.55, 0.05, 0.05]}]
for before, rays, weight in [([], [{"origin": O, "end": [0.35, 0.05, 0.05]}] * 3, "cell"),
                             ([], [{"origin": O, "end": [0.35, 0.05, 0.05]}] * 3, "point"),
                             ([], FAN, "cell"), ([], FAN, "point"),
                             ([{"origin": O, "end": [0.75, 0.05, 0.05]}] * 2, FAN, "cell")]:
    res = 0.1
    totals = snapshot_totals(before, rays, res, weight)
    keys = sorted(totals)[:14] + [(40000, 40000, 40000)]
    emit("ALG-snapshot-cell-update",
         dict(MODEL, before=before, rays=rays, resolution_m=res, weight=weight, query=[{"key": list(k)} for k in keys]),
         {"outside_tree": 0, "cells": [{"known": True, "log_odds": totals[k]} if k in totals else {"known": False} for k in keys]},
         {"abs": 1e-5, "why": "OctoMap stores and sums log-odds in float"})
far = [{"origin": O, "end": [4000.0, 0.05, 0.05]}, {"origin": O, "end": [0.35, 0.05, 0.05]}]
totals = snapshot_totals([], far[1:], 0.1, "cell")
keys = sorted(totals)
emit("ALG-snapshot-cell-update", dict(MODEL, before=[], rays=far, resolution_m=0.1, weight="cell", query=[{"key": list(k)} for k in keys]),
     {"outside_tree": 1, "cells": [{"known": True, "log_odds": totals[k]} for k in keys]},
     {"abs": 1e-5, "why": "OctoMap stores and sums log-odds in float"},
     note="an end 4000 m out lies outside the tree of 0.1 m cells (±3276.7 m): left out and counted")
emit("ALG-snapshot-cell-update", dict(MODEL, before=[], rays=FAN, resolution_m=0.1, weight="mean", query=[]), error="weight")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/map_2_5.py: numpy, OctoMap's key formula written "
              "out, a float32 voxel traversal in Python, math.log/exp, Python integers; EQ-3.6 checked against the "
              "counts printed in §3.2.5",
    "generator": "tools/vectors/map_2_5.py", "seed": SEED, "oracles": {"numpy": np.__version__},
    "spec": "spec/2.5-occupancy.md, spec/3.2-free-marking.md, spec/4.5-competitive-fusion.md (ALG-snapshot-cell-update)"})
