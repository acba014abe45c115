#!/usr/bin/python3
"""Conformance vectors for spec/3.1-calibration.md: EQ-3.1, EQ-3.2, EQ-3.3, ALG-regression-line,
ALG-calibration-solver, ALG-calibration-uncertainty, ALG-leg-pairing, ALG-calibration-errors, ALG-target-laser-features and
ALG-target-image-corners.

Computed independently of fovx: numpy for the distances (2D cross products), the projection and the
cost; numpy's SVD for the regression line; scipy.optimize.least_squares (MINPACK's LM through scipy)
on the same signed residuals for the solver, with target views generated here in numpy; numpy central
differences of those residuals for the solver's standard deviations; the leg
pairing's rule and the laser rules transcribed in numpy; scipy's Euler angles for the error measures;
targets drawn with known corners by OpenCV's Python bindings.

Run from the repository root:  /usr/bin/python3 tools/vectors/calibration_3_1.py > fixtures/vectors/3.1-calibration.jsonl
Needs Debian's python3-numpy and python3-scipy. Deterministic: fixed seed.
"""
import decimal
import fractions

import numpy as np
import scipy
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from vectorfile import VectorFile

SEED = 20261214
rng = np.random.default_rng(SEED)
vectors = VectorFile()
CLOSE = {"abs": 1e-9, "why": "a few products and one square root"}


def signed_distance(a, b, e):
    ab, ae = np.subtract(b, a), np.subtract(e, a)
    return float((ab[0] * ae[1] - ab[1] * ae[0]) / np.linalg.norm(ab))


# EQ-3.1
for a, b, e in [((0, 0), (10, 0), (3, 4)), ((0, 0), (4, 3), (3, -4)), ((10, 0), (0, 0), (3, 4)),
                tuple(tuple(rng.uniform(-300, 900, 2)) for _ in range(3))]:
    d = signed_distance(a, b, e)
    vectors.emit("EQ-3.1", {"a": list(a), "b": list(b), "e": list(e)}, {"d_px": abs(d), "signed_d_px": d}, CLOSE)
vectors.emit("EQ-3.1", {"a": [1, 1], "b": [1, 1], "e": [0, 0]}, error="b")


def signed_distance_exact(a, b, e):
    """The same in 60-digit decimal arithmetic, whose exponents do not overflow: corners far beyond 1e154
    px or closer than 1e-154 px, where the squared norm in doubles overflows or underflows."""
    with decimal.localcontext() as context:
        context.prec, context.Emax, context.Emin = 60, 10**6, -10**6
        (ax, ay), (bx, by), (ex, ey) = ([decimal.Decimal(x) for x in p] for p in (a, b, e))
        d = ((bx - ax) * (ey - ay) - (by - ay) * (ex - ax)) / ((bx - ax) ** 2 + (by - ay) ** 2).sqrt()
        return float(d)


for a, b, e in [((0, 0), (1e308, 0), (5, 3)), ((0, 0), (-1e308, 0), (5, 3)), ((0, 0), (1e-170, 1e-170), (0, 1)),
                ((2, 0), (2, 1e300), (1e300, 7)), ((0, 0), (1e200, 1e200), (1e200, -1e200))]:
    d = signed_distance_exact(a, b, e)
    vectors.emit("EQ-3.1", {"a": list(a), "b": list(b), "e": list(e)}, {"d_px": abs(d), "signed_d_px": d},
                 {"rel": 1e-15, "why": "a unit direction and one cross product; exact decimal arithmetic as oracle"},
                 note="the squared norm of b - a is beyond the doubles; the distance is not")
vectors.emit("EQ-3.1", {"a": [-1e308, 0], "b": [1e308, 0], "e": [0, 0]}, error="b - a", limit=True)

# EQ-3.3
for m0, n, u in [((0, 0, 0), (2, 0, 0), (3, 4, 5)), ((1, 1, 0), (1, 1, 0), (3, 1, 7)),
                 (tuple(rng.uniform(-5, 5, 3)), tuple(rng.uniform(-1, 1, 3)), tuple(rng.uniform(-5, 5, 3)))]:
    m0, n, u = np.array(m0, float), np.array(n, float), np.array(u, float)
    E = m0 + n * (n @ (u - m0)) / (n @ n)
    vectors.emit("EQ-3.3", {"m0": m0.tolist(), "n": n.tolist(), "u": u.tolist()}, {"E": E.tolist()}, CLOSE)
