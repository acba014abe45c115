#!/usr/bin/python3
"""Conformance vectors for the cooperative fusion: ALG-edge-pixel (spec/4.3-preprocessing.md),
ALG-search-axis and ALG-column-search (spec/4.4-cooperative-fusion.md).

The expected outputs are computed here, independently of fovx: pixel rounding by math.floor, the
scan's principal direction by numpy's SVD of the centred points (for two points of extreme magnitude, their
difference in exact fractions), and the column search transcribed
from the spec as plain loops over numpy arrays.

Run from the repository root:  /usr/bin/python3 tools/vectors/fusion_4_4.py > fixtures/vectors/4.4-cooperative-fusion.jsonl
Needs Debian's python3-numpy. Deterministic: fixed seed, shortest round-trip floats.
"""
import math
from fractions import Fraction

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
emit("ALG-edge-pixel", {"q_px": [0.0, 0.0], "width_px": 0, "height_px": 480}, error="width_px", note="an image of no pixels")
emit("ALG-edge-pixel", {"q_px": [0.0, 0.0], "width_px": 1, "height_px": 1}, {"inside": True, "pixel": [0, 0]},
     {"abs": 0, "why": "integers"}, note="an image of one pixel")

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


def two_point_axis(p, q):
    """The direction of two distinct points is their difference: taken in exact fractions, scaled to a
    float by a power of two, so that coordinates of any magnitude give it."""
    du, dv = Fraction(q[0]) - Fraction(p[0]), Fraction(q[1]) - Fraction(p[1])
    scale = Fraction(2) ** -math.frexp(float(max(abs(du), abs(dv)) / 2))[1]
    u, v = float(abs(du) * scale), float(abs(dv) * scale)
    return {"defined": True, "axis": "columns" if v <= u else "rows", "beta_rad": math.atan2(v, u)}


# Two distinct points of any magnitude have an axis (2e200 apart the plain scatter overflows, 1e-200
# apart it vanishes).
for p, q, what in (([1e200, 1e200], [-1e200, -3e199], "2e200 apart"), ([1.5e308, -1.7e308], [-1.7e308, 1.6e308], "near the largest double"),
                   ([0.0, 1e-200], [3e-200, 0.0], "1e-200 apart"), ([1e6, 0.0], [1e6, 1e-200], "1e-200 apart at 1e6"),
                   ([-1e200, -1e200], [1e200, 1e200], "an exact diagonal of 2e200")):
    emit("ALG-search-axis", {"tail_px": p + q}, two_point_axis(p, q), ANGLE, note="two points " + what)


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
emit("ALG-column-search", {"edges": [[0, 0], [0, 0]], "seeds": [1, 0, 1, 1]}, error="seeds[1]",
     note="two seeds in one column would put the edge between them in U and in D (ERR-4.13): the later is named")
emit("ALG-column-search", {"edges": [[0, 0], [0, 0]], "seeds": [2, 0]}, error="seeds[0]")
emit("ALG-column-search", {"edges": [[0, 0, 0], [0, 0, 0]], "seeds": [2, 0, 0, 1, 2, 1]}, error="seeds[2]",
     note="seeds out of column order: the one sharing seeds[0]'s column is named by its given index")
emit("ALG-column-search", {"edges": [[0, 0], [0, 0]], "seeds": [0, 61308843212509]}, error="seeds[0]",
     note="found by the fuzzer: a seed beyond int reached a cast to int (undefined)")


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
# Found by the fuzzer: a spot of 10^11 px reaches beyond int; it covers the row and no more.
far = [([3.5, 2.0], 2.5e10, 3.0), ([1.0, 4.0], 12.0, 11.0)]
emit("ALG-pseudo-measurements", {"tail": [{"q_px": q, "range_m": r, "z_c_m": z} for q, r, z in far],
                                 "divergence_full_angle_rad": 0.0044, "focal_length_px": 290.0, "width_px": 8, "height_px": 6},
     {"seeds": column_seeds(far, 0.0044, 290.0, 8, 6)}, {"abs": 0, "why": "pixels, flags and ranges copied from the input"})
