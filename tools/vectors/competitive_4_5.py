#!/usr/bin/python3
"""Conformance vectors for the significance of approximated points (spec/4.5-competitive-fusion.md):
EQ-4.10 … EQ-4.14, ALG-fused-significance, ALG-laser-trapezoid, ALG-approximated-points, ALG-laser-distance
and the event order of ALG-fused-integration.

The expected outputs are computed here, independently of fovx: the Gaussian of eq. 2.25 as scipy's
normal density, the reductions written out from the spec's formulas.

Run from the repository root:  /usr/bin/python3 tools/vectors/competitive_4_5.py > fixtures/vectors/4.5-competitive-fusion.jsonl
Needs Debian's python3-numpy and python3-scipy. Deterministic: fixed seed, shortest round-trip floats.
"""
import math

import cv2
import numpy as np
from scipy.stats import norm

from vectorfile import VectorFile

SEED = 20261217
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit
RATIO = {"abs": 1e-15, "why": "one product or quotient of numbers below 1"}
EXACT = {"abs": 0, "why": "extreme rows and flags"}
DENSITY = {"abs": 1e-12, "why": "scipy's normal density against the printed exponential, to rounding"}

# The laser model L of the laser-only map: p_free 0.4, p_unknown 0.5, σ_l 0.03 m, peak 0.8, Z_max 30 m.
P_FREE, P_UNKNOWN, SIGMA_L, Z_MAX = 0.4, 0.5, 0.03, 30.0
ETA_L = 0.3 * SIGMA_L * math.sqrt(2 * math.pi)


def laser_inputs():
    return {"p_free": P_FREE, "p_unknown": P_UNKNOWN, "sigma_m": SIGMA_L, "eta": ETA_L, "z_max_m": Z_MAX}


# EQ-4.10: eq. 2.25 with σ_E and the point's η; p = p_base + p_obj.
for case in range(6):
    sigma_e = SIGMA_L * rng.uniform(1, 10)
    eta = ETA_L * rng.uniform(0, 1)
    z_p = rng.uniform(1, 29)
    z = min(Z_MAX, max(0.0, z_p + rng.normal(0, 3 * sigma_e)))
    base = P_FREE if z < z_p else P_UNKNOWN
    p_obj = eta * norm.pdf(z, z_p, sigma_e) + (P_UNKNOWN - base) * math.sqrt(2 * math.pi) * sigma_e * norm.pdf(z, z_p, sigma_e)
    emit("EQ-4.10", dict(laser_inputs(), sigma_e_m=sigma_e, eta_point=eta, z_max_f_m=Z_MAX, z_m=z, z_p_m=z_p),
         {"p_obj": p_obj, "p": base + p_obj}, DENSITY)
emit("EQ-4.10", dict(laser_inputs(), sigma_e_m=0.01, eta_point=ETA_L, z_max_f_m=Z_MAX, z_m=5, z_p_m=5), error="sigma_e_m",
     note="σ_E below σ_l: EQ-4.9 makes σ_l the floor")
emit("EQ-4.10", dict(laser_inputs(), sigma_e_m=0.05, eta_point=1.0, z_max_f_m=Z_MAX, z_m=5, z_p_m=5), error="eta_point",
     note="the point's η beyond EQ-2.26's limit for σ_E, named apart from the laser's eta")
emit("EQ-4.10", dict(laser_inputs(), sigma_e_m=0.05, eta_point=ETA_L, z_max_f_m=0, z_m=5, z_p_m=5), error="z_max_f_m",
     note="Z_max,F named apart from the laser's z_max_m")
