#!/usr/bin/python3
"""Plots of the approximated points' significance for docs/fusion.md, computed by fovx itself.

Every plotted value comes from `fovx eval` (EQ-4.10 for the model of an approximated point, EQ-4.14 and
ALG-fused-significance for the reduction by range), like Figs. 4.17 and 4.19 of the dissertation. Writes
IMG_DIR/approximated_point_model.png and IMG_DIR/significance_by_range.png.

Run from the repository root after a build:  /usr/bin/python3 tools/plots/significance.py [path/to/fovx] --img-dir IMG_DIR
Needs Debian's python3-matplotlib.
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import fovx_eval  # noqa: E402
from fovx_eval import linspace  # noqa: E402
from plot_args import fovx_binary, parsed_arguments  # noqa: E402

ARGS = parsed_arguments(__doc__, fovx_binary)
FOVX = ARGS.fovx
SIGMA_L, P_FREE, P_UNKNOWN, Z_MAX = 0.03, 0.4, 0.5, 30.0
ETA_L = 0.3 * SIGMA_L * math.sqrt(2 * math.pi)  # laser_hit_p08: p = 0.8 at the hit
LASER = {"p_free": P_FREE, "p_unknown": P_UNKNOWN, "sigma_m": SIGMA_L, "eta": ETA_L, "z_max_m": Z_MAX}


def evaluate_many(spec_id, inputs):
    return fovx_eval.evaluate_many(FOVX, spec_id, inputs)


def model_plot():
    z_p = 10.0
    fig, ax = plt.subplots(figsize=(8, 4))
    for factor in (1, 2, 4, 8):
        sigma_e = factor * SIGMA_L
        zs = sorted(set(linspace(z_p - 1.0, z_p + 1.0, 401) + [z_p]))
        inputs = [dict(LASER, sigma_e_m=sigma_e, eta_point=ETA_L, z_max_f_m=Z_MAX, z_m=z, z_p_m=z_p) for z in zs]
        ax.plot(zs, [out["p"] for out in evaluate_many("EQ-4.10", inputs)], label=f"sigma_E = {factor} sigma_l")
    ax.axhline(P_UNKNOWN, color="grey", lw=0.5)
    ax.set_xlabel("range along the camera ray Z [m]")
    ax.set_ylabel("occupancy probability p(Z, Z_p~)")
    ax.set_title(f"Eq. 4.10: an approximated point at {z_p} m, eta = eta_l, for several sigma_E (cf. Fig. 4.17)")
    ax.set_ylim(0.35, 0.85)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(ARGS.img_dir / "approximated_point_model.png", dpi=110)


def range_plot():
    zs = linspace(0.5, 30.0, 300)
    fig, ax = plt.subplots(figsize=(8, 4))
    for z_min in (5.0, 10.0, 20.0):
        etas = [out["eta_z"] for out in evaluate_many("EQ-4.14", [{"eta_l": ETA_L, "z_m": z, "z_min_m": z_min} for z in zs])]
        ax.plot(zs, [e / ETA_L for e in etas], label=f"eta(Z)/eta_l, Z_min = {z_min:g} m")
    d = [out["eta_d"] for out in evaluate_many("EQ-4.11", [{"eta_l": ETA_L, "kl_m": 2.0, "kp_m": z} for z in zs])]
    combined = evaluate_many("ALG-fused-significance", [
        {"eta_l": ETA_L, "eta_d": a, "eta_z": b["eta_z"], "combination": "product"}
        for a, b in zip(d, evaluate_many("EQ-4.14", [{"eta_l": ETA_L, "z_m": z, "z_min_m": 10.0} for z in zs]))])
    ax.plot(zs, [e / ETA_L for e in d], "k:", label="eta_d/eta_l, |kl| = 2 m, |kp~| = Z (eq. 4.11)")
    ax.plot(zs, [out["eta"] / ETA_L for out in combined], "k--", label="both, as a product (Z_min = 10 m)")
    ax.set_xlabel("range Z [m]")
    ax.set_ylabel("significance relative to the laser's")
    ax.set_title("Eq. 4.14: significance by range (cf. Fig. 4.19), and with eq. 4.11's reduction")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(ARGS.img_dir / "significance_by_range.png", dpi=110)


model_plot()
range_plot()
print(f"wrote {ARGS.img_dir / 'approximated_point_model.png'} and {ARGS.img_dir / 'significance_by_range.png'}")