# Two spots wider than the image at one range: the upper row takes the shared columns, a real measurement
# of that range and row keeps its own column, and a nearer narrow spot keeps its pixel.
wide = [([2.2, 3.0], 9.0, 0.01), ([6.0, 1.0], 9.0, 0.01), ([9.0, 1.0], 9.0, 9.0), ([4.0, 4.0], 5.0, 5.0)]
emit("ALG-pseudo-measurements", {"tail": [{"q_px": q, "range_m": r, "z_c_m": z} for q, r, z in wide],
                                 "divergence_full_angle_rad": 0.0044, "focal_length_px": 290.0, "width_px": 12, "height_px": 6},
     {"seeds": column_seeds(wide, 0.0044, 290.0, 12, 6)}, {"abs": 0, "why": "pixels, flags and ranges copied from the input"})
emit("ALG-pseudo-measurements", {"tail": [{"q_px": [3.5, 2.0], "range_m": 2.5e10, "z_c_m": 3.0}],
                                 "divergence_full_angle_rad": 1.0, "focal_length_px": 290.0, "width_px": 65537, "height_px": 6},
     error="width_px", limit=True, note="found by the fuzzer: 332606220 columns, each seeded by one far spot, took 39 s and 4 GB")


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
emit("EQ-4.3", {"pixels": [2, 0, 2, 1], "max_distance_px": 1.0}, error="pixels[1]", note="two pixels in one column")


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
emit("ALG-trapezoids", {"U": [0, 1, 0, 2], "D": [0, 9, 1, 9], "max_distance_px": 1.5}, error="U[1]",
     note="U with two pixels in one column: the second is named")
emit("ALG-trapezoids", {"U": [0, 1, 1, 2], "D": [0, 9, 2, 9, 1, 9], "max_distance_px": 1.5}, error="D[2]",
     note="D with its columns out of order: the first out of order is named")
# A wide d_max lets three columns spread over 50 rows into one U-subset: with exact sums its scatter has
# s_uv = 0 and s_vv > s_uu, so the fitted line is vertical and gives no leg row (refused as U).
wide_U = [(0, 0), (1, 50), (2, 0)]
mean_u, mean_v = (Fraction(sum(p[i] for p in wide_U), len(wide_U)) for i in (0, 1))
s_uv = sum((u - mean_u) * (v - mean_v) for u, v in wide_U)
s_uu, s_vv = (sum((p[i] - m) ** 2 for p in wide_U) for i, m in ((0, mean_u), (1, mean_v)))
assert s_uv == 0 and s_vv > s_uu
emit("ALG-trapezoids", {"U": [x for p in wide_U for x in p], "D": [0, 100, 1, 101, 2, 102], "max_distance_px": 2.5}, error="U",
     note="a U-line fitted exactly vertical (s_uv = 0, s_vv > s_uu) has no row at a column")


# ---- §4.3.2 and §4.4.3: the buffer, the projection, the planes and polygons ----
# Independent tools: scipy's Rotation for the z-y'-x'' attitude, cv2.projectPoints and cv2.undistortPointsIter
# for the lens, numpy's eigendecomposition and SVD for the planes, shapely for point-in-polygon.
import cv2  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402
from shapely.geometry import Point, Polygon  # noqa: E402

CHAIN = {"abs": 1e-9, "why": "chains of rigid transforms with entries up to 50 m"}
LENS = {"abs": 1e-6, "why": "OpenCV's lens model evaluated in float64; undistortion iterated to 1e-12 px by both"}
PCA = {"abs": 1e-9, "why": "LAPACK's eigensolver and Eigen's agree to rounding on coordinates of tens of metres"}


def mat(a):
    return [[float(x) for x in row] for row in np.asarray(a)]


