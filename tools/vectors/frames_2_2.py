#!/usr/bin/python3
"""Conformance vectors for spec/2.2-frames.md (EQ-2.1 ... EQ-2.13, EQ-2.20 and the ALG entries).

The expected outputs are computed here, independently of fovx: rotations by scipy's Rotation class
(intrinsic 'ZYX' Euler angles, rotation vectors), inverses by numpy's general matrix inverse, the
geodetic frame from the closed-form WGS84 ECEF formulas with an iterated inverse, and the Euler-rate
conversion by central differences of scipy's Euler decomposition. The printed forms of the
dissertation are written out entry by entry from the printed matrices.

Run from the repository root:  /usr/bin/python3 tools/vectors/frames_2_2.py > fixtures/vectors/2.2-frames.jsonl
Needs Debian's python3-numpy and python3-scipy. Deterministic: fixed seed, shortest round-trip floats.
"""
import math

import numpy as np
from scipy.spatial.transform import Rotation

from vectorfile import VectorFile

SEED = 20261212
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit

EXACT = {"abs": 1e-15, "why": "a few products of sines and cosines; both sides round to within a few ulp of 1"}
CHAIN = {"abs": 1e-12, "rel": 1e-14, "why": "products of up to three rigid transforms with entries up to 100 m"}
TIME = {"abs": 1e-12, "rel": 1e-14, "why": "a quadratic polynomial in dt evaluated in double precision"}
GEO = {"abs": 1e-6, "why": "ECEF coordinates near 6.4e6 m carry ~1e-9 m rounding; GeographicLib is exact to nanometres"}
GEO_DEG = {"abs": 1e-10, "why": "1e-10 deg is 1e-5 m on the ground; the iterated inverse converges to 1e-15 rad"}
DIFF = {"abs": 1e-7, "why": "the oracle differentiates numerically (central difference, h = 1e-5 s)"}


def m(a):
    return [[float(x) for x in row] for row in np.asarray(a)]


def v(a):
    return [float(x) for x in np.asarray(a)]


def rotation(euler):
    phi, theta, psi = euler
    return Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix()


def random_euler():
    return (rng.uniform(-math.pi, math.pi), rng.uniform(-math.pi / 2, math.pi / 2), rng.uniform(-math.pi, math.pi))


def random_rotation():
    return Rotation.random(random_state=rng.integers(1 << 31)).as_matrix()


def homogeneous(R, t):
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


def random_transform():
    return homogeneous(random_rotation(), rng.uniform(-100, 100, 3))


def apply(T, p):
    return (T @ np.append(p, 1.0))[:3]


def printed_rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])


def printed_ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def printed_rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def angles(euler):
    return {"phi_rad": euler[0], "theta_rad": euler[1], "psi_rad": euler[2]}


# EQ-2.1 / EQ-2.2: a point between sensor frame s and body frame b.
for _ in range(4):
    R, t, p = random_rotation(), rng.uniform(-10, 10, 3), rng.uniform(-50, 50, 3)
    emit("EQ-2.1", {"R_b_from_s": m(R), "t_b_s": v(t), "p_b": v(p)},
         {"p_s": v(R.T @ (p - t)), "p_s_printed": v(R @ p + t)}, CHAIN)
    emit("EQ-2.2", {"R_b_from_s": m(R), "t_b_s": v(t), "p_s": v(p)}, {"p_b": v(R @ p + t)}, CHAIN)
emit("EQ-2.1", {"R_b_from_s": m(2 * np.eye(3)), "t_b_s": [0, 0, 0], "p_b": [1, 2, 3]}, error="R_b_from_s",
     note="a scaled matrix is not a rotation")
emit("EQ-2.2", {"R_b_from_s": m(np.eye(3)), "t_b_s": [0, 0, 0], "p_s": [1, "Infinity", 3]}, error="p_s")

# EQ-2.3: elementary rotations, ours (active, scipy) and as printed (passive).
for euler in [(math.pi / 2, math.pi / 2, math.pi / 2), (0.3, -1.1, 2.9), random_euler(), random_euler()]:
    phi, theta, psi = euler
    emit("EQ-2.3", angles(euler),
         {"R_x": m(Rotation.from_euler("x", phi).as_matrix()), "R_y": m(Rotation.from_euler("y", theta).as_matrix()),
          "R_z": m(Rotation.from_euler("z", psi).as_matrix()), "R_x_printed": m(printed_rx(phi)),
          "R_y_printed": m(printed_ry(theta)), "R_z_printed": m(printed_rz(psi))}, EXACT)
