#!/usr/bin/python3
"""Plots of the laser sensor models for docs/sensor-models.md, computed by fovx itself.

Every plotted value comes from `fovx eval` (EQ-2.23 for the inverse model, ALG-beam-model for the
forward model), so the pictures show what the implementation does, like Figs. 2.8 and 2.10 of the
dissertation. Writes IMG_DIR/inverse_sensor_model.png and IMG_DIR/forward_beam_model.png.

Run from the repository root after a build:  /usr/bin/python3 tools/plots/sensor_models.py [path/to/fovx] --img-dir IMG_DIR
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


def evaluate_many(spec_id, inputs):
    return fovx_eval.evaluate_many(FOVX, spec_id, inputs)


def inverse_model_plot():
    sigma, p_free, z_p = 0.03, 0.4, 10.0
    sets = [("laser_admissible_limit (p = 1.0)", 1.0), ("laser_hit_p08 (p = 0.8)", 0.8),
            ("laser_weak_hit_p06 (p = 0.6)", 0.6)]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
    for label, peak in sets:
        eta = (peak - 0.5) * sigma * math.sqrt(2 * math.pi)
        model = {"p_free": p_free, "p_unknown": 0.5, "sigma_m": sigma, "eta": eta, "z_max_m": 30.0, "z_p_m": z_p}
        for ax, (a, b) in zip(axes, [(0.0, 30.0), (z_p - 0.15, z_p + 0.15)]):
            zs = sorted(set(linspace(a, b, 301) + [z_p]))
            ax.plot(zs, [out["p"] for out in evaluate_many("EQ-2.23", [dict(model, z_m=z) for z in zs])], label=label)
    beyond = {"p_free": p_free, "p_unknown": 0.5, "sigma_m": sigma, "eta": 0.0, "z_max_m": 30.0, "z_p_m": 35.0}
    zs = linspace(0.0, 29.99, 50)
    axes[0].plot(zs, [out["p"] for out in evaluate_many("EQ-2.27", [dict(beyond, z_m=z) for z in zs])], "k:",
                 label="reading beyond Z_max (eq. 2.27)")
    for ax in axes:
        ax.axhline(0.5, color="grey", lw=0.5)
        ax.set_xlabel("range along the beam Z [m]")
        ax.set_ylim(0, 1.05)
    axes[0].set_ylabel("occupancy probability p(Z, Z_p)")
    axes[0].set_title(f"Eq. 2.23: Z_p = {z_p} m, sigma_l = {sigma} m, p_free = {p_free}")
    axes[1].set_title("around the hit")
    axes[0].legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(ARGS.img_dir / "inverse_sensor_model.png", dpi=110)


def forward_model_plot():
    model = {"z_max_m": 30.0, "sigma_hit_m": 0.5, "lambda_short_per_m": 0.15, "w_hit": 0.7, "w_short": 0.15,
             "w_max": 0.08, "w_rand": 0.07}
    z_exp = 18.0
    zs = linspace(0.0, 30.0, 601)
    density = [out["density_per_m"]
               for out in evaluate_many("ALG-beam-model", [dict(model, z_exp_m=z_exp, z_m=z) for z in zs])]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(zs, density, color="tab:blue", label="density of the continuous part")
    ax.vlines(30.0, 0, model["w_max"], color="tab:red", lw=3,
              label=f"probability of a reading at Z_max (no echo): w_max = {model['w_max']}")
    ax.set_xlabel("measured range Z [m]")
    ax.set_ylabel("p(Z | Z_exp) [1/m]")
    ax.set_title("Forward beam model (ALG-beam-model, cf. Fig. 2.8), Z_exp = 18 m\n" + ", ".join(
        f"{k} = {v}" for k, v in model.items()), fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(ARGS.img_dir / "forward_beam_model.png", dpi=110)


inverse_model_plot()
forward_model_plot()
print(f"wrote {ARGS.img_dir / 'inverse_sensor_model.png'} and {ARGS.img_dir / 'forward_beam_model.png'}")
