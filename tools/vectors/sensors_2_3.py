#!/usr/bin/python3
"""Conformance vectors for spec/2.3-sensors.md (EQ-2.14 ... EQ-2.38 without EQ-2.20, and the ALG entries).

The expected outputs are computed here, independently of fovx: closed forms in numpy where the
equation is its own definition, root finding (scipy.optimize.brentq) for the far-field range and the
admissible significance, scipy.stats distributions for the forward beam model, scipy's Rotation for
the line scanner's beams, and OpenCV's Python bindings (cv2.projectPoints, cv2.undistortPointsIter)
for projection and distortion.

Run from the repository root:  /usr/bin/python3 tools/vectors/sensors_2_3.py > fixtures/vectors/2.3-sensors.jsonl
Needs Debian's python3-numpy, python3-scipy and python3-opencv. Deterministic: fixed seed.
"""
import fractions
import math

import cv2
import numpy as np
import scipy
from scipy import optimize, stats
from scipy.spatial.transform import Rotation

from vectorfile import VectorFile

SEED = 20261213
rng = np.random.default_rng(SEED)
vectors = VectorFile()
emit = vectors.emit

CLOSED = {"abs": 1e-15, "rel": 1e-13, "why": "a closed form of a few operations evaluated in double precision"}
ROOT = {"rel": 1e-9, "why": "the oracle solves for the value with brentq to xtol 1e-14 relative"}
SCIPY = {"abs": 1e-12, "rel": 1e-10, "why": "scipy.stats evaluates erf and exp to near machine precision"}
CV = {"abs": 1e-7, "why": "OpenCV computes in double precision; its iterative undistortion stops at 1e-14 px"}


def v(a):
    return [float(x) for x in np.asarray(a).ravel()]


def m(a):
    return [[float(x) for x in row] for row in np.asarray(a)]


# EQ-2.14 / EQ-2.15 / ALG-far-field-range / EQ-2.21: the laser beam.
def gaussian_radius(w0, lam, z):
    return w0 * math.sqrt(1 + (lam * z / (math.pi * w0 ** 2)) ** 2)


for w0, lam, z in [(1e-3, 905e-9, 0.0), (1e-3, 905e-9, math.pi * 1e-6 / 905e-9), (2.5e-3, 950e-9, 30.0),
                   (4e-4, 1550e-9, 12.5)]:
    emit("EQ-2.14", {"waist_radius_m": w0, "wavelength_m": lam, "range_m": z},
         {"beam_radius_m": gaussian_radius(w0, lam, z)}, CLOSED)
emit("EQ-2.14", {"waist_radius_m": 1e-3, "wavelength_m": 905e-9, "range_m": -1.0}, error="range_m")
emit("EQ-2.14", {"waist_radius_m": 0.0, "wavelength_m": 905e-9, "range_m": 1.0}, error="waist_radius_m")
for gamma, z in [(2 * math.atan(0.01), 30.0), (0.5 * math.pi, 2.0), (1e-3, 15.0)]:
    emit("EQ-2.15", {"divergence_full_angle_rad": gamma, "range_m": z},
         {"beam_diameter_m": 2 * z * math.tan(gamma / 2)}, CLOSED)
emit("EQ-2.15", {"divergence_full_angle_rad": math.pi, "range_m": 1.0}, error="divergence_full_angle_rad")
for w0, lam, eps in [(1e-3, 905e-9, 0.01), (2.5e-3, 950e-9, 0.001), (4e-4, 1550e-9, 0.1)]:
    gamma = 2 * math.atan(lam / (math.pi * w0))
    rel = lambda z: 1 - 2 * z * math.tan(gamma / 2) / (2 * gaussian_radius(w0, lam, z)) - eps
    z_far = optimize.brentq(rel, 1e-9, 1e9, xtol=1e-14, rtol=1e-14)
    emit("ALG-far-field-range", {"waist_radius_m": w0, "wavelength_m": lam, "relative_tolerance": eps},
         {"divergence_full_angle_rad": gamma, "far_field_range_m": z_far}, ROOT)
emit("ALG-far-field-range", {"waist_radius_m": 1e-3, "wavelength_m": 905e-9, "relative_tolerance": 1.0},
     error="relative_tolerance")
for d in [0.0, 2.0, 0.0123]:
    emit("EQ-2.21", {"beam_diameter_m": d}, {"spot_area_m2": math.pi * (d / 2) ** 2}, CLOSED)