emit("EQ-2.3", {"phi_rad": "NaN", "theta_rad": 0, "psi_rad": 0}, error="phi_rad",
     note="R_x(Φ) names its argument by the spec's symbol")
emit("EQ-2.3", {"phi_rad": 0, "theta_rad": 0, "psi_rad": "-Infinity"}, error="psi_rad",
     note="R_z(Ψ) names its argument by the spec's symbol")

# EQ-2.4: the z-y'-x'' composition, and the printed product for comparison.
for euler in [(0.0, 0.0, math.pi / 2), (math.pi / 6, math.pi / 4, math.pi / 3), random_euler(), random_euler(),
              random_euler()]:
    emit("EQ-2.4", angles(euler),
         {"R_b_from_s": m(rotation(euler)),
          "R_printed": m(printed_rz(euler[2]) @ printed_ry(euler[1]) @ printed_rx(euler[0]))}, EXACT)
emit("EQ-2.4", {"phi_rad": 0, "theta_rad": "-Infinity", "psi_rad": 0}, error="theta_rad")

# ALG-euler-from-rotation: scipy's intrinsic ZYX decomposition; gimbal lock written out by hand.
for _ in range(4):
    euler = (rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1))
    psi, theta, phi = Rotation.from_matrix(rotation(euler)).as_euler("ZYX")
    emit("ALG-euler-from-rotation", {"R_b_from_s": m(rotation(euler))},
         {"phi_rad": phi, "theta_rad": theta, "psi_rad": psi, "gimbal_lock": False},
         {"abs": 1e-12, "why": "atan2 of products of rounded entries"})
emit("ALG-euler-from-rotation", {"R_b_from_s": [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]},
     {"phi_rad": 0.0, "theta_rad": math.pi / 2, "psi_rad": 0.0, "gimbal_lock": True}, EXACT,
     note="pitch 90 deg nose up, by hand: body x -> -z, body z -> +x")
c30, s30 = math.sqrt(3) / 2, 0.5
emit("ALG-euler-from-rotation", {"R_b_from_s": [[0, -s30, -c30], [0, c30, -s30], [1, 0, 0]]},
     {"phi_rad": 0.0, "theta_rad": -math.pi / 2, "psi_rad": math.pi / 6, "gimbal_lock": True}, EXACT,
     note="R_z(30 deg) R_y(-90 deg) by hand; in gimbal lock phi is reported as 0")
emit("ALG-euler-from-rotation", {"R_b_from_s": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}, error="R_b_from_s",
     note="a reflection")

# EQ-2.5 ... EQ-2.12: homogeneous transforms and the chains o <- b <- c <- l.
for _ in range(3):
    R, t = random_rotation(), rng.uniform(-100, 100, 3)
    emit("EQ-2.5", {"R_b_from_s": m(R), "t_b_s": v(t)}, {"T_b_from_s": m(homogeneous(R, t))}, EXACT)
emit("EQ-2.5", {"R_b_from_s": [[1, 0.01, 0], [0, 1, 0], [0, 0, 1]], "t_b_s": [0, 0, 0]}, error="R_b_from_s")
for _ in range(3):
    T = random_transform()
    emit("EQ-2.6", {"T_a_from_b": m(T)}, {"T_b_from_a": m(np.linalg.inv(T))}, CHAIN)
    p = rng.uniform(-50, 50, 3)
    emit("EQ-2.7", {"T_a_from_b": m(T), "p_b": v(p)}, {"p_a": v(apply(T, p))}, CHAIN)