# Table 4.2's camera has no range limit (ERR-4.22): a point 40 m away, beyond the laser's 30 m, and a cell
# 2 m behind it in the unknown part that then reaches to infinity.
for z in (40.0, 42.0):
    p_obj = ETA_L * norm.pdf(z, 40.0, 0.05)
    emit("EQ-4.10", dict(laser_inputs(), sigma_e_m=0.05, eta_point=ETA_L, z_max_f_m="Infinity", z_m=z, z_p_m=40.0),
         {"p_obj": p_obj, "p": P_UNKNOWN + p_obj}, DENSITY, note="Z_max,F = ∞ (Table 4.2, ERR-4.22)")

# EQ-4.11: η_l·min(1, |kl|/|kp̃|).
for kl, kp in ((2.0, 1.0), (2.0, 2.0), (2.0, 5.0), (0.5, 40.0), (0.0, 0.0), (3.0, 0.0)):
    emit("EQ-4.11", {"eta_l": ETA_L, "kl_m": kl, "kp_m": kp}, {"eta_d": ETA_L * (1.0 if kp <= kl else kl / kp)}, RATIO)
emit("EQ-4.11", {"eta_l": ETA_L, "kl_m": -1.0, "kp_m": 2.0}, error="kl_m")

# EQ-4.12 and EQ-4.13.
for b, z_a, z_b in ((0.5, 0.008, 20.0), (2.0, 0.0036, 7.5), (0.05, 0.01, 100.0)):
    emit("EQ-4.12", {"b_m": b, "z_a_m": z_a, "z_b_m": z_b}, {"a_m": b * z_a / z_b}, RATIO)
emit("EQ-4.12", {"b_m": 1.0, "z_a_m": 0.01, "z_b_m": 0.0}, error="z_b_m")
for f, z in ((290.0, 10.0), (580.0, 29.0), (580.0, 0.5)):
    emit("EQ-4.13", {"f_px": f, "z_m": z}, {"pixels_per_m": f / z}, {"abs": 1e-12, "why": "one quotient"})
emit("EQ-4.13", {"f_px": 580.0, "z_m": -1.0}, error="z_m")
emit("EQ-4.13", {"f_px": "NaN", "z_m": 10.0}, error="f_px")

# EQ-4.14: constant up to Z_min, then Z_min/Z.
for z, z_min in ((5.0, 10.0), (10.0, 10.0), (20.0, 10.0), (47.3, 10.0), (3.0, 2.0)):
    emit("EQ-4.14", {"eta_l": ETA_L, "z_m": z, "z_min_m": z_min}, {"eta_z": ETA_L * (1.0 if z <= z_min else z_min / z)}, RATIO)
emit("EQ-4.14", {"eta_l": ETA_L, "z_m": 5.0, "z_min_m": 0.0}, error="z_min_m", note="Z_min must be positive (ERR-4.11)")

# ALG-fused-significance: the nested product, or the minimum.
for case in range(4):
    eta_d, eta_z = ETA_L * rng.uniform(0, 1), ETA_L * rng.uniform(0, 1)
    emit("ALG-fused-significance", {"eta_l": ETA_L, "eta_d": eta_d, "eta_z": eta_z, "combination": "product"},
         {"eta": eta_d * eta_z / ETA_L}, RATIO)
    emit("ALG-fused-significance", {"eta_l": ETA_L, "eta_d": eta_d, "eta_z": eta_z, "combination": "minimum"},
         {"eta": min(eta_d, eta_z)}, RATIO)
emit("ALG-fused-significance", {"eta_l": ETA_L, "eta_d": 2 * ETA_L, "eta_z": ETA_L, "combination": "product"}, error="eta_d",
     note="a reduction above η_l")
emit("ALG-fused-significance", {"eta_l": ETA_L, "eta_d": ETA_L, "eta_z": ETA_L, "combination": "sum"}, error="combination",
     note="an enum value the spec does not name is rejected by the input's name")

