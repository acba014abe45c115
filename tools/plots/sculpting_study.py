#!/usr/bin/python3
"""The sculpting study of §4.5.2 for our own run: precision and recall of the map around the cylinder
after every exposure, for the laser-only map and the fused variants.

Reads OUT_DIR/sculpting_study.csv written by build/release/tools/bench/fovx_bench_sculpting and writes
IMG_DIR/sculpting_study.png.

Run from the repository root:  /usr/bin/python3 tools/plots/sculpting_study.py [OUT_DIR] --img-dir IMG_DIR
Needs Debian's python3-matplotlib.
"""
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_args import parsed_arguments, study_directory  # noqa: E402

args = parsed_arguments(__doc__, study_directory("sculpting_study.csv"))
series = defaultdict(lambda: defaultdict(list))
with open(args.study_dir / "sculpting_study.csv") as f:
    for row in csv.DictReader(f):
        s = series[row["variant"]]
        s["t"].append(float(row["t_c_s"]))
        s["precision"].append(float(row["precision"]) if int(row["occupied"]) > 0 else float("nan"))
        s["recall"].append(float(row["recall"]))

style = {"laser_only": ("black", "--"), "fused": ("tab:red", "-"), "without_eta_d": ("tab:blue", "-"),
         "without_eta_z": ("tab:orange", ":"), "without_both": ("tab:purple", "-"), "plain_points": ("tab:green", "-."),
         "plain_points_without_both": ("tab:olive", ":"), "keep_occupied": ("tab:brown", "--")}
fig, axes = plt.subplots(1, 2, figsize=(13, 4.5))
for name, s in series.items():
    colour, line = style.get(name, ("grey", "-"))
    for ax, key in zip(axes, ("precision", "recall")):
        ax.plot(s["t"], s[key], color=colour, linestyle=line, label=name.replace("_", " "))
axes[0].set_title("occupied cells on the true surface (precision)")
axes[1].set_title("visible true-surface cells occupied (recall)")
for ax in axes:
    ax.set_xlabel("exposure time t_c [s]")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
axes[1].legend(loc="lower right", fontsize=8)
fig.suptitle("Sculpting study (scenario sculpting): a cylinder r = 1.5 m passed by the UAV; cells d_m = 0.5 m around it")
fig.tight_layout()
fig.savefig(args.img_dir / "sculpting_study.png", dpi=110)
print(f"wrote {args.img_dir / 'sculpting_study.png'}")