def vec(a):
    return [float(x) for x in np.asarray(a).ravel()]


def homogeneous(R, t):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    return T


def nav_solution(t_nav, p, vel, acc, euler, rates):
    return {"t_nav_s": t_nav, "t_o_b_m": vec(p), "v_o_b_m_s": vec(vel), "a_o_b_m_s2": vec(acc),
            "phi_rad": euler[0], "theta_rad": euler[1], "psi_rad": euler[2],
            "phi_rate_rad_s": rates[0], "theta_rate_rad_s": rates[1], "psi_rate_rad_s": rates[2]}


def T_o_from_b_at(nav, t):
    """EQ-2.13: constant acceleration and constant Euler-angle rates from the solution's validity time."""
    dt = t - nav["t_nav_s"]
    p = np.array(nav["t_o_b_m"]) + dt * np.array(nav["v_o_b_m_s"]) + 0.5 * dt * dt * np.array(nav["a_o_b_m_s2"])
    phi, theta, psi = (nav[k] + dt * nav[k.replace("_rad", "_rate_rad_s")] for k in ("phi_rad", "theta_rad", "psi_rad"))
    return homogeneous(Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix(), p)


def random_navigation(count):
    return [nav_solution(0.02 * k, rng.uniform(-20, 20, 3), rng.uniform(-5, 5, 3), rng.uniform(-1, 1, 3),
                         (rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-3, 3)), rng.uniform(-0.5, 0.5, 3))
            for k in range(count)]


def random_mounting():
    return homogeneous(Rotation.random(random_state=int(rng.integers(1 << 30))).as_matrix(), rng.uniform(-0.3, 0.3, 3))


def latest(navigation, t):
    return [n for n in navigation if n["t_nav_s"] <= t][-1]


# ALG-laser-buffer: the last n complete scans.
for case in range(4):
    ends = list(np.cumsum(rng.uniform(0.0, 0.05, int(rng.integers(0, 15)))))
    t_c, n = float(rng.uniform(-0.05, 0.6)), int(rng.integers(1, 10))
    complete = [k for k, e in enumerate(ends) if e <= t_c]
    emit("ALG-laser-buffer", {"t_end_s": vec(ends), "t_c_s": t_c, "scans": n}, {"buffered": complete[-n:] if complete else []}, EXACT)
emit("ALG-laser-buffer", {"t_end_s": [0.025, 0.05, 0.075], "t_c_s": 0.05, "scans": 9}, {"buffered": [0, 1]}, EXACT,
     note="a scan ending at the exposure is complete")
emit("ALG-laser-buffer", {"t_end_s": [0.05, 0.025], "t_c_s": 0.1, "scans": 9}, error="t_end_s[1]",
     note="the first end time out of order is named, by its index")
emit("ALG-laser-buffer", {"t_end_s": [0.0, "NaN"], "t_c_s": 0.1, "scans": 9}, error="t_end_s[1]")
emit("ALG-laser-buffer", {"t_end_s": [0.05], "t_c_s": 0.1, "scans": 0}, error="scans")

# EQ-4.1: a beam into o at its own time.
for case in range(4):
    navigation, T_b_l = random_navigation(4), random_mounting()
    t_m, p_l = float(rng.uniform(0.0, 0.1)), rng.uniform(-30, 30, 3)
    p_o = (T_o_from_b_at(latest(navigation, t_m), t_m) @ T_b_l @ np.append(p_l, 1))[:3]
    emit("EQ-4.1", {"navigation": navigation, "T_b_from_l": mat(T_b_l), "t_m_s": t_m, "p_l_m": vec(p_l)},
         {"status": "placed", "p_o_m": vec(p_o)}, CHAIN)
navigation = random_navigation(2)
emit("EQ-4.1", {"navigation": navigation, "T_b_from_l": mat(np.eye(4)), "t_m_s": -0.01, "p_l_m": [1, 2, 3]},
     {"status": "before_navigation"}, EXACT, note="measured before the first solution: skipped and counted")
