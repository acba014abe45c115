"""The plotting scripts' command line: their inputs, and --img-dir, where the pictures go. There is no
default, so that no run overwrites the committed pictures unless asked to (--img-dir docs/img)."""
import argparse
from pathlib import Path


def parsed_arguments(doc, add_inputs=None):
    """The arguments of a script whose module docstring is doc; add_inputs(parser) adds its inputs."""
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0],
                                     epilog="--img-dir docs/img replaces the pictures the documentation shows.")
    if add_inputs:
        add_inputs(parser)
    parser.add_argument("--img-dir", type=Path, required=True, help="directory to write the pictures into")
    args = parser.parse_args()
    args.img_dir.mkdir(parents=True, exist_ok=True)
    return args


def fovx_binary(parser):
    """The fovx executable whose `fovx eval` or `fovx simulate` a script calls."""
    parser.add_argument("fovx", nargs="?", default="build/release/src/fovx", help="the fovx executable (default: %(default)s)")


def study_directory(csv_name):
    """The directory holding a benchmark's CSV file."""
    def add(parser):
        parser.add_argument("study_dir", nargs="?", default=".", type=Path,
                            help=f"directory holding {csv_name} (default: the current one)")
    return add