bad = np.eye(4)
bad[3, 0] = 0.5
emit("EQ-2.6", {"T_a_from_b": m(bad)}, error="T_a_from_b", note="last row is not (0 0 0 1)")
emit("EQ-2.7", {"T_a_from_b": m(np.eye(4)), "p_b": ["NaN", 0, 0]}, error="p_b")
for _ in range(3):
    T_o_b, T_b_c, T_c_l = random_transform(), random_transform(), random_transform()
    p = rng.uniform(-30, 30, 3)
    T_o_c = T_o_b @ T_b_c
    T_b_l = T_b_c @ T_c_l
    emit("EQ-2.8", {"T_o_from_b": m(T_o_b), "T_b_from_c": m(T_b_c)}, {"T_o_from_c": m(T_o_c)}, CHAIN)
    emit("EQ-2.9", {"T_o_from_b": m(T_o_b), "T_b_from_c": m(T_b_c)}, {"T_c_from_o": m(np.linalg.inv(T_o_c))}, CHAIN)
    emit("EQ-2.10", {"T_o_from_c": m(T_o_c), "p_c": v(p)}, {"p_o": v(apply(T_o_c, p))}, CHAIN)
    emit("EQ-2.11", {"T_b_from_c": m(T_b_c), "T_c_from_l": m(T_c_l)},
         {"T_b_from_l": m(T_b_l), "T_printed": m(np.linalg.inv(T_c_l) @ np.linalg.inv(T_b_c))}, CHAIN)
    emit("EQ-2.12", {"T_o_from_b": m(T_o_b), "T_b_from_l": m(T_b_l), "p_l": v(p)},
         {"p_o": v(apply(T_o_b @ T_b_l, p)), "T_o_from_l": m(T_o_b @ T_b_l)}, CHAIN)
emit("EQ-2.8", {"T_o_from_b": m(np.eye(4)), "T_b_from_c": m(2 * np.eye(4))}, error="T_b_from_c")
emit("EQ-2.12", {"T_o_from_b": m(np.eye(4)), "T_b_from_l": m(np.eye(4)), "p_l": [0, "Infinity", 0]}, error="p_l")


# EQ-2.13: pose extrapolation from a navigation solution.
def navigation(t_nav, p, vel, acc, euler, rates):
    return {"t_nav_s": t_nav, "t_o_b_m": v(p), "v_o_b_m_s": v(vel), "a_o_b_m_s2": v(acc),
            "phi_rad": euler[0], "theta_rad": euler[1], "psi_rad": euler[2],
            "phi_rate_rad_s": rates[0], "theta_rate_rad_s": rates[1], "psi_rate_rad_s": rates[2]}


for _ in range(4):
    t_nav, dt = rng.uniform(0, 1000), rng.uniform(0, 0.1)
    p, vel, acc = rng.uniform(-500, 500, 3), rng.uniform(-20, 20, 3), rng.uniform(-3, 3, 3)
    euler, rates = random_euler(), rng.uniform(-1, 1, 3)
    nav = navigation(t_nav, p, vel, acc, euler, rates)
    emit("EQ-2.13", dict(nav, t_s=t_nav + dt),
         {"t_o_b_m": v(p + dt * vel + 0.5 * dt * dt * acc), "phi_rad": euler[0] + dt * rates[0],
          "theta_rad": euler[1] + dt * rates[1], "psi_rad": euler[2] + dt * rates[2]}, TIME)
nav = navigation(10.0, np.zeros(3), np.zeros(3), np.zeros(3), (0, 0, 0), (0, 0, 0))
emit("EQ-2.13", dict(nav, t_s=9.99), error="t_s", note="the measurement lies before the navigation solution")
emit("EQ-2.13", dict(nav, phi_rate_rad_s="NaN", t_s=10.5), error="phi_rate_rad_s")


# ALG-attitude-body-rates: exact rotation-vector extrapolation; Euler rates by numerical differentiation.
def euler_of(R):
    psi, theta, phi = Rotation.from_matrix(R).as_euler("ZYX")
    return np.array([phi, theta, psi])


for _ in range(4):
    euler = (rng.uniform(-2.5, 2.5), rng.uniform(-1.2, 1.2), rng.uniform(-2.5, 2.5))
    omega, dt = rng.uniform(-1, 1, 3), rng.uniform(0, 0.5)
    R0 = Rotation.from_matrix(rotation(euler))
    h = 1e-5
    rates = (euler_of((R0 * Rotation.from_rotvec(omega * h)).as_matrix()) -
             euler_of((R0 * Rotation.from_rotvec(-omega * h)).as_matrix())) / (2 * h)
    emit("ALG-attitude-body-rates", dict(angles(euler), omega_b_rad_s=v(omega), dt_s=dt),
         {"phi_rate_rad_s": rates[0], "theta_rate_rad_s": rates[1], "psi_rate_rad_s": rates[2]}, DIFF)
    emit("ALG-attitude-body-rates", dict(angles(euler), omega_b_rad_s=v(omega), dt_s=dt),
         {"R_o_from_b": m((R0 * Rotation.from_rotvec(omega * dt)).as_matrix())},
         {"abs": 1e-14, "why": "a product of two rotations computed in different but exact ways"})