emit("EQ-2.21", {"beam_diameter_m": -0.1}, error="beam_diameter_m")

# EQ-2.16 / EQ-2.17: time of flight, by hand.
C = 299792458.0
for t_t, t_d in [(0.0, 2e-7), (1.5, 1.5), (10.0, 10.0 + 1e-8)]:
    emit("EQ-2.16", {"t_transmit_s": t_t, "t_detect_s": t_d}, {"time_of_flight_s": t_d - t_t},
         {"abs": 1e-20, "why": "one subtraction of exactly representable times"})
emit("EQ-2.16", {"t_transmit_s": 1.0, "t_detect_s": 0.5}, error="t_detect_s")
for dt in [2e-7, 0.0, 1.2345e-8]:
    emit("EQ-2.17", {"time_of_flight_s": dt}, {"range_m": dt * C / 2}, CLOSED)
emit("EQ-2.17", {"time_of_flight_s": "NaN"}, error="time_of_flight_s")

# EQ-2.18: intensity with an explicit scale.
for k, rho, theta, z in [(100.0, 0.8, math.pi / 3, 2.0), (1.0, 20.0, 0.0, 1.0), (5e3, 0.1, 1.2, 29.5)]:
    emit("EQ-2.18", {"scale": k, "remission": rho, "incidence_rad": theta, "range_m": z},
         {"intensity": k * rho * math.cos(theta) / z ** 2}, CLOSED)
emit("EQ-2.18", {"scale": 1.0, "remission": -0.1, "incidence_rad": 0.0, "range_m": 1.0}, error="remission")
emit("EQ-2.18", {"scale": 1.0, "remission": 0.5, "incidence_rad": 1.6, "range_m": 1.0}, error="incidence_rad")
emit("EQ-2.18", {"scale": 1.0, "remission": 0.5, "incidence_rad": 0.0, "range_m": 0.0}, error="range_m")

# EQ-2.19 and the line scanner's beams (a rotation about y turns the viewing axis z towards +x).
for r, polar, azimuth in [(2.0, 0.0, 1.234), (2.0, math.pi / 2, math.pi / 2), (7.5, 0.3, -2.0)]:
    emit("EQ-2.19", {"range_m": r, "polar_rad": polar, "azimuth_rad": azimuth},
         {"p_m": [r * math.sin(polar) * math.cos(azimuth), r * math.sin(polar) * math.sin(azimuth), r * math.cos(polar)]},
         CLOSED)
emit("EQ-2.19", {"range_m": 1.0, "polar_rad": -0.1, "azimuth_rad": 0.0}, error="polar_rad")
for r, phi in [(5.0, 0.0), (5.0, math.pi / 2), (12.0, -3 * math.pi / 4), (29.9, math.radians(134.75))]:
    emit("ALG-line-scanner-point", {"range_m": r, "beam_angle_rad": phi},
         {"p_l_m": v(Rotation.from_euler("y", phi).apply([0.0, 0.0, r]))}, {"abs": 1e-14, "why": "a rotation by scipy"})
emit("ALG-line-scanner-point", {"range_m": -1.0, "beam_angle_rad": 0.0}, error="range_m")

# ALG-beam-model: scipy.stats for each component.
def beam_inputs(model, z_exp, z):
    return dict(model, z_exp_m=z_exp, z_m=z)


models = [
    {"z_max_m": 30.0, "sigma_hit_m": 0.03, "lambda_short_per_m": 0.5, "w_hit": 0.85, "w_short": 0.05, "w_max": 0.05,
     "w_rand": 0.05},
    {"z_max_m": 10.0, "sigma_hit_m": 0.8, "lambda_short_per_m": 0.2, "w_hit": 0.6, "w_short": 0.2, "w_max": 0.1,
     "w_rand": 0.1},
]
for model, z_exp, z in [(models[0], 12.0, 12.01), (models[0], 12.0, 3.0), (models[1], 9.5, 9.9), (models[1], 9.5, 10.0),
                        (models[1], 2.0, 0.0)]:
    zmax, s = model["z_max_m"], model["sigma_hit_m"]
    hit = stats.truncnorm((0 - z_exp) / s, (zmax - z_exp) / s, loc=z_exp, scale=s)
    short = stats.truncexpon(b=model["lambda_short_per_m"] * z_exp, scale=1 / model["lambda_short_per_m"])
    density = (model["w_hit"] * hit.pdf(z) + model["w_short"] * (short.pdf(z) if z <= z_exp else 0.0) +
               model["w_rand"] / zmax)
    cdf = 1.0 if z == zmax else (model["w_hit"] * hit.cdf(z) + model["w_short"] * short.cdf(min(z, z_exp)) +
                                 model["w_rand"] * z / zmax)
    emit("ALG-beam-model", beam_inputs(model, z_exp, z),
         {"density_per_m": float(density), "cdf": float(cdf), "max_range_probability": model["w_max"]}, SCIPY)
