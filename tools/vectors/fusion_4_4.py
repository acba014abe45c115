#!/usr/bin/python3
"""Conformance vectors for the cooperative fusion: ALG-edge-pixel (spec/4.3-preprocessing.md),
ALG-search-axis and ALG-column-search (spec/4.4-cooperative-fusion.md).

The expected outputs are computed here, independently of fovx: pixel rounding by math.floor, the
scan's principal direction by numpy's SVD of the centred points, and the column search transcribed
from the spec as plain loops over numpy arrays.

Run from the repository root:  /usr/bin/python3 tools/vectors/fusion_4_4.py > fixtures/vectors/4.4-cooperative-fusion.jsonl
Needs Debian's python3-numpy. Deterministic: fixed seed, shortest round-trip floats.
"""
import math

import numpy as np

from vectorfile import VectorFile

SEED = 20261215
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit
EXACT = {"abs": 0, "why": "integer pixels and flags"}
ANGLE = {"abs": 1e-12, "why": "an arctangent of the principal direction; numpy's SVD and Eigen's eigensolver agree to rounding"}

# ALG-edge-pixel: the nearest pixel centre; points on a pixel's left or upper edge belong to it.
for q in ([0.49, 0.5], [-0.5, 0.0], [-0.51, 0.0], [639.49, 479.49], [639.5, 0.0], [12.5, 7.5], [100.25, -0.5]):
    u, v = math.floor(q[0] + 0.5), math.floor(q[1] + 0.5)
    inside = 0 <= u < 640 and 0 <= v < 480
    emit("ALG-edge-pixel", {"q_px": q, "width_px": 640, "height_px": 480},
         {"inside": True, "pixel": [u, v]} if inside else {"inside": False}, EXACT)
emit("ALG-edge-pixel", {"q_px": [1.0, 1.0], "width_px": 640.5, "height_px": 480}, error="width_px")

# ALG-search-axis: columns when the principal direction is within 45 degrees of the u axis.
for case in range(6):
    theta = rng.uniform(0, math.pi)
    if abs(abs(math.cos(theta)) - abs(math.sin(theta))) < 0.05:
        theta += 0.2
    d = np.array([math.cos(theta), math.sin(theta)])
    start = rng.uniform(0, 300, 2)
    points = np.array([start + 3.0 * k * d + rng.uniform(-0.3, 0.3, 2) for k in range(int(rng.integers(5, 40)))])
    centred = points - points.mean(axis=0)
    direction = np.linalg.svd(centred)[2][0]
    beta = math.atan2(abs(direction[1]), abs(direction[0]))
    emit("ALG-search-axis", {"tail_px": points.ravel().tolist()},
         {"defined": True, "axis": "columns" if abs(direction[1]) <= abs(direction[0]) else "rows", "beta_rad": beta},
         ANGLE)
emit("ALG-search-axis", {"tail_px": [3.0, 4.0, 3.0, 4.0]}, {"defined": False}, EXACT,
     note="two identical points define no direction")
emit("ALG-search-axis", {"tail_px": [3.0, 4.0]}, {"defined": False}, EXACT)


# ALG-column-search: nearest edges above and below each seed; the border where there is none.
def column_search(edges, seeds):
    height = edges.shape[0]
    U, D, on_edges = [], [], 0
    for u, v in sorted(seeds):
        if edges[v, u]:
            on_edges += 1
            continue
        above = [w for w in range(v) if edges[w, u]]
        below = [w for w in range(v + 1, height) if edges[w, u]]
        U.append([u, above[-1], False] if above else [u, 0, True])
        D.append([u, below[0], False] if below else [u, height - 1, True])
    return U, D, on_edges


for case in range(5):
    width, height = int(rng.integers(3, 16)), int(rng.integers(3, 16))
    edges = (rng.uniform(size=(height, width)) < 0.2).astype(int)
    seeds = [(u, int(rng.integers(0, height))) for u in range(width) if rng.uniform() < 0.6]
    U, D, on_edges = column_search(edges, seeds)
    emit("ALG-column-search", {"edges": edges.tolist(), "seeds": [x for s in seeds for x in s]},
         {"U": U, "D": D, "seeds_on_edges": on_edges}, EXACT)
emit("ALG-column-search", {"edges": [[0, 0], [0, 0]], "seeds": [1, 0, 1, 1]}, error="seeds",
     note="two seeds in one column would put the edge between them in U and in D (ERR-4.13)")
emit("ALG-column-search", {"edges": [[0, 0], [0, 0]], "seeds": [2, 0]}, error="seeds")


# ALG-pseudo-measurements: each spot covers the columns within rho of its continuous centre; per column
# the nearest range wins (then the smaller row, then the real measurement).
def column_seeds(tail, gamma, f, width, height):
    best = {}
    for q, r, z in tail:
        u0, v0 = math.floor(q[0] + 0.5), math.floor(q[1] + 0.5)
        if not (0 <= u0 < width and 0 <= v0 < height):
            continue
        rho = f * 2.0 * r * math.tan(gamma / 2.0) / (2.0 * z)
        candidates = [(u0, True)] + [(u, False) for u in range(width) if u != u0 and abs(u - q[0]) <= rho]
        for u, real in candidates:
            key = (r, v0, not real)
            if u not in best or key < best[u][0]:
                best[u] = (key, [u, v0, r, real])
    return [best[u][1] for u in sorted(best)]