vectors.emit("EQ-3.3", {"m0": [0, 0, 0], "n": [0, 0, 0], "u": [1, 1, 1]}, error="n")
# Where n·n or n·(u − m0) leaves the doubles: the same foot in exact rational arithmetic on the inputs'
# binary values (Fraction is exact for a double).
for m0, n, u in [((0, 0, 0), (1e308, 0, 0), (3, 4, 5)), ((0, 0, 0), (1e-200, 1e-200, 0), (3, 1, 7)),
                 ((0, 0, 0), (1e150, 0, 0), (1e200, 0, 0))]:
    m0_, n_, u_ = ([fractions.Fraction(c) for c in v] for v in (m0, n, u))
    lam = sum(a * (b - c) for a, b, c in zip(n_, u_, m0_)) / sum(a * a for a in n_)
    vectors.emit("EQ-3.3", {"m0": list(m0), "n": list(n), "u": list(u)},
                 {"E": [float(c + a * lam) for c, a in zip(m0_, n_)]},
                 {"abs": 1e-14, "rel": 1e-15, "why": "a unit vector of a rounded 1/sqrt(2) in place of n"})

# ALG-regression-line: the first right singular vector of the centred points, pointing first → last.
for count in (3, 10, 40):
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    points = np.arange(count)[:, None] * 0.05 * direction + 0.005 * rng.normal(size=(count, 3)) + rng.uniform(-2, 2, 3)
    mean = points.mean(axis=0)
    n = np.linalg.svd(points - mean)[2][0]
    if n @ (points[-1] - points[0]) < 0:
        n = -n
    vectors.emit("ALG-regression-line", {"points": points.ravel().tolist()}, {"m0": mean.tolist(), "n": n.tolist()},
                 {"abs": 1e-9, "why": "an eigenvector of a well-separated 3x3 scatter matrix"})
vectors.emit("ALG-regression-line", {"points": [1, 1, 1, 1, 1, 1]}, error="points")

# Views of the target (apex (0, 0.7), base (±0.4, 0) in its frame) for EQ-3.2 and the solver.
K = np.array([[580.0, 0, 319.5], [0, 580.0, 239.5], [0, 0, 1]])


def transform(rotvec, t):
    T = np.eye(4)
    T[:3, :3] = Rotation.from_rotvec(rotvec).as_matrix()
    T[:3, 3] = t
    return T


def project(p):
    q = K @ p
    return q[:2] / q[2]


def view(T_c_from_l):
    T_l_from_c = np.linalg.inv(T_c_from_l)
    while True:
        p_l = np.array([rng.uniform(-0.4, 0.4), 0.0, rng.uniform(1.5, 4.0)])
        on_plane = (T_c_from_l @ np.append(p_l, 1))[:3]
        R = np.diag([1.0, -1.0, -1.0]) @ Rotation.from_euler("ZYX", rng.uniform(-25, 25, 3), degrees=True).as_matrix()
        origin = on_plane - R @ np.array([0, rng.uniform(0.3, 0.7) * 0.7, 0])
        A, B, C = (R @ np.array(c) + origin for c in ((0, 0.7, 0), (-0.4, 0, 0), (0.4, 0, 0)))
        crossings = []
        for lo, hi in ((B, A), (C, A)):
            p, q = ((T_l_from_c @ np.append(x, 1))[:3] for x in (lo, hi))
            if (p[1] > 0) == (q[1] > 0):
                break
            crossings.append(p + p[1] / (p[1] - q[1]) * (q - p))
        if len(crossings) == 2 and min(A[2], B[2], C[2]) > 0:
            return {"a": project(A).tolist(), "b": project(B).tolist(), "c": project(C).tolist(),
                    "E": crossings[0].tolist(), "F": crossings[1].tolist()}


