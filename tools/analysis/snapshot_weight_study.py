#!/usr/bin/python3
"""How the fused map depends on the sampling step Δ_s of the approximated points (ERR-4.20), with each
snapshot weighed per point (as printed) and per cell (ALG-snapshot-cell-update).

Usage: snapshot_weight_study.py FOVX DATASET_DIR OUT_DIR [STEP_DIVISOR ...] [-- VALIDATE_OPTION ...]

Runs `FOVX validate DATASET_DIR -o OUT_DIR/<weight>_<divisor> --fusion-step 1/<divisor>
--snapshot-weight <weight>` for every divisor (default 30 60 120 240; 580 is the camera's 1/f of
meadow, Table 4.2's DMK 21F04 at full resolution) and both weights, with the options after `--` (e.g.
`--z-max-f 30`), and prints one Markdown table from
each run's summary.json: point rays, n_Pl, false alarms n_Fa of OT_F against OT_S and against OT_G,
d'_S,F/d'_T,F as printed (eq. 4.16), the share of the ceiling (ALG-extension-ceiling) and the run time.
A run whose directory exists is read, not repeated, so that an interrupted study goes on; the tool never
writes into a directory it did not make (fovx validate refuses an existing one).
"""
import json
import os
import subprocess
import sys

WEIGHTS = ("point", "cell")


def run(fovx, dataset, out_dir, weight, divisor, options):
    directory = os.path.join(out_dir, f"{weight}_{divisor}")
    if not os.path.exists(os.path.join(directory, "summary.json")):
        print(f"running {weight} weight at 1/{divisor} rad ...", file=sys.stderr, flush=True)
        subprocess.run([fovx, "validate", dataset, "-o", directory, "-q", "--fusion-step", repr(1.0 / divisor),
                        "--snapshot-weight", weight] + options, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(directory, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def row(weight, divisor, s):
    end, ceiling = s["end"], s["ceiling"]
    ratio = end["d_s_f_printed"] / end["t_f"]["eq_4_16"]
    return (f"| {weight} | 1/{divisor} | {s['fusion']['point_rays']} | {end['n_pl']} | {end['s_f']['n_fa']} | "
            f"{end['g_f']['n_fa']} | {end['t_f']['eq_4_16']:.4f} | {ratio:.4f} | {100 * ceiling['share_of_ceiling']:.3f} % | "
            f"{s['run_time_s']:.0f} s |")


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    fovx, dataset, out_dir = sys.argv[1:4]
    rest = sys.argv[4:]
    options = rest[rest.index("--") + 1:] if "--" in rest else []
    divisors = [int(d) for d in (rest[:rest.index("--")] if "--" in rest else rest)] or [30, 60, 120, 240]
    os.makedirs(out_dir, exist_ok=True)
    print("| weight | Δ_s (rad) | point rays | n_Pl | n_Fa vs OT_S | n_Fa vs OT_G | d'_T,F | d'_S,F/d'_T,F | share of ceiling | time |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for weight in WEIGHTS:
        for divisor in divisors:
            print(row(weight, divisor, run(fovx, dataset, out_dir, weight, divisor, options)), flush=True)


if __name__ == "__main__":
    main()
