#!/usr/bin/python3
"""Fig. 3.19 for our own run: inserts, time and tree memory per scan for each approach of §3.2.5.

Reads OUT_DIR/free_marking_study.csv written by build/release/tools/bench/fovx_bench_free_marking and
writes IMG_DIR/free_marking_study.png.

Run from the repository root:  /usr/bin/python3 tools/plots/free_marking_study.py [OUT_DIR] --img-dir IMG_DIR
Needs Debian's python3-matplotlib.
"""
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_args import parsed_arguments, study_directory  # noqa: E402

args = parsed_arguments(__doc__, study_directory("free_marking_study.csv"))
series = defaultdict(lambda: defaultdict(list))
with open(args.study_dir / "free_marking_study.csv") as f:
    for row in csv.DictReader(f):
        s = series[row["approach"]]
        s["scan"].append(int(row["scan"]))
        s["updates"].append(int(row["updates"]))
        s["ms"].append(float(row["milliseconds"]))
        s["kib"].append(int(row["tree_memory_bytes"]) / 1024.0)

fig, axes = plt.subplots(1, 3, figsize=(14, 4))
for name, s in series.items():
    axes[0].plot(s["scan"], s["updates"], label=name, lw=0.8)
    axes[1].plot(s["scan"], s["ms"], label=name, lw=0.8)
    axes[2].plot(s["scan"], s["kib"], label=name, lw=1.2)
for ax, title, unit in zip(axes, ["cell updates per scan", "time per scan", "tree memory after the scan"],
                           ["updates", "ms", "KiB"]):
    ax.set_title(title)
    ax.set_xlabel("scan")
    ax.set_ylabel(unit)
    ax.set_yscale("log")
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(args.img_dir / "free_marking_study.png", dpi=70)
print(f"wrote {args.img_dir / 'free_marking_study.png'}")