emit("EQ-4.1", {"navigation": navigation, "T_b_from_l": mat(np.eye(4)), "t_m_s": 0.01, "p_l_m": [1, "NaN", 3]}, error="points[0].p_l_m")
emit("EQ-4.1", {"navigation": navigation, "T_b_from_l": mat(np.eye(4)), "t_m_s": "-Infinity", "p_l_m": [1, 2, 3]},
     error="t_m_s", note="no time, rather than a time before the first solution")


# EQ-4.2: the buffer into c at the exposure, projected with the lens by OpenCV.
def camera_inputs(width, height, f, distortion):
    return {"width_px": width, "height_px": height, "fx_px": f, "fy_px": f, "cx_px": (width - 1) / 2, "cy_px": (height - 1) / 2,
            "k1": distortion[0], "k2": distortion[1], "p1": distortion[2], "p2": distortion[3], "k3": distortion[4]}


def K_of(c):
    return np.array([[c["fx_px"], 0, c["cx_px"]], [0, c["fy_px"], c["cy_px"]], [0, 0, 1.0]])


def dist_of(c):
    return np.array([c["k1"], c["k2"], c["p1"], c["p2"], c["k3"]])


for case in range(5):
    navigation, T_b_c = random_navigation(4), random_mounting()
    camera = camera_inputs(320, 240, 290.0, (-0.08, 0.02, 0.001, -0.0005, 0.0))
    t_c = float(rng.uniform(0.0, 0.1))
    T_c_o = np.linalg.inv(T_o_from_b_at(latest(navigation, t_c), t_c) @ T_b_c)
    # a point in front of the camera, near its axis, so that it falls in the image (or just outside)
    p_c = np.array([rng.uniform(-4, 4), rng.uniform(-3, 3), rng.uniform(5, 20)]) * (1 if case < 4 else -1)
    p_o = (np.linalg.inv(T_c_o) @ np.append(p_c, 1))[:3]
    out = {"p_c_m": vec(p_c)}
    if p_c[2] <= 0:
        out["status"] = "behind_camera"
    else:
        q = cv2.projectPoints(p_c.reshape(1, 1, 3), np.zeros(3), np.zeros(3), K_of(camera), dist_of(camera))[0].ravel()
        inside = -0.5 <= q[0] < camera["width_px"] - 0.5 and -0.5 <= q[1] < camera["height_px"] - 0.5
        out.update({"status": "in_image" if inside else "outside_image", "q_px": vec(q)})
    emit("EQ-4.2", dict(camera, navigation=navigation, T_b_from_c=mat(T_b_c), t_c_s=t_c, p_o_m=vec(p_o)), out, LENS)
emit("EQ-4.2", dict(camera_inputs(320, 240, 290.0, (0, 0, 0, 0, 0)), navigation=random_navigation(2),
                    T_b_from_c=mat(np.eye(4)), t_c_s=-1.0, p_o_m=[0, 0, 10]), error="t_c_s",
     note="an exposure before the first navigation solution has no pose")


# ALG-segment-points: shapely's covers (boundary included); the first trapezoid takes a shared point.
def leg_rows(leg, u):
    (u0, v0, u1, v1) = leg
    return v0 + (u - u0) * (v1 - v0) / (u1 - u0)