def residuals(T, views):
    r = []
    for v in views:
        for corner, point in (("b", "E"), ("c", "F")):
            e = project((T @ np.append(v[point], 1))[:3])
            r.append(signed_distance(v["a"], v[corner], e))
    return np.array(r)


truth = transform(np.radians([1.5, -2.0, 1.0]), [0.012, 0.083, -0.015])
for count in (6, 10):
    views = [view(truth) for _ in range(count)]
    for T in (truth, transform(np.radians([3.0, 0.5, -1.0]), [0.0, 0.07, 0.0])):
        r = residuals(T, views)
        printed = float(sum((abs(r[2 * i]) + abs(r[2 * i + 1])) ** 2 for i in range(count)))
        vectors.emit("EQ-3.2", {"K": K.tolist(), "T_c_from_l": T.tolist(), "views": views},
                     {"cost_printed": printed, "residuals": r.tolist()},
                     {"abs": 1e-6, "why": "projections of points metres away, pixels to 1e-6"})


def solve(views, x0):
    fit = least_squares(lambda x: residuals(transform(x[:3], x[3:]), views), x0, method="lm", xtol=1e-15,
                        ftol=1e-15, gtol=1e-15)
    return transform(fit.x[:3], fit.x[3:]), float(fit.cost * 2)


def noisy_views(count, noise_px):
    """count views of the truth, every corner moved by normal noise of noise_px in u and v."""
    views = [view(truth) for _ in range(count)]
    for v in views:
        for corner in "abc":
            v[corner] = (np.array(v[corner]) + rng.normal(0, noise_px, 2)).tolist()
    return views


for count, noise_px in ((8, 0.0), (12, 0.0), (15, 0.5)):
    views = noisy_views(count, noise_px)
    T, cost = solve(views, np.zeros(6))
    vectors.emit("ALG-calibration-solver", {"K": K.tolist(), "initial": np.eye(4).tolist(), "views": views},
                 {"T_c_from_l": T.tolist(), "cost": cost},
                 {"abs": 1e-6, "why": "two LM implementations converging to the same minimum"},
                 note="noise-free: the answer is the truth" if noise_px == 0 else "0.5 px corner noise")
vectors.emit("ALG-calibration-solver", {"K": K.tolist(), "initial": np.eye(4).tolist(),
                                        "views": [view(truth) for _ in range(5)]}, error="views")

# ALG-leg-pairing: the spec's rule transcribed: the apex alone on its side of the line e→f, E's leg the one
# that line meets nearer to e.
def leg_pairing(v, K_, T):
    def image_of(p_l):
        p = (T @ np.append(p_l, 1))[:3]
        return None if p[2] <= 1e-9 else (K_ @ p)[:2] / (K_ @ p)[2]

    e, f = image_of(v["E"]), image_of(v["F"])
    if e is None or f is None or np.linalg.norm(f - e) <= 1e-9:
        return {"paired": False}
    corners = [np.array(v[k], float) for k in "abc"]
    side = [signed_distance(e, f, x) for x in corners]
    apexes = [k for k in range(3) if (side[k] > 0) != (side[(k + 1) % 3] > 0)
              and (side[(k + 1) % 3] > 0) == (side[(k + 2) % 3] > 0)]
    if not apexes:
        return {"paired": False}
    apex = apexes[0]
    first, second = [k for k in range(3) if k != apex]
    d = f - e

    def along(k):
        u = corners[k] - corners[apex]
        return np.linalg.solve(np.column_stack([d, -u]), corners[apex] - e)[0]

    to_first = abs(along(first)) + abs(along(second) - 1)
    to_second = abs(along(second)) + abs(along(first) - 1)
    e_end = first if to_first <= to_second else second
    f_end = 3 - apex - e_end
    r = [signed_distance(corners[apex], corners[end], q) for end, q in ((e_end, e), (f_end, f))]

    def angle(u):
        return float(np.degrees(np.arccos(min(1.0, abs(d @ u) / (np.linalg.norm(d) * np.linalg.norm(u))))))

    return {"paired": True, "apex": apex, "e_leg_end": e_end, "apex_margin_px": float(min(abs(x) for x in side)),
            "leg_margin_px": float(0.5 * abs(to_first - to_second) * np.linalg.norm(d)),
            "rms_px": float(np.sqrt(np.mean(np.square(r)))),
            "crossing_angle_deg": min(angle(corners[e_end] - corners[apex]), angle(corners[f_end] - corners[apex]))}