# Where scipy.stats answers NaN, the limits written out: σ_hit = 1e308 over z_max = 30 makes the truncated
# Gaussian uniform to within (z_max/σ_hit)², and the truncated exponential on [0, z_exp] holds all of its
# mass below z_exp however small λ·z_exp is.
flat = dict(models[0], sigma_hit_m=1e308, lambda_short_per_m=0.1, w_hit=0.7, w_short=0.1, w_max=0.1, w_rand=0.1)
short_mass = -math.expm1(-0.1 * 12.0)
emit("ALG-beam-model", beam_inputs(flat, 12.0, 10.0),
     {"density_per_m": 0.7 / 30 + 0.1 * 0.1 * math.exp(-1.0) / short_mass + 0.1 / 30,
      "cdf": 0.7 * 10 / 30 + 0.1 * -math.expm1(-1.0) / short_mass + 0.1 * 10 / 30, "max_range_probability": 0.1},
     {"abs": 0, "rel": 1e-12, "why": "the uniform and exponential limits, a few exactly rounded operations each"})
sharp = dict(flat, sigma_hit_m=0.2)
hit = stats.truncnorm(0.0, 30.0 / 0.2, loc=5e-324, scale=0.2)
emit("ALG-beam-model", beam_inputs(sharp, 5e-324, 3.0), {"cdf": 0.7 * float(hit.cdf(3.0)) + 0.1 + 0.1 * 3.0 / 30},
     {"abs": 0, "rel": 1e-12, "why": "scipy.stats for the Gaussian; the short part is 1 above z_exp"})
emit("ALG-beam-model", beam_inputs(dict(models[0], w_rand=0.5), 12.0, 1.0), error="w_hit",
     note="the weights must sum to 1")
emit("ALG-beam-model", beam_inputs(dict(models[0], sigma_hit_m=0.0), 12.0, 1.0), error="sigma_hit_m")
emit("ALG-beam-model", beam_inputs(models[0], 31.0, 1.0), error="z_exp_m")


# EQ-2.22 ... EQ-2.27: inverse sensor models, and the admissible η by root finding.
def realistic(model, z, z_p):
    if z_p > model["z_max_m"]:
        return {"defined": True, "p": model["p_free"]} if z < model["z_max_m"] else {"defined": False}
    base = model["p_free"] if z < z_p else model["p_unknown"]
    obj = (model["eta"] / (model["sigma_m"] * math.sqrt(2 * math.pi)) + model["p_unknown"] - base) * \
        math.exp(-(z - z_p) ** 2 / (2 * model["sigma_m"] ** 2))
    return {"defined": True, "p": min(1.0, base + obj), "p_base": base, "p_obj": obj}


def peak_eta(peak, sigma, p_unknown):
    return optimize.brentq(lambda eta: p_unknown + eta / (sigma * math.sqrt(2 * math.pi)) - peak, 0.0, 10.0,
                           xtol=1e-16, rtol=1e-15)


for z, z_p, z_max in [(0.0, 10.0, 30.0), (10.0, 10.0, 30.0), (30.0, 10.0, 30.0), (9.999, 10.0, 30.0)]:
    emit("EQ-2.22", {"z_m": z, "z_p_m": z_p, "z_max_m": z_max},
         {"p": 0.0 if z < z_p else (1.0 if z == z_p else 0.5)}, {"abs": 0, "why": "a step function"})
emit("EQ-2.22", {"z_m": 31.0, "z_p_m": 10.0, "z_max_m": 30.0}, error="z_m")
inverse_models = [
    {"p_free": 0.4, "p_unknown": 0.5, "sigma_m": 0.03, "eta": peak_eta(0.8, 0.03, 0.5), "z_max_m": 30.0},
    {"p_free": 0.3, "p_unknown": 0.5, "sigma_m": 0.1, "eta": peak_eta(0.7, 0.1, 0.5), "z_max_m": 30.0},
    {"p_free": 0.2, "p_unknown": 0.5, "sigma_m": 0.05, "eta": peak_eta(1.0, 0.05, 0.5), "z_max_m": 20.0},
]
cases = [(inverse_models[0], 12.0, 12.0), (inverse_models[0], 11.97, 12.0), (inverse_models[1], 5.1, 5.0),
         (inverse_models[1], 0.0, 5.0), (inverse_models[2], 7.0, 7.0), (inverse_models[2], 7.2, 7.0)]