for case in range(4):
    trapezoids, polygons, u = [], [], 0
    for k in range(int(rng.integers(1, 4))):
        first = u + int(rng.integers(0, 3))
        last = first + int(rng.integers(1, 12))
        upper = [first, float(rng.uniform(0, 15)), first + 5, float(rng.uniform(0, 15))]
        lower = [first, float(rng.uniform(30, 45)), first + 5, float(rng.uniform(30, 45))]
        if case == 0:  # level legs on whole rows: points on the boundary are exact
            upper, lower = [first, 5, first + 1, 5], [first, 20, first + 1, 20]
        trapezoids.append({"first_u": first, "last_u": last, "upper_px": upper, "lower_px": lower})
        l, r = first - 0.5, last + 0.5
        polygons.append(Polygon([(l, leg_rows(upper, l)), (r, leg_rows(upper, r)), (r, leg_rows(lower, r)), (l, leg_rows(lower, l))]))
        u = last + int(rng.integers(0, 2))
    points = [(float(rng.uniform(-2, u + 2)), float(rng.uniform(-5, 50))) for _ in range(30)]
    if case == 0:
        points += [(trapezoids[0]["first_u"] - 0.5, 5.0), (trapezoids[0]["last_u"] + 0.5, 12.0), (trapezoids[0]["first_u"], 20.0)]
    members = [[] for _ in trapezoids]
    for i, (x, y) in enumerate(points):
        for k, polygon in enumerate(polygons):
            if polygon.covers(Point(x, y)):
                members[k].append(i)
                break
    emit("ALG-segment-points", {"trapezoids": trapezoids, "points_px": [c for p in points for c in p]}, {"members": members}, EXACT)
# A leg's u difference 1e-600 of its v difference: below the smallest double (2^-1074), so its direction
# has no u and the leg no row at a column (refused as upper_px).
assert Fraction(1e-300) / Fraction(1e300) < Fraction(2) ** -1074
emit("ALG-segment-points", {"trapezoids": [{"first_u": 0, "last_u": 2, "upper_px": [0, 0, 1e-300, 1e300], "lower_px": [0, 10, 1, 10]}],
                            "points_px": [0, 5]}, error="upper_px",
     note="a leg vertical within double precision: its u difference underflows against its v difference")
# Legs whose points lie 2e308 apart: the difference overflows, its halves do not. The upper leg has row
# 0.5 at u = 0, so (0, 5) lies in the trapezoid and (0, 0.25) above it.
emit("ALG-segment-points", {"trapezoids": [{"first_u": 0, "last_u": 2, "upper_px": [-1e308, 0, 1e308, 1], "lower_px": [0, 10, 1, 10]}],
                            "points_px": [0, 5, 0, 0.25]}, {"members": [[0]]}, EXACT)


# EQ-4.4 … EQ-4.9 and ALG-plane-conditions: numpy's eigendecomposition of the scatter matrix.
def plane_cloud(n, noise, spread2):
    R = Rotation.random(random_state=int(rng.integers(1 << 30))).as_matrix()
    centre = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(8, 20)])
    s, t = rng.uniform(-2, 2, n), rng.uniform(-spread2, spread2, n)
    return centre + np.outer(s, R[:, 0]) + np.outer(t, R[:, 1]) + np.outer(noise * rng.standard_normal(n), R[:, 2])


for n, noise, spread2 in ((4, 0.0, 1.0), (12, 0.02, 0.5), (30, 0.05, 1.5), (7, 0.01, 0.02)):
    P = plane_cloud(n, noise, spread2)
    m = P.mean(axis=0)
    V = (P - m).T
    S = V @ V.T
    emit("EQ-4.4", {"points_m": vec(P)}, {"centroid_m": vec(m)}, PCA)
    emit("EQ-4.5", {"points_m": vec(P)}, {"centred_m": mat(V.T)}, PCA)
    emit("EQ-4.6", {"points_m": vec(P)}, {"scatter_m2": mat(S)}, PCA)
    lam, W = np.linalg.eigh(S)  # ascending
    for sigma_l, min_points in ((0.03, 4), (0.03, 3), (0.3, 4), (0.03, 5)):
        spread = math.sqrt(max(lam[1], 0) / n)
        condition = "too_few_points" if n < min_points else ("collinear" if spread < 2.0 * sigma_l else "defined")
        emit("ALG-plane-conditions", {"points_m": vec(P), "sigma_l_m": sigma_l, "min_points": min_points, "spread_factor": 2.0},
             {"condition": condition}, EXACT)
    normal = np.linalg.svd(P - m)[2][2]
    if normal @ m > 0:
        normal = -normal
    emit("EQ-4.7", {"points_m": vec(P)}, {"centroid_m": vec(m), "normal": vec(normal)}, PCA)
    emit("EQ-4.8", {"points_m": vec(P)}, {"variance_m2": max(lam[0], 0) / n, "printed_m2": max(lam[0], 0)},
         {"abs": 1e-12, "why": "the smallest eigenvalue of a scatter matrix of entries up to 10³ m², to rounding"})
