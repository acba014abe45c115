#!/usr/bin/python3
"""Pictures of the simulated scenarios for docs/simulator.md, made by `fovx simulate --picture-frame`.

Simulates meadow (frame 240, mid-flight, posts in view) and calib-target (view 0) into a temporary
directory and stores half-size copies of their pictures under docs/img/, small enough for the repository.
Also studies the extent scenario like Figs. 3.4 and 3.6, independently of the C++ test: the widths are
measured here, in Python, from the written dataset (laser/scans.csv and truth/beam_poses.csv).

Run from the repository root after a build:  /usr/bin/python3 tools/plots/simulator_pictures.py [path/to/fovx]
Needs Debian's python3-opencv, python3-numpy and python3-matplotlib.
"""
import csv
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import cv2
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FOVX = sys.argv[1] if len(sys.argv) > 1 else "build/release/src/fovx"
IMG = Path("docs/img")


def simulate(scenario, out, frame):
    subprocess.run([FOVX, "simulate", scenario, "-o", str(out), "--picture-frame", str(frame)], check=True,
                   stdout=subprocess.DEVNULL)


def store_half_size(source, target):
    image = cv2.imread(str(source), cv2.IMREAD_COLOR)
    small = cv2.resize(image, (image.shape[1] // 2, image.shape[0] // 2), interpolation=cv2.INTER_AREA)
    cv2.imwrite(str(IMG / target), small, [cv2.IMWRITE_PNG_COMPRESSION, 9])


def rows(path):
    with open(path) as f:
        return list(csv.reader(line for line in f if not line.startswith("#")))


def extent_errors(dataset):
    """Per object and distance: the mean errors of d(D0, D1) and d(U0, U1) against the true 0.5 m."""
    scans = rows(dataset / "laser/scans.csv")[1:]
    beams = rows(dataset / "truth/beam_poses.csv")[1:]
    n = 1081
    step = math.radians(270.0) / (n - 1)
    angles = -math.radians(135.0) + step * np.arange(n)
    objects = {"black": -0.8, "white": 0.0, "reflector": 0.8}
    errors = {name: {} for name in objects}
    for k, scan in enumerate(scans):
        ranges = np.array([float(v) for v in scan[3:3 + n]])
        intensity = np.array([float(v) for v in scan[3 + n:]])
        north, east, yaw = float(beams[k * n][3]), float(beams[k * n][4]), float(beams[k * n][8])
        # The laser sits 7 cm below the camera at b's origin and looks north: no lateral offset.
        distance = -north
        for name, object_east in objects.items():
            bearing = math.atan2(object_east - east, distance) - yaw
            along = math.hypot(object_east - east, distance)
            perpendicular = along * math.cos(bearing)
            centre = int(np.argmin(np.abs(angles - bearing)))
            on = np.isfinite(ranges) & (np.abs(ranges * np.cos(angles) - perpendicular) < 0.3)
            first = last = centre
            while on[first - 1]:
                first -= 1
            while on[last + 1]:
                last += 1
            points = np.stack([ranges * np.sin(angles), ranges * np.cos(angles)], axis=1)
            third = (last - first + 1) // 3
            mean = intensity[first + third:last - third + 1].mean()
            r0 = first + int(np.argmax(intensity[first:last + 1] >= 0.5 * mean))
            r1 = last - int(np.argmax(intensity[first:last + 1][::-1] >= 0.5 * mean))
            d = np.linalg.norm(points[last] - points[first]) - 0.5
            u = np.linalg.norm(points[r1] - points[r0]) - 0.5
            errors[name].setdefault(round(distance), []).append((d, u))
    return errors


def extent_plot(errors):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    colours = {"black": "black", "white": "grey", "reflector": "tab:blue"}
    for name, by_distance in errors.items():
        distances = sorted(by_distance)
        d = [100 * np.mean([e[0] for e in by_distance[x]]) for x in distances]
        u = [100 * np.mean([e[1] for e in by_distance[x]]) for x in distances]
        axes[0].plot(distances, d, "o-", color=colours[name], label=name)
        axes[1].plot(distances, d if name != "reflector" else u, "o-", color=colours[name],
                     label=name if name != "reflector" else "reflector, d(U0, U1)")
    axes[0].set_title("width from ranges d(D0, D1) − truth (cf. Fig. 3.4)")
    axes[1].set_title("reflector by intensities d(U0, U1) (cf. Fig. 3.6)")
    for ax in axes:
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("distance [m]")
        ax.legend()
    axes[0].set_ylabel("error of the 0.5 m width [cm]")
    fig.tight_layout()
    fig.savefig(IMG / "extent_errors.png", dpi=80)


def main():
    IMG.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        simulate("meadow", tmp / "meadow", 240)
        store_half_size(tmp / "meadow/pictures/frame_000240_with_scan.png", "meadow_frame_with_scan.png")
        store_half_size(tmp / "meadow/pictures/top_view.png", "meadow_top_view.png")
        simulate("calib-target", tmp / "calib", 0)
        store_half_size(tmp / "calib/pictures/frame_000000_with_scan.png", "calib_target_frame_with_scan.png")
        simulate("extent", tmp / "extent", 0)
        errors = extent_errors(tmp / "extent")
        extent_plot(errors)
        for name, by_distance in errors.items():
            means = [np.mean([e[0] for e in by_distance[x]]) for x in sorted(by_distance)]
            print(f"{name}: d(D0,D1) error from {100 * means[0]:.1f} cm at 1 m to {100 * means[-1]:.1f} cm at 10 m, "
                  f"mean {100 * np.mean(means):.1f} cm")


if __name__ == "__main__":
    main()