PAIRING_TOL = {"abs": 1e-6, "why": "projections and 2x2 solves in pixels"}
hand_K = np.array([[100.0, 0, 200], [0, 100.0, 150], [0, 0, 1]])
hand = {"a": [100, 250], "b": [300, 250], "c": [200, 50], "E": [-1, 0, 2], "F": [1, 0, 2]}
vectors.emit("ALG-leg-pairing", {"K": hand_K.tolist(), "T_c_from_l": np.eye(4).tolist(), **hand},
             leg_pairing(hand, hand_K, np.eye(4)), PAIRING_TOL, note="the spec's hand example, given base-first")
nominal = transform(np.zeros(3), [0.0, 0.07, 0.0])
for order, T in (((0, 1, 2), truth), ((2, 0, 1), truth), ((1, 2, 0), nominal), ((0, 2, 1), nominal)):
    v = view(truth)
    given = dict(v, **{k: v["abc"[i]] for k, i in zip("abc", order)})
    vectors.emit("ALG-leg-pairing", {"K": K.tolist(), "T_c_from_l": T.tolist(), **given}, leg_pairing(given, K, T),
                 PAIRING_TOL)
vectors.emit("ALG-leg-pairing", {"K": hand_K.tolist(), "T_c_from_l": np.eye(4).tolist(), **dict(hand, c=["NaN", 50])},
             error="view.c_px", note="the corner c by its own name, not as the distance's point e")
vectors.emit("EQ-3.2", {"K": hand_K.tolist(), "T_c_from_l": np.eye(4).tolist(), "views": [hand, dict(hand, c=[200, "NaN"])]},
             error="views[1].c_px", note="the second view's corner c, not the distance's b (ac is its line)")
missed = dict(hand, c=[200, 160])
vectors.emit("ALG-leg-pairing", {"K": hand_K.tolist(), "T_c_from_l": np.eye(4).tolist(), **missed}, {"paired": False},
             {"abs": 0, "why": "the row v = 150 leaves all corners below it"})


# ALG-calibration-errors: scipy's intrinsic ZYX Euler angles, differences wrapped to (-180, 180].
def calibration_errors(estimate, truth_):
    angles = [Rotation.from_matrix(M[:3, :3]).as_euler("ZYX") for M in (estimate, truth_)]
    wrapped = np.abs((angles[0] - angles[1] + np.pi) % (2 * np.pi) - np.pi)
    return {"eps_t_m": float(np.mean(np.abs(estimate[:3, 3] - truth_[:3, 3]))),
            "eps_phi_deg": float(np.degrees(np.mean(wrapped))),
            "translation_norm_m": float(np.linalg.norm(estimate[:3, 3] - truth_[:3, 3])),
            "rotation_angle_deg": float(np.degrees(
                Rotation.from_matrix(estimate[:3, :3].T @ truth_[:3, :3]).magnitude()))}


def euler_pose(zyx_deg, t):
    T = np.eye(4)
    T[:3, :3] = Rotation.from_euler("ZYX", zyx_deg, degrees=True).as_matrix()
    T[:3, 3] = t
    return T


for estimate, truth_ in ((euler_pose([3, -2, 1], [0.03, 0.01, 0.5]), euler_pose([0, 0, 0], [0, 0.07, 0.5])),
                         (euler_pose([179, 0, 0], [0, 0, 0]), euler_pose([-179, 0, 0], [0, 0, 0])),
                         (euler_pose(rng.uniform(-60, 60, 3), rng.uniform(-1, 1, 3)),
                          euler_pose(rng.uniform(-60, 60, 3), rng.uniform(-1, 1, 3)))):
    vectors.emit("ALG-calibration-errors", {"estimate": estimate.tolist(), "truth": truth_.tolist()},
                 calibration_errors(estimate, truth_), {"abs": 1e-9, "why": "Euler angles of two rotations"})