for model, z, z_p in cases:
    result = realistic(model, z, z_p)
    inputs = dict(model, z_m=z, z_p_m=z_p)
    emit("EQ-2.23", inputs, {"defined": True, "p": result["p"]}, CLOSED)
    emit("EQ-2.24", inputs, {"p_base": result["p_base"]}, {"abs": 0, "why": "a choice between two inputs"})
    emit("EQ-2.25", inputs, {"p_obj": result["p_obj"]}, CLOSED)
too_strong = dict(inverse_models[0], eta=1.01 * 0.5 * 0.03 * math.sqrt(2 * math.pi))
emit("EQ-2.23", dict(too_strong, z_m=1.0, z_p_m=12.0), error="eta", note="beyond eq. 2.26")
emit("EQ-2.23", dict(inverse_models[0], eta=-1e-6, z_m=1.0, z_p_m=12.0), error="eta", note="negative significance")
emit("EQ-2.24", dict(inverse_models[0], p_free=0.5, z_m=1.0, z_p_m=12.0), error="p_free")
emit("EQ-2.25", dict(inverse_models[0], sigma_m=0.0, z_m=1.0, z_p_m=12.0), error="sigma_m")
for sigma, p_unknown, peak in [(0.03, 0.5, 0.8), (0.1, 0.5, 0.6), (0.05, 0.4, 0.9)]:
    emit("EQ-2.26", {"sigma_m": sigma, "p_unknown": p_unknown, "peak_probability": peak},
         {"eta_max": peak_eta(1.0, sigma, p_unknown), "eta_for_peak": peak_eta(peak, sigma, p_unknown)}, ROOT)
emit("EQ-2.26", {"sigma_m": 0.03, "p_unknown": 0.5, "peak_probability": 1.2}, error="peak_probability")
emit("EQ-2.26", {"sigma_m": 0.03, "p_unknown": 0.9, "peak_probability": 0.8}, error="peak_probability",
     note="the peak's interval [p_unknown, 1] starts above it")
# p_unknown lies in the open interval (0, 1): at its ends the log-odds of the model are infinite.
for p_unknown in (0.0, 1.0):
    emit("EQ-2.26", {"sigma_m": 0.03, "p_unknown": p_unknown, "peak_probability": 1.0}, error="p_unknown")
for model, z, z_p in [(inverse_models[0], 10.0, 31.0), (inverse_models[0], 29.999, 45.0), (inverse_models[2], 20.0, 20.5),
                      (inverse_models[2], 0.0, 21.0)]:
    emit("EQ-2.27", dict(model, z_m=z, z_p_m=z_p), realistic(model, z, z_p), {"abs": 0, "why": "a copy of p_free"})
emit("EQ-2.27", dict(inverse_models[0], z_m=30.5, z_p_m=31.0), error="z_m")

# EQ-2.28 ... EQ-2.31 and the pixel ray: OpenCV's projection as the oracle where it applies.
f, cx, cy = 580.0, 319.5, 239.5
K = np.array([[f, 0, cx], [0, f, cy], [0, 0, 1.0]])


def intrinsics(c, sx, sy, theta, x0, y0):
    return {"camera_constant_m": c, "pixel_pitch_x_m": sx, "pixel_pitch_y_m": sy, "axis_angle_rad": theta,
            "x0_px": x0, "y0_px": y0}


for c, sx, sy, theta, x0, y0 in [(4e-3, 5e-6, 4e-6, math.pi / 2, 320, 240), (4e-3, 5e-6, 4e-6, math.pi / 4, 320, 240),
                                 (580 * 5.6e-6, 5.6e-6, 5.6e-6, math.pi / 2, cx, cy)]:
    expected = [[c / sx, -(c / sx) / math.tan(theta), x0], [0, (c / sy) / math.sin(theta), y0], [0, 0, 1]]
    emit("EQ-2.29", intrinsics(c, sx, sy, theta, x0, y0), {"K": expected}, {"abs": 1e-9, "why": "ratios near 1e3"})
emit("EQ-2.29", intrinsics(4e-3, 5e-6, 4e-6, 0.0, 320, 240), error="axis_angle_rad")