emit("ALG-attitude-body-rates", dict(angles((0, math.pi / 2, 0)), omega_b_rad_s=[0, 0, 1], dt_s=0.1),
     error="theta_rad", note="Euler-angle rates do not exist in gimbal lock")
emit("ALG-attitude-body-rates", dict(angles((0, 0, 0)), omega_b_rad_s=[0, 0, 1], dt_s=-0.1), error="dt_s")


# EQ-2.20: motion compensation of a scan against an independent numpy re-implementation.
def extrapolated_T_o_from_b(nav, t):
    dt = t - nav["t_nav_s"]
    p = np.array(nav["t_o_b_m"]) + dt * np.array(nav["v_o_b_m_s"]) + 0.5 * dt * dt * np.array(nav["a_o_b_m_s2"])
    euler = (nav["phi_rad"] + dt * nav["phi_rate_rad_s"], nav["theta_rad"] + dt * nav["theta_rate_rad_s"],
             nav["psi_rad"] + dt * nav["psi_rate_rad_s"])
    return homogeneous(rotation(euler), p)


for case in range(3):
    navs = [navigation(0.01 * k, rng.uniform(-5, 5, 3), rng.uniform(-10, 10, 3), rng.uniform(-2, 2, 3),
                       (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-3, 3)), rng.uniform(-1, 1, 3))
            for k in range(3)]
    T_b_l = homogeneous(random_rotation(), rng.uniform(-0.5, 0.5, 3))
    points, expected = [], []
    for i in range(6):
        t = 0.004 * i + 0.001 * case
        p_l = rng.uniform(-30, 30, 3)
        latest = [n for n in navs if n["t_nav_s"] <= t][-1]
        points.append({"t_s": t, "p_l_m": v(p_l)})
        expected.append(v(apply(extrapolated_T_o_from_b(latest, t) @ T_b_l, p_l)))
    emit("EQ-2.20", {"navigation": navs, "T_b_from_l": m(T_b_l), "points": points}, {"points_o_m": expected}, CHAIN)
late = navigation(10.0, np.zeros(3), np.zeros(3), np.zeros(3), (0, 0, 0), (0, 0, 0))
emit("EQ-2.20", {"navigation": [late, late], "T_b_from_l": m(np.eye(4)), "points": []}, error="navigation[1].t_nav_s",
     note="navigation validity times must increase strictly")
emit("EQ-2.20", {"navigation": [late], "T_b_from_l": m(np.eye(4)), "points": [{"t_s": 9.0, "p_l_m": [1, 0, 0]}]},
     error="points[0].t_s", note="a point before the first navigation solution")