vectors.emit("ALG-calibration-errors", {"estimate": (2 * np.eye(4)).tolist(), "truth": np.eye(4).tolist()},
             error="estimate")

# ALG-target-laser-features: the rules of the spec, transcribed, on synthetic scans of a flat target.
def synthetic_scan(depth=2.0, tilt=0.0, half_width=0.5, strips=(-0.2, 0.25), bright_background=None):
    phis = -0.5 + 0.005 * np.arange(201)
    r = depth / (np.cos(phis) - tilt * np.sin(phis))
    on = np.abs(r * np.sin(phis)) <= half_width
    ranges = np.where(on, r, 5.0 / np.cos(phis))
    intensities = np.where(on, 500.0, 100.0)
    for x in strips:
        k = int(np.argmin(np.where(on, np.abs(r * np.sin(phis) - x), np.inf)))
        intensities[k] = 12000.0
    if bright_background is not None:
        intensities[bright_background] = 20000.0
    return ranges, intensities


def laser_features(ranges, intensities, first=-0.5, step=0.005, min_peak=1000.0, to_median=2.5, dmin=0.05, dmax=1.2,
                   jump=0.1, outliers=0.2, max_rms=0.03, max_incidence_deg=75.0):
    n = len(ranges)
    phis = first + step * np.arange(n)
    pts = np.stack([ranges * np.sin(phis), np.zeros(n), ranges * np.cos(phis)], axis=1)
    ok = np.isfinite(ranges)
    norm = np.where(ok, intensities * np.where(ok, ranges, 0) ** 2, 0)
    floor = to_median * np.median(norm[ok])

    def same(i, j):
        return ok[i] and ok[j] and abs(ranges[i] - ranges[j]) <= jump

    peaks = [i for i in range(n) if ok[i] and intensities[i] >= min_peak and norm[i] >= floor
             and intensities[i] >= (intensities[i - 1] if i > 0 else -1) and intensities[i] > (intensities[i + 1] if i + 1 < n else -1)
             and (same(i, max(i - 1, 0)) or same(i, min(i + 1, n - 1)))]
    if len(peaks) < 2:
        return None

    def on_chord(a, b):
        along = (pts[b] - pts[a]) / np.linalg.norm(pts[b] - pts[a])
        return [pts[i] for i in range(a + 1, b) if ok[i] and np.linalg.norm(np.cross(pts[i] - pts[a], along)) <= jump]

    best, strength = None, -1
    for x in range(len(peaks)):
        for y in range(x + 1, len(peaks)):
            a, b = peaks[x], peaks[y]
            if not dmin <= np.linalg.norm(pts[b] - pts[a]) <= dmax:
                continue
            if (b - a - 1) - len(on_chord(a, b)) > outliers * (b - a - 1):
                continue
            if min(intensities[a], intensities[b]) > strength:
                best, strength = (a, b), min(intensities[a], intensities[b])
    if best is None:
        return None
    r0, r1 = best
    between = np.array(on_chord(r0, r1))
    mean = between.mean(axis=0)
    direction = np.linalg.svd(between - mean)[2][0]
    if direction @ (between[-1] - between[0]) < 0:
        direction = -direction
    if len(between) < 3:
        return None
    off_line = between - mean - np.outer((between - mean) @ direction, direction)
    if np.sqrt(np.mean(np.sum(off_line ** 2, axis=1))) > max_rms:
        return None
    if np.degrees(np.arcsin(min(1.0, abs(mean @ direction) / np.linalg.norm(mean)))) > max_incidence_deg:
        return None

    def flank(start, step_):
        edge, nxt = start, start + step_
        while 0 <= nxt < n:
            if same(edge, nxt):
                edge = nxt
            elif 0 <= nxt + step_ < n and same(edge, nxt + step_):
                edge = nxt = nxt + step_
            else:
                break
            nxt += step_
        return edge

    foot = [mean + direction * (direction @ (pts[k] - mean)) for k in (r0, r1)]
    return {"found": True, "r0": r0, "r1": r1, "d0": flank(r0, -1), "d1": flank(r1, 1), "E": foot[0].tolist(),
            "F": foot[1].tolist()}