for case in range(4):
    gamma, f, width, height = 0.0044, 290.0, 320, 240
    tail = []
    for k in range(int(rng.integers(3, 25))):
        r = float(rng.uniform(2, 30))
        tail.append(([float(rng.uniform(-5, 325)), float(rng.uniform(0, 240))], r, r * float(rng.uniform(0.3, 1.0))))
    emit("ALG-pseudo-measurements",
         {"tail": [{"q_px": q, "range_m": r, "z_c_m": z} for q, r, z in tail], "divergence_full_angle_rad": gamma,
          "focal_length_px": f, "width_px": width, "height_px": height},
         {"seeds": column_seeds(tail, gamma, f, width, height)},
         {"abs": 0, "why": "pixels, flags and ranges copied from the input"})
emit("ALG-pseudo-measurements", {"tail": [{"q_px": [1, 1], "range_m": -1.0, "z_c_m": 1.0}], "divergence_full_angle_rad": 0.0044,
                                 "focal_length_px": 290.0, "width_px": 320, "height_px": 240}, error="tail[0].range_m")


# EQ-4.3: the boundary pixels split into straight runs; lines by numpy's SVD of the centred pixels.
def line_distance(run, p):
    centres = np.array(run, dtype=float)
    mean = centres.mean(axis=0)
    direction = np.linalg.svd(centres - mean)[2][0]
    d = np.array(p, dtype=float) - mean
    return abs(direction[0] * d[1] - direction[1] * d[0])


def split_into_lines(pixels, d_max):
    subsets, singletons, i = [], 0, 0
    while i < len(pixels):
        if i + 1 == len(pixels) or pixels[i + 1][0] != pixels[i][0] + 1:
            singletons, i = singletons + 1, i + 1
            continue
        run, j = [pixels[i], pixels[i + 1]], i + 2
        while j < len(pixels) and pixels[j][0] == run[-1][0] + 1 and line_distance(run, pixels[j]) <= d_max:
            run.append(pixels[j])
            j += 1
        subsets.append([run[0][0], run[-1][0]])
        i = j
    return subsets, singletons


for case in range(5):
    pixels, v = [], int(rng.integers(0, 100))
    for u in range(int(rng.integers(5, 40))):
        if rng.uniform() < 0.1:
            continue
        v += int(rng.choice([0, 0, 0, 1, -1, 5]))
        pixels.append([u, v])
    d_max = float(rng.choice([0.5, 1.0, 1.5, 3.0]))
    subsets, singletons = split_into_lines(pixels, d_max)
    emit("EQ-4.3", {"pixels": [x for p in pixels for x in p], "max_distance_px": d_max},
         {"subsets": subsets, "singletons": singletons}, EXACT)
emit("EQ-4.3", {"pixels": [2, 0, 2, 1], "max_distance_px": 1.0}, error="pixels", note="two pixels in one column")


# ALG-trapezoids: every upper and lower run overlapping in two or more columns, legs from numpy's SVD.
def runs_with_lines(pixels, d_max):
    runs = []
    for first, last in split_into_lines(pixels, d_max)[0]:
        run = np.array([p for p in pixels if first <= p[0] <= last], dtype=float)
        mean = run.mean(axis=0)
        runs.append((first, last, mean, np.linalg.svd(run - mean)[2][0]))
    return runs


def row_at(mean, direction, u):
    return mean[1] + (u - mean[0]) * direction[1] / direction[0]


def boundary(v_lo, v_hi):
    pixels, v = [], int(rng.integers(v_lo, v_hi))
    for u in range(30):
        if rng.uniform() < 0.12:
            continue
        v = int(np.clip(v + rng.choice([0, 0, 1, -1, 6, -6]), v_lo, v_hi))
        pixels.append([u, v])
    return pixels


for case in range(4):
    U, D, d_max = boundary(0, 40), boundary(60, 100), 1.5
    trapezoids, single, crossed = [], 0, 0
    for f1, l1, m1, d1 in runs_with_lines(U, d_max):
        for f2, l2, m2, d2 in runs_with_lines(D, d_max):
            first, last = max(f1, f2), min(l1, l2)
            if last < first:
                continue
            if last == first:
                single += 1
                continue
            left, right = first - 0.5, last + 0.5
            corners = [[left, row_at(m1, d1, left)], [right, row_at(m1, d1, right)],
                       [right, row_at(m2, d2, right)], [left, row_at(m2, d2, left)]]
            if not (corners[0][1] < corners[3][1] and corners[1][1] < corners[2][1]):
                crossed += 1
                continue
            trapezoids.append({"first_u": first, "last_u": last, "corners_px": corners})
    trapezoids.sort(key=lambda z: z["first_u"])
    emit("ALG-trapezoids", {"U": [x for p in U for x in p], "D": [x for p in D for x in p], "max_distance_px": d_max},
         {"trapezoids": trapezoids, "single_column": single, "crossed_legs": crossed},
         {"abs": 1e-9, "why": "leg rows from numpy's SVD and Eigen's eigensolver, extrapolated half a pixel"})
emit("ALG-trapezoids", {"U": [0, 1, 0, 2], "D": [0, 9, 1, 9], "max_distance_px": 1.5}, error="pixels",
     note="U with two pixels in one column")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/fusion_4_4.py: math.floor rounding, numpy's SVD for "
              "the principal direction, the column search and the per-column seeds transcribed from the spec as "
              "plain loops",
    "generator": "tools/vectors/fusion_4_4.py", "seed": SEED,
    "oracles": {"numpy": np.__version__},
    "spec": "spec/4.3-preprocessing.md, spec/4.4-cooperative-fusion.md"})
