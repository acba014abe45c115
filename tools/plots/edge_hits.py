#!/usr/bin/python3
"""The curves of Figs. 3.4 and 3.6 from the CSV of fovx_bench_edge_hits.

Run from the repository root:
  build/release/tools/bench/fovx_bench_edge_hits --out /tmp/edge_hits
  /usr/bin/python3 tools/plots/edge_hits.py /tmp/edge_hits --img-dir IMG_DIR      (writes IMG_DIR/edge_hits.png)
Needs Debian's python3-matplotlib.
"""
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_args import parsed_arguments, study_directory  # noqa: E402

COLOURS = {"matt_black": "black", "matt_white": "grey", "reflector_foil": "tab:blue"}


def main():
    args = parsed_arguments(__doc__, study_directory("edge_hits.csv"))
    series = {}
    with open(args.study_dir / "edge_hits.csv") as f:
        for row in csv.DictReader(f):
            s = series.setdefault(row["material"], {"d": [], "range": [], "intensity": []})
            s["d"].append(float(row["distance_m"]))
            s["range"].append(100 * float(row["range_width_error_m"]))
            s["intensity"].append(100 * float(row["intensity_width_error_m"]))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for name, s in series.items():
        colour = COLOURS.get(name, None)
        axes[0].plot(s["d"], s["range"], "o-", color=colour, label=name)
        if name == "reflector_foil":
            axes[1].plot(s["d"], s["range"], "o--", color=colour, alpha=0.5, label=f"{name}, d(D0, D1)")
            axes[1].plot(s["d"], s["intensity"], "o-", color=colour, label=f"{name}, d(U0, U1)")
    axes[0].set_title("width by range flanks d(D0, D1) − truth (cf. Fig. 3.4)")
    axes[1].set_title("reflector: by intensities d(U0, U1) (cf. Fig. 3.6)")
    for ax in axes:
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("distance [m]")
        ax.legend()
    axes[0].set_ylabel("error of the 0.5 m width [cm]")
    fig.tight_layout()
    fig.savefig(args.img_dir / "edge_hits.png", dpi=80)
    print(f"wrote {args.img_dir / 'edge_hits.png'}")


if __name__ == "__main__":
    main()