def random_pose():
    R = Rotation.random(random_state=rng.integers(1 << 31)).as_matrix()
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, rng.uniform(-20, 20, 3)
    return T


for _ in range(3):
    T_o_c = random_pose()
    R_c_o = T_o_c[:3, :3].T
    P = K @ np.hstack([R_c_o, (-R_c_o @ T_o_c[:3, 3])[:, None]])
    emit("EQ-2.30", {"K": m(K), "T_o_from_c": m(T_o_c)}, {"P": m(P)}, {"abs": 1e-9, "why": "entries up to 1e4"})
    p_c = np.array([rng.uniform(-3, 3), rng.uniform(-2, 2), rng.uniform(1, 40)])
    p_o = T_o_c[:3, :3] @ p_c + T_o_c[:3, 3]
    rvec, _ = cv2.Rodrigues(R_c_o)
    image, _ = cv2.projectPoints(p_o.reshape(1, 1, 3), rvec, -R_c_o @ T_o_c[:3, 3], K, None)
    emit("EQ-2.28", {"P": m(P), "p_o": v(p_o)}, {"visible": True, "q_px": v(image)}, CV)
    image_c, _ = cv2.projectPoints(p_c.reshape(1, 1, 3), np.zeros(3), np.zeros(3), K, None)
    emit("EQ-2.31", {"K": m(K), "p_c": v(p_c)}, {"visible": True, "q_px": v(image_c)}, CV)
    q = np.array([rng.uniform(0, 639), rng.uniform(0, 479)])
    ray = np.linalg.solve(K, np.append(q, 1.0))
    emit("ALG-pixel-ray", {"K": m(K), "q_px": v(q)}, {"ray_c": v(ray / np.linalg.norm(ray))},
         {"abs": 1e-15, "why": "a unit vector from a triangular solve"})
emit("EQ-2.28", {"P": m(K @ np.hstack([np.eye(3), np.zeros((3, 1))])), "p_o": [0, 0, -1]}, {"visible": False},
     {"abs": 0, "why": "behind the camera: no image point"})
# ERR-2.23: P counts only up to scale, of either sign (Hartley & Zisserman's depth sign(det M)·w).
emit("EQ-2.28", {"P": m(-2.5 * P), "p_o": v(p_o)}, {"visible": True, "q_px": v(image)},
     {"abs": 1e-6, "why": "OpenCV's projection of the point through the unscaled camera; the scale -2.5 changes nothing"})
emit("EQ-2.28", {"P": m(-K @ np.hstack([np.eye(3), np.zeros((3, 1))])), "p_o": [0, 0, -1]}, {"visible": False},
     {"abs": 0, "why": "behind the camera whatever the sign of P"})
emit("EQ-2.28", {"P": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]], "p_o": [1, 2, 3]}, error="P")
emit("EQ-2.31", {"K": m(K), "p_c": [1, 2, 0]}, {"visible": False}, {"abs": 0, "why": "in the camera plane"})
# A far point: K·p_c overflows the doubles, its pixel does not (exact rational arithmetic as the oracle).
far = [fractions.Fraction(x) for x in (1e308, -5e307, 1e308)]
Kf = [[fractions.Fraction(x) for x in row] for row in K.tolist()]
q_far = [float(sum(Kf[i][j] * far[j] for j in range(3)) / sum(Kf[2][j] * far[j] for j in range(3))) for i in (0, 1)]
emit("EQ-2.31", {"K": m(K), "p_c": [1e308, -5e307, 1e308]}, {"visible": True, "q_px": q_far},
     {"rel": 1e-15, "why": "the pixel of the point's direction; exact rational arithmetic as oracle"},
     note="K·p_c is beyond the doubles")
emit("EQ-2.30", {"K": m(K), "T_o_from_c": m(2 * np.eye(4))}, error="T_o_from_c")
emit("ALG-pixel-ray", {"K": m(K), "q_px": ["NaN", 0]}, error="q_px")


# EQ-2.32 ... EQ-2.38 and distort / undistort / the OpenCV conversion.
def radial(k, q):
    r2, r02 = q @ q, k["r0_px"] ** 2
    return q * (k["A1"] * (r2 - r02) + k["A2"] * (r2 ** 2 - r02 ** 2) + k["A3"] * (r2 ** 3 - r02 ** 3))


def decentering(k, q):
    x, y, r2 = q[0], q[1], q @ q
    return np.array([k["B1"] * (r2 + 2 * x * x) + 2 * k["B2"] * x * y, k["B2"] * (r2 + 2 * y * y) + 2 * k["B1"] * x * y])