for kwargs in ({}, {"bright_background": 10}, {"depth": 3.0, "tilt": 0.5, "strips": (-0.15, 0.2)}, {"strips": (-0.2,)},
               {"tilt": 3.0, "half_width": 0.3, "strips": (-0.05, 0.05)},
               {"tilt": 5.0, "half_width": 0.3, "strips": (-0.05, 0.05)}):
    ranges, intensities = synthetic_scan(**kwargs)
    out = laser_features(ranges, intensities) or {"found": False}
    vectors.emit("ALG-target-laser-features", {"ranges_m": ranges.tolist(), "intensities": intensities.tolist(),
                                               "first_beam_angle_rad": -0.5, "angular_step_rad": 0.005},
                 out, {"abs": 1e-9, "why": "beam indices, and the feet of two points on a fitted line"})
ranges, intensities = synthetic_scan()
last_at_pi = (np.pi + 0.5) / (len(ranges) - 1)  # the step that puts the last beam at π from -0.5 rad
for name, first, step in [("first_beam_angle_rad", 1e308, 0.005), ("angular_step_rad", -0.5, 1e308),
                          ("angular_step_rad", -0.5, 1.001 * last_at_pi), ("first_beam_angle_rad", -3.2, 0.005)]:
    vectors.emit("ALG-target-laser-features", {"ranges_m": ranges.tolist(), "intensities": intensities.tolist(),
                                               "first_beam_angle_rad": first, "angular_step_rad": step},
                 error=f"scan.{name}", note="a beam's angle first + i·step outside [-π, π]")

# ALG-target-image-corners: targets drawn with OpenCV's Python bindings at 8x, anti-aliased, averaged down.
import cv2  # noqa: E402


def drawn_target(a, b, c, width=96, height=80):
    k = 8
    big = np.full((height * k, width * k), 120, np.uint8)
    g = (np.array(a) + np.array(b) + np.array(c)) / 3.0
    for scale, grey in ((1.4, 230), (1.0, 15)):
        corners = [g + scale * (np.array(v) - g) for v in (a, b, c)]
        pts = np.array([[round((x * k + 0.5 * (k - 1)) * 16), round((y * k + 0.5 * (k - 1)) * 16)] for x, y in corners],
                       np.int32)
        cv2.fillPoly(big, [pts], grey, cv2.LINE_8, 4)
    return cv2.resize(big, (width, height), interpolation=cv2.INTER_AREA)


for a, b, c in [((48.3, 12.6), (22.2, 58.1), (73.7, 56.4)), ((50.0, 14.0), (20.5, 60.5), (70.0, 62.0)),
                ((44.6, 15.2), (25.1, 63.3), (75.4, 52.8))]:
    image = drawn_target(a, b, c)
    left, right = (b, c) if b[0] < c[0] else (c, b)
    vectors.emit("ALG-target-image-corners", {"image": image.tolist(), "principal_point_px": [47.5, 39.5]},
                 {"found": True, "a": list(a), "b": list(left), "c": list(right)},
                 {"abs": 0.5, "why": "subpixel corners of an anti-aliased drawing"})
vectors.emit("ALG-target-image-corners", {"image": np.full((80, 96), 128).tolist(), "principal_point_px": [47.5, 39.5]},
             {"found": False}, {"abs": 0, "why": "nothing to find"})
vectors.emit("ALG-target-image-corners", {"image": drawn_target((6, 6), (6, 70), (270, 38), 280, 80).tolist(),
                                          "principal_point_px": [139.5, 39.5]},
             {"found": False}, {"abs": 0, "why": "a degenerate view: the corner at (270, 38) is 2 atan(32/264) = 13.8 deg"})