emit("EQ-4.4", {"points_m": []}, error="points")
emit("ALG-plane-conditions", {"points_m": [0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1], "sigma_l_m": 0, "min_points": 4, "spread_factor": 2.0},
     error="sigma_l_m")
for variance, sigma_l in ((0.0, 0.03), (0.0004, 0.03), (0.0016, 0.03), (0.01, 0.001)):
    emit("EQ-4.9", {"variance_m2": variance, "sigma_l_m": sigma_l}, {"sigma_e_m": max(sigma_l, math.sqrt(variance))},
         {"abs": 1e-15, "why": "a square root"})
emit("EQ-4.9", {"variance_m2": -1e-6, "sigma_l_m": 0.03}, error="variance_m2")


# ALG-polygon-backprojection: full resolution, OpenCV's undistortion, the ray met with the plane.
def backprojected(camera, centroid, normal, q_edge, graze, z_max):
    q_full = 2.0 * np.asarray(q_edge, dtype=float)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-14)
    ideal = cv2.undistortPointsIter(q_full.reshape(1, 1, 2), K_of(camera), dist_of(camera), None, K_of(camera), criteria).ravel()
    d = np.linalg.solve(K_of(camera), np.append(ideal, 1.0))
    d /= np.linalg.norm(d)
    out = {"q_ideal_px": vec(ideal)}
    along = normal @ d
    t = (normal @ centroid) / along if along != 0 else float("nan")
    if not t > 0:
        out["status"] = "behind"
    elif math.asin(min(1.0, abs(along))) < graze:
        out["status"] = "grazing"
    else:
        out["p_c_m"] = vec(t * d)
        out["status"] = "far" if np.linalg.norm(t * d) > z_max else "valid"
    return out


camera = camera_inputs(640, 480, 580.0, (-0.08, 0.02, 0.0, 0.0, 0.0))
for centroid, normal, q_edge in (
        ([0, 0, 10], [0, 0, -1], [160, 120]), ([1, 2, 12], [0.1, -0.3, -1], [40.5, 200.25]),
        ([0, 1.5, 12], [0, -1, -0.01], [150, 121]), ([0, 1.5, 12], [0, -1, -0.2], [300, 230]),
        ([0, 0, -10], [0, 0, 1], [160, 120]), ([0, 0, 60], [0, 0, -1], [100, 60])):
    n = np.asarray(normal, dtype=float)
    n /= np.linalg.norm(n)
    emit("ALG-polygon-backprojection", dict(camera, plane_centroid_m=vec(centroid), plane_normal=vec(n), q_edge_px=q_edge,
                                            grazing_angle_rad=math.radians(2.0), max_range_m=30.0),
         backprojected(camera, np.asarray(centroid, dtype=float), n, q_edge, math.radians(2.0), 30.0), LENS)
emit("ALG-polygon-backprojection", dict(camera, plane_centroid_m=[0, 0, 60], plane_normal=[0, 0, -1], q_edge_px=[100, 60],
                                        grazing_angle_rad=math.radians(2.0), max_range_m="Infinity"),
     backprojected(camera, np.array([0.0, 0.0, 60.0]), np.array([0.0, 0.0, -1.0]), [100, 60], math.radians(2.0), math.inf), LENS,
     note="the wall 60 m ahead with Z_max,F = ∞ (Table 4.2, ERR-4.22): valid, not far")
