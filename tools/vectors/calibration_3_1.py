#!/usr/bin/python3
"""Conformance vectors for spec/3.1-calibration.md: EQ-3.1, EQ-3.2, EQ-3.3, ALG-regression-line and
ALG-calibration-solver.

Computed independently of fovx: numpy for the distances (2D cross products), the projection and the
cost; numpy's SVD for the regression line; scipy.optimize.least_squares (MINPACK's LM through scipy)
on the same signed residuals for the solver, with target views generated here in numpy.

Run from the repository root:  /usr/bin/python3 tools/vectors/calibration_3_1.py > fixtures/vectors/3.1-calibration.jsonl
Needs Debian's python3-numpy and python3-scipy. Deterministic: fixed seed.
"""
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

# EQ-3.3
for m0, n, u in [((0, 0, 0), (2, 0, 0), (3, 4, 5)), ((1, 1, 0), (1, 1, 0), (3, 1, 7)),
                 (tuple(rng.uniform(-5, 5, 3)), tuple(rng.uniform(-1, 1, 3)), tuple(rng.uniform(-5, 5, 3)))]:
    m0, n, u = np.array(m0, float), np.array(n, float), np.array(u, float)
    E = m0 + n * (n @ (u - m0)) / (n @ n)
    vectors.emit("EQ-3.3", {"m0": m0.tolist(), "n": n.tolist(), "u": u.tolist()}, {"E": E.tolist()}, CLOSE)
vectors.emit("EQ-3.3", {"m0": [0, 0, 0], "n": [0, 0, 0], "u": [1, 1, 1]}, error="n")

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


for count, noise_px in ((8, 0.0), (12, 0.0), (15, 0.5)):
    views = [view(truth) for _ in range(count)]
    for v in views:
        for corner in "abc":
            v[corner] = (np.array(v[corner]) + rng.normal(0, noise_px, 2)).tolist()
    T, cost = solve(views, np.zeros(6))
    vectors.emit("ALG-calibration-solver", {"K": K.tolist(), "initial": np.eye(4).tolist(), "views": views},
                 {"T_c_from_l": T.tolist(), "cost": cost},
                 {"abs": 1e-6, "why": "two LM implementations converging to the same minimum"},
                 note="noise-free: the answer is the truth" if noise_px == 0 else "0.5 px corner noise")
vectors.emit("ALG-calibration-solver", {"K": K.tolist(), "initial": np.eye(4).tolist(),
                                        "views": [view(truth) for _ in range(5)]}, error="views")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/calibration_3_1.py: numpy distances and projections, "
              "numpy's SVD for the regression line, scipy.optimize.least_squares (method lm) for the solver",
    "generator": "tools/vectors/calibration_3_1.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": scipy.__version__}, "spec": "spec/3.1-calibration.md"})