# ALG-principal-components: numpy's eigh of the scatter matrix; the eigenvectors compared as projectors
# v·vᵀ, which do not depend on their sign.
PCA = {"abs": 1e-9, "rel": 1e-12, "why": "eigh and Eigen's solver agree to rounding on well-separated eigenvalues"}
for case in range(4):
    n = int(rng.integers(4, 30))
    axes = Rotation.from_rotvec(rng.uniform(-2, 2, 3)).as_matrix()
    spreads = np.array([rng.uniform(3, 6), rng.uniform(1, 2), rng.uniform(0.01, 0.3)])
    points = rng.uniform(-50, 50, 3) + (rng.normal(size=(n, 3)) * spreads) @ axes.T
    centroid3 = points.mean(axis=0)
    scatter = (points - centroid3).T @ (points - centroid3)
    values, vectors3 = np.linalg.eigh(scatter)
    order = np.argsort(values)[::-1]
    values, vectors3 = values[order], vectors3[:, order]
    vectors.emit("ALG-principal-components", {"points": points.ravel().tolist()},
         {"centroid": [float(x) for x in centroid3], "scatter": [[float(x) for x in row] for row in scatter],
          "eigenvalues": [float(x) for x in values],
          "axis_projectors": [[[float(x) for x in row] for row in np.outer(vectors3[:, i], vectors3[:, i])] for i in range(3)],
          "condition_ratio": float(values[2] / values[0])}, PCA)
collinear = [float(x) for k in range(5) for x in (k, 2.0 * k, -1.0 * k)]
vectors.emit("ALG-principal-components", {"points": collinear},
     {"eigenvalues": [60.0, 0.0, 0.0], "condition_ratio": 0.0},
     {"abs": 1e-12, "why": "five collinear points along (1, 2, -1): λ1 = Σ (k - 2)² · 6 = 60, the others vanish"},
     note="ERR-4.5: a single scan's points on a plane are collinear; the scatter matrix is singular")
vectors.emit("ALG-principal-components", {"points": []}, error="points")

# ALG-calibration-uncertainty: Σ = s²(JᵀJ)⁻¹ at scipy's solution, J by numpy central differences.
def uncertainty(views, T):
    x0 = np.concatenate([Rotation.from_matrix(T[:3, :3]).as_rotvec(), T[:3, 3]])
    r = residuals(T, views)
    J = np.empty((len(r), 6))
    for k in range(6):
        step = np.zeros(6)
        step[k] = 1e-6
        J[:, k] = (residuals(transform(x0[:3] + step[:3], x0[3:] + step[3:]), views)
                   - residuals(transform(x0[:3] - step[:3], x0[3:] - step[3:]), views)) / 2e-6
    sigma = np.sqrt(np.diag(r @ r / (len(r) - 6) * np.linalg.inv(J.T @ J)))
    return sigma[:3].tolist(), sigma[3:].tolist()


for count, noise_px in ((10, 0.5), (15, 1.0), (20, 0.3)):
    views = noisy_views(count, noise_px)
    T, _ = solve(views, np.zeros(6))
    omega, t = uncertainty(views, T)
    vectors.emit("ALG-calibration-uncertainty", {"K": K.tolist(), "T_c_from_l": T.tolist(), "views": views},
                 {"sigma_rotation_vector_rad": omega, "sigma_translation_m": t},
                 {"abs": 1e-12, "rel": 1e-6, "why": "two central-difference Jacobians (step 1e-6) of the same residuals"},
                 note=f"{noise_px} px corner noise, {count} views")
vectors.emit("ALG-calibration-uncertainty", {"K": K.tolist(), "T_c_from_l": truth.tolist(),
                                             "views": [view(truth) for _ in range(5)]}, error="views")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/calibration_3_1.py: numpy distances and projections, "
              "numpy's eigh for the principal components, "
              "numpy's SVD for the regression line, scipy.optimize.least_squares (method lm) for the solver and numpy central "
              "differences for its standard deviations, "
              "the spec's laser and leg-pairing rules transcribed in numpy, scipy's Euler angles for the error "
              "measures, and targets drawn with known corners by OpenCV's Python "
              "bindings",
    "generator": "tools/vectors/calibration_3_1.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": scipy.__version__, "opencv": cv2.__version__},
    "spec": "spec/3.1-calibration.md"})