# ALG-laser-trapezoid: by brute force over every line through two points that bounds the set from one side.
def brute_force_legs(P):
    u_min, u_max = P[:, 0].min(), P[:, 0].max()
    u_mid = 0.5 * (u_min + u_max)
    best_upper, best_lower = None, None
    for a in P:
        for b in P:
            if not b[0] > a[0]:
                continue
            slope = (b[1] - a[1]) / (b[0] - a[0])
            rows = a[1] + (P[:, 0] - a[0]) * slope
            at = lambda u, a=a, slope=slope: a[1] + (u - a[0]) * slope  # noqa: E731
            if np.all(rows <= P[:, 1] + 1e-9) and (best_upper is None or at(u_mid) > best_upper(u_mid)):
                best_upper = at
            if np.all(rows >= P[:, 1] - 1e-9) and (best_lower is None or at(u_mid) < best_lower(u_mid)):
                best_lower = at
    return u_min, u_max, [best_upper(u_min), best_upper(u_max)], [best_lower(u_min), best_lower(u_max)]


TRAPEZOID = {"abs": 1e-9, "why": "lines through two points evaluated at the bases, in pixels up to 300"}
for case in range(5):
    u = rng.uniform(0, 300, int(rng.integers(2, 25)))
    P = np.column_stack([u, 100 + 0.2 * u + rng.normal(0, 3, len(u))])  # a projected scan line with some spread
    u_min, u_max, upper, lower = brute_force_legs(P)
    emit("ALG-laser-trapezoid", {"points_px": [float(x) for x in P.ravel()]},
         {"defined": True, "u_min": u_min, "u_max": u_max, "upper_rows_px": upper, "lower_rows_px": lower}, TRAPEZOID)
emit("ALG-laser-trapezoid", {"points_px": [3, 5, 3, 1, 3, 4]},
     {"defined": True, "u_min": 3, "u_max": 3, "upper_rows_px": [1, 1], "lower_rows_px": [5, 5]}, EXACT,
     note="all points in one column: horizontal legs through the extremes")
emit("ALG-laser-trapezoid", {"points_px": []}, {"defined": False}, EXACT)
emit("ALG-laser-trapezoid", {"points_px": [0, 0, 1, "NaN"]}, error="points_px[1]")

# ALG-approximated-points: the grid enumerated afresh, shapely's covers for the quadrilaterals.
from shapely.geometry import Point, Polygon  # noqa: E402


def sampled(camera, polygons, step, graze, z_max, T_o_from_c):
    K = np.array([[camera["fx_px"], 0, camera["cx_px"]], [0, camera["fy_px"], camera["cy_px"]], [0, 0, 1.0]])
    n_max = int(math.ceil(math.pi / 2 / step))
    out = {"polygon": [], "range_m": [], "p_o_m": [], "directions": 0, "no_polygon": 0, "grazing": 0, "far": 0}
    shapes = [Polygon(np.reshape(p["corners_ideal_px"], (4, 2))) for p in polygons]
    for j in range(-n_max, n_max + 1):
        for i in range(-n_max, n_max + 1):
            theta, phi = i * step, j * step
            d = np.array([math.sin(theta) * math.cos(phi), math.sin(phi), math.cos(theta) * math.cos(phi)])
            if d[2] <= 1e-9:
                continue
            q = (K @ d)[:2] / (K @ d)[2]
            if not (-0.5 <= q[0] < camera["width_px"] - 0.5 and -0.5 <= q[1] < camera["height_px"] - 0.5):
                continue
            out["directions"] += 1
            best = None
            for k, (p, shape) in enumerate(zip(polygons, shapes)):
                n, m = np.array(p["plane_normal"]), np.array(p["plane_centroid_m"])
                along = n @ d
                t = (n @ m) / along if along != 0 else float("nan")
                if shape.covers(Point(*q)) and t > 0 and (best is None or t < best[1]):
                    best = (k, t, abs(along))
            if best is None:
                out["no_polygon"] += 1
            elif math.asin(min(1.0, best[2])) < graze:
                out["grazing"] += 1
            elif best[1] > z_max:
                out["far"] += 1
            else:
                out["polygon"].append(best[0])
                out["range_m"].append(best[1])
                out["p_o_m"].append([float(x) for x in (T_o_from_c @ np.append(best[1] * d, 1))[:3]])
    return out