# ALG-ned-from-geodetic, ALG-geodetic-from-ned, ALG-ned-flat-earth: WGS84 written out.
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def ecef(lat_deg, lon_deg, h):
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return np.array([(n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
                     (n * (1 - E2) + h) * math.sin(lat)])


def ned_rotation(lat_deg, lon_deg):
    sl, cl = math.sin(math.radians(lat_deg)), math.cos(math.radians(lat_deg))
    so, co = math.sin(math.radians(lon_deg)), math.cos(math.radians(lon_deg))
    return np.array([[-sl * co, -sl * so, cl], [-so, co, 0], [-cl * co, -cl * so, -sl]])


def geodetic_of(x):
    lon = math.atan2(x[1], x[0])
    r = math.hypot(x[0], x[1])
    lat = math.atan2(x[2], r * (1 - E2))
    for _ in range(50):
        n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
        h = r / math.cos(lat) - n
        lat = math.atan2(x[2], r * (1 - E2 * n / (n + h)))
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return math.degrees(lat), math.degrees(lon), r / math.cos(lat) - n


def origin_point(o, p):
    return {"lat0_deg": o[0], "lon0_deg": o[1], "h0_m": o[2], "lat_deg": p[0], "lon_deg": p[1], "h_m": p[2]}


cases = [((0.0, 0.0, 0.0), (0.0, 90.0, 0.0)), ((52.3192, 10.5564, 80.0), (52.3292, 10.5764, 130.0))]
for _ in range(3):
    o = (rng.uniform(-80, 80), rng.uniform(-179, 179), rng.uniform(-50, 2000))
    cases.append((o, (o[0] + rng.uniform(-0.5, 0.5), o[1] + rng.uniform(-0.5, 0.5), rng.uniform(-50, 3000))))
for o, p in cases:
    ned = ned_rotation(o[0], o[1]) @ (ecef(*p) - ecef(*o))
    emit("ALG-ned-from-geodetic", origin_point(o, p), {"ned_m": v(ned)}, GEO)
    back = geodetic_of(ecef(*o) + ned_rotation(o[0], o[1]).T @ ned)
    emit("ALG-geodetic-from-ned", {"lat0_deg": o[0], "lon0_deg": o[1], "h0_m": o[2], "ned_m": v(ned)},
         {"lat_deg": back[0], "lon_deg": back[1]}, GEO_DEG)
    emit("ALG-geodetic-from-ned", {"lat0_deg": o[0], "lon0_deg": o[1], "h0_m": o[2], "ned_m": v(ned)},
         {"h_m": back[2]}, GEO)
    lat0 = math.radians(o[0])
    w = math.sqrt(1 - E2 * math.sin(lat0) ** 2)
    flat = [math.radians(p[0] - o[0]) * (A * (1 - E2) / w ** 3 + o[2]),
            math.radians(p[1] - o[1]) * math.cos(lat0) * (A / w + o[2]), -(p[2] - o[2])]
    emit("ALG-ned-flat-earth", origin_point(o, p), {"ned_m": flat},
         {"abs": 1e-8, "rel": 1e-14, "why": "a product of a small angle and an earth radius"})
emit("ALG-ned-from-geodetic", origin_point((0, 0, 0), (90.5, 0, 0)), error="lat_deg")
emit("ALG-geodetic-from-ned", {"lat0_deg": -91, "lon0_deg": 0, "h0_m": 0, "ned_m": [0, 0, 0]}, error="lat0_deg")
emit("ALG-ned-flat-earth", origin_point((0, 181, 0), (0, 0, 0)), error="lon0_deg")


# ALG-sensor-pose-at-time: the pose of a mounted sensor at a time, from the solution valid (or published)
# last before it; the chosen solution is found by a plain scan here, extrapolated as for EQ-2.20.
for case in range(4):
    navs = []
    for k in range(5):
        nav = navigation(0.1 * k, rng.uniform(-50, 50, 3), rng.uniform(-10, 10, 3), rng.uniform(-2, 2, 3),
                         (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-3, 3)), rng.uniform(-1, 1, 3))
        nav["t_publish_s"] = 0.1 * k + rng.uniform(0.0, 0.25)
        navs.append(nav)
    T_b_s = homogeneous(random_rotation(), rng.uniform(-0.5, 0.5, 3))
    t = rng.uniform(0.26, 0.5)
    for choice in ("valid_at", "published_by"):
        usable = [n for n in navs if n["t_nav_s"] <= t and (choice == "valid_at" or n["t_publish_s"] <= t)]
        emit("ALG-sensor-pose-at-time", {"navigation": navs, "T_b_from_s": m(T_b_s), "t_s": t, "choice": choice},
             {"T_o_from_s": m(extrapolated_T_o_from_b(usable[-1], t) @ T_b_s)}, CHAIN)
late = dict(navigation(10.0, np.zeros(3), np.zeros(3), np.zeros(3), (0, 0, 0), (0, 0, 0)), t_publish_s=10.2)
emit("ALG-sensor-pose-at-time", {"navigation": [late], "T_b_from_s": m(np.eye(4)), "t_s": 10.1, "choice": "published_by"},
     error="t_s", note="valid at 10.0 s but published only at 10.2 s: nothing is known online at 10.1 s")
emit("ALG-sensor-pose-at-time", {"navigation": [dict(late, t_publish_s=9.0)], "T_b_from_s": m(np.eye(4)), "t_s": 11.0,
                                 "choice": "valid_at"},
     error="navigation[0].t_publish_s", note="a solution cannot be published before it is valid")
emit("ALG-sensor-pose-at-time", {"navigation": [late], "T_b_from_s": m(np.eye(4)), "t_s": 10.3, "choice": "nearest"},
     error="choice", note="an enum value the spec does not name is rejected by the input's name")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/frames_2_2.py: scipy Rotation (intrinsic ZYX), "
              "numpy general inverses, closed-form WGS84 ECEF with an iterated inverse, numerical differentiation "
              "for Euler rates; printed forms written out from the dissertation's matrices; the sensor pose at a "
              "time with the solution chosen by a plain scan",
    "generator": "tools/vectors/frames_2_2.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": __import__("scipy").__version__},
    "spec": "spec/2.2-frames.md"})
