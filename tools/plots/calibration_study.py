#!/usr/bin/python3
"""Fig. 3.10 for our own run: ε_t and ε_Φ over the number of views for the simulated configurations.

Reads OUT_DIR/calibration_study.csv written by build/release/tools/bench/fovx_bench_calibration and writes
IMG_DIR/calibration_study.png.

Run from the repository root:  /usr/bin/python3 tools/plots/calibration_study.py [OUT_DIR] --img-dir IMG_DIR
Needs Debian's python3-matplotlib.
"""
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_args import parsed_arguments, study_directory  # noqa: E402

args = parsed_arguments(__doc__, study_directory("calibration_study.csv"))
series = defaultdict(lambda: defaultdict(list))
with open(args.study_dir / "calibration_study.csv") as f:
    for row in csv.DictReader(f):
        s = series[row["configuration"]]
        s["n"].append(int(row["views"]))
        s["t"].append(1000 * float(row["eps_t_m"]))
        s["phi"].append(float(row["eps_phi_deg"]))
fig, axes = plt.subplots(1, 2, figsize=(11, 4))
for name, s in series.items():
    axes[0].plot(s["n"], s["t"], "o-", ms=3, label=name)
    axes[1].plot(s["n"], s["phi"], "o-", ms=3, label=name)
axes[0].set_ylabel("ε_t [mm]")
axes[1].set_ylabel("ε_Φ [deg]")
for ax in axes:
    ax.set_xlabel("views n")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(args.img_dir / "calibration_study.png", dpi=70)
print(f"wrote {args.img_dir / 'calibration_study.png'}")