def printed_decentering(k, q):
    x, y, r2 = q[0], q[1], q @ q
    return np.array([k["B1"] * (r2 + 2 * x * y) + k["B2"] * x * y, k["B2"] * (r2 + 2 * y * y) + k["B1"] * x * y])


def affine(k, q):
    return np.array([k["C1"] * q[0] + k["C2"] * q[1], 0.0])


def total(k, q):
    return radial(k, q) + decentering(k, q) + affine(k, q)


def from_opencv(d):
    return {"A1": d[0] / f ** 2, "A2": d[1] / f ** 4, "A3": d[4] / f ** 6, "r0_px": 0.0, "B1": d[3] / f, "B2": d[2] / f,
            "C1": 0.0, "C2": 0.0}


full = {"A1": 1e-6, "A2": -2e-12, "A3": 1e-18, "r0_px": 150.0, "B1": 1e-5, "B2": -2e-5, "C1": 1e-3, "C2": -5e-4}
opencv_sets = [(-0.29, 0.1, 1e-3, -2e-3, 0.01), (0.05, -0.02, -5e-4, 8e-4, 0.0), (-0.1, 0.0, 0.0, 0.0, 0.0)]
for q, h in [((322.5, 243.5), (319.5, 239.5)), ((0.0, 0.0), (319.5, 239.5)), ((639.0, 100.25), (320.0, 240.0))]:
    emit("EQ-2.32", {"q_px": list(q), "principal_point_px": list(h)}, {"q_centred_px": v(np.subtract(q, h))},
         {"abs": 0, "why": "a subtraction of representable values"})
for q in [(3.0, 4.0), (-319.5, 239.5), (0.0, 0.0)]:
    emit("EQ-2.33", {"q_centred_px": list(q)}, {"r_px": math.hypot(*q)}, CLOSED)
for q, dq in [((300.0, 400.0), (1.0, -2.0)), ((-100.5, 20.25), (0.125, 0.5)), ((0.0, 0.0), (0.0, 0.0))]:
    emit("EQ-2.34", {"q_ideal_centred_px": list(q), "distortion_px": list(dq)},
         {"q_observed_centred_px": v(np.add(q, dq))}, {"abs": 0, "why": "an addition of representable values"})
emit("EQ-2.32", {"q_px": [0, "Infinity"], "principal_point_px": [0, 0]}, error="q_px")
points = [np.array([300.0, 400.0]), np.array([-250.0, 180.0]), np.array([12.5, -230.0])]
for q in points:
    emit("EQ-2.35", dict(full, q_ideal_centred_px=v(q)), {"distortion_px": v(total(full, q))}, CLOSED)
    emit("EQ-2.36", {k: full[k] for k in ("A1", "A2", "A3", "r0_px")} | {"q_centred_px": v(q)},
         {"radial_px": v(radial(full, q))}, CLOSED)
    emit("EQ-2.37", {"B1": full["B1"], "B2": full["B2"], "q_centred_px": v(q)},
         {"decentering_px": v(decentering(full, q)), "decentering_printed_px": v(printed_decentering(full, q))}, CLOSED)
    emit("EQ-2.38", {"C1": full["C1"], "C2": full["C2"], "q_centred_px": v(q)}, {"affine_px": v(affine(full, q))}, CLOSED)
emit("EQ-2.36", {"A1": 0, "A2": 0, "A3": 0, "r0_px": -1.0, "q_centred_px": [1, 1]}, error="r0_px")

h = np.array([cx, cy])
for d in opencv_sets:
    k = from_opencv(d)
    emit("ALG-opencv-distortion", {"k1": d[0], "k2": d[1], "p1": d[2], "p2": d[3], "k3": d[4], "focal_length_px": f},
         k, {"rel": 1e-15, "abs": 0, "why": "a division by a power of f"})
    for _ in range(2):
        p_c = np.array([rng.uniform(-0.55, 0.55), rng.uniform(-0.41, 0.41), 1.0])
        ideal = h + f * p_c[:2]
        observed, _ = cv2.projectPoints(p_c.reshape(1, 1, 3), np.zeros(3), np.zeros(3), K, np.array(d))
        observed = observed.ravel()
        emit("ALG-distort", dict(k, principal_point_px=v(h), q_ideal_px=v(ideal)), {"q_observed_px": v(observed)}, CV)
        back = cv2.undistortPointsIter(observed.reshape(1, 1, 2), K, np.array(d), None, K,
                                       (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-14))
        emit("ALG-undistort", dict(k, principal_point_px=v(h), q_observed_px=v(observed)), {"q_ideal_px": v(back)}, CV)