SAMPLING = {"abs": 1e-9, "why": "ray-plane meetings at up to 40 m; directions from libm's and numpy's sin and cos"}
small = {"width_px": 64, "height_px": 48, "fx_px": 100.0, "fy_px": 100.0, "cx_px": 31.5, "cy_px": 23.5}
for case in range(4):
    polygons = []
    for k in range(int(rng.integers(1, 4))):
        u0, v0 = rng.uniform(-10, 50), rng.uniform(-10, 40)
        corners = [u0, v0, u0 + rng.uniform(5, 40), v0 + rng.uniform(-3, 3), u0 + rng.uniform(5, 40), v0 + rng.uniform(5, 30),
                   u0 + rng.uniform(-3, 3), v0 + rng.uniform(5, 30)]
        n = -np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0])
        polygons.append({"plane_centroid_m": [float(x) for x in rng.uniform(-2, 2, 2)] + [float(rng.uniform(3, 45))],
                         "plane_normal": [float(x) for x in n / np.linalg.norm(n)], "corners_ideal_px": [float(c) for c in corners]})
    step = float(rng.uniform(0.01, 0.05))
    T = np.eye(4)
    T[:3, 3] = rng.uniform(-10, 10, 3)
    emit("ALG-approximated-points", dict(small, polygons=polygons, step_rad=step, grazing_angle_rad=math.radians(2.0),
                                         max_range_m=30.0, T_o_from_c=[[float(x) for x in row] for row in T]),
         sampled(small, polygons, step, math.radians(2.0), 30.0, T), SAMPLING)
floor = {"plane_centroid_m": [0.0, 1.5, 10.0], "plane_normal": [0.0, -1.0, 0.0],
         "corners_ideal_px": [-100.0, -100.0, 200.0, -100.0, 200.0, 200.0, -100.0, 200.0]}