emit("ALG-polygon-backprojection", dict(camera, plane_centroid_m=[0, 0, 10], plane_normal=[0, 0, -1], q_edge_px=["NaN", 120],
                                        grazing_angle_rad=math.radians(2.0), max_range_m=30.0),
     error="q_edge_px", note="the edge pixel by its own name, not the pyramid helper's q_level_px")


# ALG-plane-merging: transcribed from the spec with numpy.
def variance_of(P):
    P = np.asarray(P)
    return max(np.linalg.eigvalsh((P - P.mean(axis=0)).T @ (P - P.mean(axis=0)))[0], 0) / len(P)


def merging(segments, sigma_l, tau, min_points=4, factor=2.0):
    planes, plane_of, waiting = [], [-1] * len(segments), []
    for s, P in enumerate(segments):
        P = np.asarray(P).reshape(-1, 3)
        ok = len(P) >= min_points and math.sqrt(max(np.linalg.eigvalsh((P - P.mean(axis=0)).T @ (P - P.mean(axis=0)))[1], 0) / len(P)) >= factor * sigma_l
        if ok:
            plane_of[s] = len(planes)
            planes.append(P)
        elif len(P):
            waiting.append(s)
    merged = 0
    for s in waiting:
        P = np.asarray(segments[s]).reshape(-1, 3)
        changes = [variance_of(np.vstack([A, P])) - variance_of(A) for A in planes]
        candidates = [k for k, c in enumerate(changes) if c <= tau]
        if candidates:
            best = min(candidates, key=lambda k: (changes[k], k))
            planes[best] = np.vstack([planes[best], P])
            plane_of[s] = best
            merged += 1
    return plane_of, merged, len(segments) - len(planes) - merged


def line_on(depth_of, y, x0, n):
    return [[x0 + 0.1 * i, y, depth_of(x0 + 0.1 * i)] for i in range(n)]


for case in range(4):
    segments = []
    for k in range(int(rng.integers(2, 7))):
        tilt = float(rng.choice([0.0, 0.3]))
        x0, n = float(rng.uniform(-3, 3)), int(rng.integers(0, 10))
        P = line_on(lambda x: 10 + tilt * x, float(rng.uniform(-1, 1)), x0, n)
        if rng.uniform() < 0.4:
            P += line_on(lambda x: 10 + tilt * x, float(rng.uniform(-1, 1)), x0, 6)
        P = (np.asarray(P).reshape(-1, 3) + 0.005 * rng.standard_normal((len(P), 3))).tolist() if P else []
        segments.append(P)
    plane_of, merged, ambiguous = merging(segments, 0.03, 0.03 ** 2)
    emit("ALG-plane-merging", {"segments": [{"points_m": [c for p in P for c in p]} for P in segments], "sigma_l_m": 0.03,
                               "threshold_m2": 0.03 ** 2, "min_points": 4, "spread_factor": 2.0},
         {"plane_of_segment": plane_of, "merged": merged, "ambiguous": ambiguous}, EXACT)
emit("ALG-plane-merging", {"segments": [], "sigma_l_m": 0.03, "threshold_m2": -1, "min_points": 4, "spread_factor": 2.0},
     error="parameters.threshold_m2")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/fusion_4_4.py: math.floor rounding, numpy's SVD for "
              "the principal direction, the column search and the per-column seeds transcribed from the spec as "
              "plain loops; scipy's Rotation for attitudes, OpenCV's projectPoints and undistortPointsIter for the "
              "lens, numpy's eigendecomposition for planes, shapely for point-in-polygon",
    "generator": "tools/vectors/fusion_4_4.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "opencv": cv2.__version__, "scipy": __import__("scipy").__version__,
                "shapely": __import__("shapely").__version__},
    "spec": "spec/4.3-preprocessing.md, spec/4.4-cooperative-fusion.md, spec/4.5-competitive-fusion.md (EQ-4.8, EQ-4.9)"})