emit("ALG-opencv-distortion", {"k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0, "focal_length_px": 0.0},
     error="focal_length_px")
# The full model (balanced radial, affinity) has no OpenCV equivalent: numpy forward, scipy's fsolve backward.
for ideal in [np.array([600.0, 450.0]), np.array([10.0, 20.0])]:
    observed = h + (ideal - h) + total(full, ideal - h)
    emit("ALG-distort", dict(full, principal_point_px=v(h), q_ideal_px=v(ideal)), {"q_observed_px": v(observed)}, CLOSED)
    solved = optimize.fsolve(lambda q: q + total(full, q) - (observed - h), observed - h, xtol=1e-14)
    emit("ALG-undistort", dict(full, principal_point_px=v(h), q_observed_px=v(observed)), {"q_ideal_px": v(h + solved)},
         {"abs": 1e-8, "why": "fsolve to xtol 1e-14 on a well-conditioned 2x2 system"})
emit("ALG-distort", dict(full, principal_point_px=v(h), q_ideal_px=["NaN", 20.0]), error="q_ideal_px",
     note="the point by the name it is given under, not the centring helper's q_px")
emit("ALG-undistort", dict(full, principal_point_px=v(h), q_observed_px=[10.0, "Infinity"]), error="q_observed_px")
emit("ALG-undistort", dict(full, A1=1e-4, principal_point_px=v(h), q_observed_px=[639.0, 479.0]),
     error="q_observed_px", note="far beyond any lens: the iteration does not converge")


# ALG-pyramid-camera: where a pyramid level's pixel sits in the full image, measured on OpenCV's own
# downsampling (a small bright blob, found again by its intensity centroid), then the level's camera.
def blob_image(width, height, x, y):
    u, w = np.meshgrid(np.arange(width), np.arange(height))
    return (200.0 * np.exp(-((u - x) ** 2 + (w - y) ** 2) / (2 * 3.0 ** 2))).astype(np.float32)


def centroid(image):
    u, w = np.meshgrid(np.arange(image.shape[1]), np.arange(image.shape[0]))
    return np.array([(u * image).sum(), (w * image).sum()]) / image.sum()


def measured_level_offset(downsampling):
    """(scale, shift) with u_level = (u - shift) / scale, from one blob in a 96 x 80 image."""
    x, y = 41.3, 37.8
    full = blob_image(96, 80, x, y)
    half = cv2.pyrDown(full) if downsampling == "gaussian" else cv2.resize(full, (48, 40), interpolation=cv2.INTER_AREA)
    found = centroid(half)
    return np.array([x, y]) - 2.0 * found  # the shift: u = 2 u_level + shift


PYRAMID = {"abs": 1e-12, "why": "halvings of numbers below 2000"}
for downsampling, shift in (("gaussian", 0.0), ("mean_of_four", 0.5)):
    measured = measured_level_offset(downsampling)
    assert np.all(np.abs(measured - shift) < 0.02), (downsampling, measured)
    for level in (1, 2):
        w, h = int(rng.integers(200, 1300)), int(rng.integers(150, 1000))
        fx, fy = rng.uniform(300, 1500), rng.uniform(300, 1500)
        cx, cy = rng.uniform(0.4, 0.6) * w, rng.uniform(0.4, 0.6) * h
        q = rng.uniform(0, 100, 2)
        out = {"fx_px": fx / 2 ** level, "fy_px": fy / 2 ** level}
        cxl, cyl, wl, hl, ql = cx, cy, w, h, q.copy()
        for _ in range(level):
            cxl, cyl = (cxl - shift) / 2, (cyl - shift) / 2
            wl, hl = ((wl + 1) // 2, (hl + 1) // 2) if downsampling == "gaussian" else (wl // 2, hl // 2)
            ql = 2 * ql + shift
        out.update({"cx_px": cxl, "cy_px": cyl, "width_px": wl, "height_px": hl, "q_full_px": v(ql)})
        emit("ALG-pyramid-camera", {"width_px": w, "height_px": h, "fx_px": fx, "fy_px": fy, "cx_px": cx, "cy_px": cy,
                                    "level": level, "downsampling": downsampling, "q_level_px": v(q)}, out, PYRAMID)
emit("ALG-pyramid-camera", {"width_px": 640, "height_px": 480, "fx_px": 580, "fy_px": 580, "cx_px": 319.5, "cy_px": 239.5,
                            "level": -1, "downsampling": "gaussian", "q_level_px": [0, 0]}, error="level")
emit("ALG-pyramid-camera", {"width_px": 640, "height_px": 480, "fx_px": 0, "fy_px": 580, "cx_px": 319.5, "cy_px": 239.5,
                            "level": 1, "downsampling": "gaussian", "q_level_px": [0, 0]}, error="camera.fx_px")
emit("ALG-pyramid-camera", {"width_px": 640, "height_px": 480, "fx_px": 580, "fy_px": 580, "cx_px": 319.5, "cy_px": 239.5,
                            "level": 1, "downsampling": "nearest", "q_level_px": [0, 0]}, error="downsampling",
     note="an enum value the spec does not name is rejected by the input's name")

# ALG-image-projection: OpenCV's projectPoints with the same K and distortion is the oracle for the
# observed pixel; the status follows from the pixel and the depth. With distortion the pixels are
# square (the conversion of ALG-opencv-distortion is exact only then); case 3 has fx != fy without it.
PROJECT = {"abs": 1e-9, "why": "OpenCV's projectPoints and ours evaluate the same polynomial in another order"}
for case in range(6):
    R_c_o = Rotation.from_rotvec(rng.uniform(-1, 1, 3)).as_matrix()
    t_c_o = rng.uniform(-5, 5, 3)
    fy, dist = (575.0, [0.0] * 5) if case == 3 else (580.0, [-0.08, 0.02, 0.001, -0.0005, 0.0])
    camera = {"width_px": 640, "height_px": 480, "fx_px": 580.0, "fy_px": fy, "cx_px": 319.5, "cy_px": 239.5,
              "k1": dist[0], "k2": dist[1], "p1": dist[2], "p2": dist[3], "k3": dist[4]}
    p_c_wanted = np.array([rng.uniform(-0.9, 0.9), rng.uniform(-0.7, 0.7), 1.0]) * rng.uniform(2, 40)
    if case == 4:
        p_c_wanted[2] = -p_c_wanted[2]
    if case == 5:
        p_c_wanted[0] = 1.5 * p_c_wanted[2]
    p_o = R_c_o.T @ (p_c_wanted - t_c_o)
    T_c_o = np.eye(4)
    T_c_o[:3, :3], T_c_o[:3, 3] = R_c_o, t_c_o
    p_c = R_c_o @ p_o + t_c_o
    K = np.array([[580.0, 0, 319.5], [0, fy, 239.5], [0, 0, 1]])
    inputs = dict(camera, T_c_from_o=m(T_c_o), p_o=v(p_o))
    if p_c[2] <= 0:
        emit("ALG-image-projection", inputs, {"status": "behind_camera", "p_c": v(p_c)}, PROJECT)
        continue
    q, _ = cv2.projectPoints(p_o.reshape(1, 3), cv2.Rodrigues(R_c_o)[0], t_c_o, K, np.array(dist))
    q = q.reshape(2)
    inside = -0.5 <= q[0] < 639.5 and -0.5 <= q[1] < 479.5
    ideal = (K @ (p_c / p_c[2]))[:2]
    emit("ALG-image-projection", inputs, {"status": "in_image" if inside else "outside_image", "p_c": v(p_c),
                                          "q_ideal_px": v(ideal), "q_px": v(q)}, PROJECT)
emit("ALG-image-projection", {"width_px": 640, "height_px": 480, "fx_px": 580.0, "fy_px": 580.0, "cx_px": 319.5,
                              "cy_px": 239.5, "k1": 0, "k2": 0, "p1": 0, "p2": 0, "k3": 0, "T_c_from_o": m(np.eye(4)),
                              "p_o": [0, 0, "NaN"]}, error="p_o")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/sensors_2_3.py: numpy closed forms, scipy brentq "
              "and fsolve, scipy.stats truncnorm and truncexpon, scipy Rotation, OpenCV projectPoints and "
              "undistortPointsIter; the pyramid's pixel grid measured on cv2.pyrDown and cv2.resize (INTER_AREA)",
    "generator": "tools/vectors/sensors_2_3.py", "seed": SEED,
    "oracles": {"numpy": np.__version__, "scipy": scipy.__version__, "opencv": cv2.__version__},
    "spec": "spec/2.3-sensors.md"})