emit("ALG-approximated-points", dict(small, polygons=[floor], step_rad=0.02, grazing_angle_rad=math.radians(2.0), max_range_m=30.0,
                                     T_o_from_c=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     sampled(small, [floor], 0.02, math.radians(2.0), 30.0, np.eye(4)), SAMPLING,
     note="a floor 1.5 m below: the row 0.02 rad below the horizon meets it at grazing incidence, the next ones beyond 30 m")
emit("ALG-approximated-points", dict(small, polygons=[floor], step_rad=0.02, grazing_angle_rad=math.radians(2.0),
                                     max_range_m="Infinity", T_o_from_c=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     sampled(small, [floor], 0.02, math.radians(2.0), math.inf, np.eye(4)), SAMPLING,
     note="the same floor with Z_max,F = ∞ (Table 4.2, ERR-4.22): every row past the grazing one meets it")
emit("ALG-approximated-points", dict(small, polygons=[], step_rad=-0.1, grazing_angle_rad=0.03, max_range_m=30.0,
                                     T_o_from_c=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     error="parameters.step_rad")
# The grid's bound a side is ceil(atan(e/f)/step) + 1, with e the farthest border of the pixel areas
# [-1/2, w - 1/2) x [-1/2, h - 1/2) from the principal point (the spec's text), 32 px for `small`:
# 250 gives 501² directions, twice with one polygon more than the conformance's 5·10⁵; 1e-6 rad asks for
# 314 161 a side, beyond the 20 000 of the library.
small_e = max(small["cx_px"] + 0.5, small["width_px"] - 0.5 - small["cx_px"], small["cy_px"] + 0.5,
              small["height_px"] - 0.5 - small["cy_px"])
emit("ALG-approximated-points", dict(small, polygons=[floor], step_rad=math.atan(small_e / small["fx_px"]) / 248.5, grazing_angle_rad=0.03,
                                     max_range_m=30.0, T_o_from_c=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     error="parameters.step_rad, polygons", limit=True, note="a grid of 501 × 501 directions for one polygon")
emit("ALG-approximated-points", dict(small, polygons=[], step_rad=1e-6, grazing_angle_rad=0.03, max_range_m=30.0,
                                     T_o_from_c=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     error="parameters.step_rad", limit=True, note="more than 40 001 directions a side")

# ALG-laser-distance: p̃ into the edge image (cv2.projectPoints with the pyramid level's K, the same
# distortion), the line through it along the search axis, clamped to the bases, meets the legs; the
# meetings go to full resolution (2·q), are undistorted (cv2.undistortPointsIter) and met with the plane.
def leg_row(point, direction, u):
    return point[1] + (u - point[0]) * direction[1] / direction[0]


def on_plane(camera, K, D, q_edge, centroid, normal, graze, z_max):
    q_full = 2.0 * np.asarray(q_edge, dtype=float)
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-15)
    x, y = cv2.undistortPointsIter(q_full.reshape(1, 1, 2), K, D, None, None, criteria).reshape(2)
    d = np.array([x, y, 1.0])
    along = normal @ d
    if along == 0 or (normal @ centroid) / along <= 0:
        return None
    if math.asin(min(1.0, abs(along) / np.linalg.norm(d))) < graze:
        return None
    return d * (normal @ centroid) / along


def laser_distance(c, trapezoid, axis, centroid, normal, p_c, graze, z_max):
    K = np.array([[c["fx_px"], 0, c["cx_px"]], [0, c["fy_px"], c["cy_px"]], [0, 0, 1.0]])
    K_edge = np.array([[c["fx_px"] / 2, 0, c["cx_px"] / 2], [0, c["fy_px"] / 2, c["cy_px"] / 2], [0, 0, 1.0]])
    D = np.array([c["k1"], c["k2"], c["p1"], c["p2"], c["k3"]])
    if p_c[2] <= 0:
        return {"defined": False}
    q, _ = cv2.projectPoints(np.asarray(p_c, dtype=float).reshape(1, 3), np.zeros(3), np.zeros(3), K_edge, D)
    q = q.reshape(2)
    s = q if axis == "columns" else q[::-1]
    u = min(max(s[0], trapezoid["u_min"]), trapezoid["u_max"])
    ends = []
    for leg in ("upper", "lower"):
        meeting = np.array([u, leg_row(trapezoid[leg + "_point_px"], trapezoid[leg + "_direction"], u)])
        p = on_plane(c, K, D, meeting if axis == "columns" else meeting[::-1], centroid, normal, graze, z_max)
        if p is None:
            return {"defined": False}
        ends.append(p)
    a, b = ends
    k, l = (a, b) if np.linalg.norm(a - p_c) >= np.linalg.norm(b - p_c) else (b, a)
    return {"defined": True, "kl_m": float(np.linalg.norm(k - l)), "kp_m": float(np.linalg.norm(k - p_c)),
            "k_c_m": [float(x) for x in k], "l_c_m": [float(x) for x in l]}


DISTANCE = {"abs": 1e-8, "why": "iterative undistortion (cv2 and ours) and ray-plane meetings at up to 30 m"}
lens = {"width_px": 640, "height_px": 480, "fx_px": 580.0, "fy_px": 580.0, "cx_px": 319.5, "cy_px": 239.5,
        "k1": -0.08, "k2": 0.02, "p1": 0.0005, "p2": -0.0003, "k3": 0.0}
for case in range(6):
    axis = "columns" if case % 2 == 0 else "rows"
    depth = float(rng.uniform(4, 20))
    tilt = rng.uniform(-0.5, 0.5, 2)
    n = -np.array([math.sin(tilt[0]), math.sin(tilt[1]), 1.0])
    n = n / np.linalg.norm(n)
    centroid = np.array([float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), depth])
    u_min = float(rng.uniform(40, 140))
    slope = float(rng.uniform(-0.2, 0.2))
    v_upper = float(rng.uniform(40, 110))
    trapezoid = {"u_min": u_min, "u_max": u_min + float(rng.uniform(0, 120)),
                 "upper_point_px": [u_min, v_upper], "upper_direction": [1.0, slope],
                 "lower_point_px": [u_min, v_upper + float(rng.uniform(2, 50))], "lower_direction": [1.0, slope + float(rng.uniform(-0.05, 0.05))]}
    # p̃: on the plane, along the ray of a random full-resolution pixel.
    ray = np.array([(rng.uniform(0, 640) - 319.5) / 580.0, (rng.uniform(0, 480) - 239.5) / 580.0, 1.0])
    p_c = ray * (n @ centroid) / (n @ ray)
    inputs = dict(lens, axis=axis, **trapezoid, plane_centroid_m=[float(x) for x in centroid], plane_normal=[float(x) for x in n],
                  p_c_m=[float(x) for x in p_c], grazing_angle_rad=math.radians(2.0), max_range_m=30.0)
    emit("ALG-laser-distance", inputs, laser_distance(lens, trapezoid, axis, centroid, n, p_c, math.radians(2.0), 30.0), DISTANCE)
floor_n, floor_m = np.array([0.0, -1.0, 0.0]), np.array([0.0, 1.0, 10.0])
legs_above = {"u_min": 100.0, "u_max": 220.0, "upper_point_px": [100.0, 60.0], "upper_direction": [1.0, 0.0],
              "lower_point_px": [100.0, 150.0], "lower_direction": [1.0, 0.0]}
emit("ALG-laser-distance", dict(lens, axis="columns", **legs_above, plane_centroid_m=list(floor_m), plane_normal=list(floor_n),
                                p_c_m=[0.0, 1.0, 10.0], grazing_angle_rad=math.radians(2.0), max_range_m=30.0),
     laser_distance(lens, legs_above, "columns", floor_m, floor_n, np.array([0.0, 1.0, 10.0]), math.radians(2.0), 30.0), EXACT,
     note="a floor 1 m below: the upper leg lies above the horizon and meets it behind the camera")
emit("ALG-laser-distance", dict(lens, axis="diagonal", **legs_above, plane_centroid_m=list(floor_m), plane_normal=list(floor_n),
                                p_c_m=[0.0, 1.0, 10.0], grazing_angle_rad=0.03, max_range_m=30.0), error="axis")

# ALG-fused-integration: the events in time order, scans first at equal times, stable within a kind.
for scans, exposures in (([0.1, 0.2, 0.3], [0.05, 0.2, 0.35]), ([0.5, 0.5, 1.0], [0.5, 0.0, 0.5]), ([], [0.3, 0.1]),
                         ([0.2, 0.1], [])):
    order = sorted([(t, 0, k) for k, t in enumerate(scans)] + [(t, 1, k) for k, t in enumerate(exposures)])
    emit("ALG-fused-integration", {"scan_end_times_s": scans, "exposure_times_s": exposures},
         {"kinds": ["scan" if kind == 0 else "exposure" for _, kind, _ in order], "indices": [k for _, _, k in order]}, EXACT)
emit("ALG-fused-integration", {"scan_end_times_s": [0.1, "NaN"], "exposure_times_s": []}, error="scan_end_times_s")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/competitive_4_5.py: scipy's normal density for eq. 2.25, "
              "the reductions written out from the spec, a brute force over point pairs for the laser trapezoid, the "
              "sampling grid enumerated afresh with shapely's covers for the polygons",
    "generator": "tools/vectors/competitive_4_5.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": __import__("scipy").__version__,
                "shapely": __import__("shapely").__version__, "opencv": cv2.__version__},
    "spec": "spec/4.5-competitive-fusion.md"})
