#!/usr/bin/python3
"""Pictures of the simulated scenarios for docs/simulator.md, made by `fovx simulate --picture-frame`.

Simulates meadow (frame 240, mid-flight, posts in view) and calib-target (view 0) into a temporary
directory and stores half-size copies of their pictures under IMG_DIR (docs/img: small enough for the repository),
and meadow's frame 240 after the camera chain of §4.3.1 (`fovx edges`): its edge pixels in red on the frame.
The extent scenario's curves (Figs. 3.4, 3.6) come from fovx_bench_edge_hits and tools/plots/edge_hits.py.

Run from the repository root after a build:  /usr/bin/python3 tools/plots/simulator_pictures.py [path/to/fovx] --img-dir IMG_DIR
Needs Debian's python3-opencv.
"""
import subprocess
import tempfile
from pathlib import Path

import cv2

from plot_args import fovx_binary, parsed_arguments

ARGS = parsed_arguments(__doc__, fovx_binary)
FOVX = ARGS.fovx
IMG = ARGS.img_dir


def simulate(scenario, out, frame):
    subprocess.run([FOVX, "simulate", scenario, "-o", str(out), "--picture-frame", str(frame)], check=True,
                   stdout=subprocess.DEVNULL)


def store_half_size(source, target):
    image = cv2.imread(str(source), cv2.IMREAD_COLOR)
    small = cv2.resize(image, (image.shape[1] // 2, image.shape[0] // 2), interpolation=cv2.INTER_AREA)
    cv2.imwrite(str(IMG / target), small, [cv2.IMWRITE_PNG_COMPRESSION, 9])


def store_edges(frame, work, target):
    """The frame at the edge image's (half) resolution with its edge pixels in red."""
    subprocess.run([FOVX, "edges", str(frame), "-o", str(work / "edges.png")], check=True, stdout=subprocess.DEVNULL)
    edges = cv2.imread(str(work / "edges.png"), cv2.IMREAD_GRAYSCALE)
    grey = cv2.imread(str(frame), cv2.IMREAD_GRAYSCALE)
    small = cv2.resize(grey, (edges.shape[1], edges.shape[0]), interpolation=cv2.INTER_AREA)
    picture = cv2.cvtColor(small, cv2.COLOR_GRAY2BGR)
    picture[edges > 0] = (0, 0, 255)
    cv2.imwrite(str(IMG / target), picture, [cv2.IMWRITE_PNG_COMPRESSION, 9])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        simulate("meadow", tmp / "meadow", 240)
        store_half_size(tmp / "meadow/pictures/frame_000240_with_scan.png", "meadow_frame_with_scan.png")
        store_half_size(tmp / "meadow/pictures/top_view.png", "meadow_top_view.png")
        store_edges(tmp / "meadow/camera/000240.png", tmp, "meadow_frame_edges.png")
        simulate("calib-target", tmp / "calib", 0)
        store_half_size(tmp / "calib/pictures/frame_000000_with_scan.png", "calib_target_frame_with_scan.png")


if __name__ == "__main__":
    main()
