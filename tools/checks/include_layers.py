#!/usr/bin/env python3
"""The layering of src/ (docs/architecture.md), checked on every #include "fovx/module/…".

Each module has a layer; a file may include a module of a lower layer only. The numerical modules
(core … validation) sit below every I/O module (dataset, io, sim, rosbag, report, trace), those below the
pipeline that composes them over a dataset, and that below conformance and the cli: a reviewer can read
the equations without the file formats, and a module can be tested without the simulator.

There are no exceptions: the dataset adapters that once sat in map/, fusion/, calibration/ and
validation/ are pipeline/'s.

Every project header is included with its fovx/ prefix (docs/install.md), in src/, tests/ and tools/:
an include of "module/…" for one of our modules fails, since an installed header written so would find
a consumer's folder of that name first.

Prints each failure and the counts; exits 1 on a failure (the ctest include_layers).
Usage: tools/checks/include_layers.py [ROOT]
"""
import os
import re
import sys

LAYERS = {
    "core": 0,
    "geometry": 1,
    "sensors": 2,
    "edges": 3,
    "map": 4,
    "fusion": 5,
    "calibration": 5,
    "validation": 6,
    # I/O and tools above every numerical module.
    "dataset": 10,
    "io": 10,
    "report": 10,
    "sim": 11,
    "rosbag": 11,
    "trace": 11,
    # What composes the modules over a dataset: the pipeline of the commands.
    "pipeline": 12,
    "conformance": 13,
    "cli": 14,
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"fovx/([a-z_]+)/[^"]+"')
UNPREFIXED = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"')


def include_edges(src):
    """(file relative to src, included module, line number) of every include of another module."""
    for module in sorted(os.listdir(src)):
        directory = os.path.join(src, module)
        if not os.path.isdir(directory):
            continue
        for name in sorted(os.listdir(directory)):
            if not name.endswith((".hpp", ".cpp")):
                continue
            with open(os.path.join(directory, name), encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    match = INCLUDE.match(line)
                    if match and match.group(1) != module:
                        yield f"{module}/{name}", match.group(1), number


def unprefixed_includes(root):
    """(file relative to root, line number, module) of every include of our module without fovx/."""
    for top in ("src", "tests", "tools"):
        for directory, _, names in sorted(os.walk(os.path.join(root, top))):
            for name in sorted(names):
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(directory, name)
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        match = UNPREFIXED.match(line)
                        if match and match.group(1) in LAYERS:
                            yield os.path.relpath(path, root), number, match.group(1)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    src = os.path.join(root, "src")
    failures, edges = [], 0
    for file, included, line in include_edges(src):
        edges += 1
        module = file.split("/")[0]
        if module not in LAYERS or included not in LAYERS:
            failures.append(f"src/{file}:{line}: module '{module if module not in LAYERS else included}' has no layer")
            continue
        if LAYERS[included] < LAYERS[module]:
            continue
        failures.append(f"src/{file}:{line}: {module} (layer {LAYERS[module]}) includes {included}/ "
                        f"(layer {LAYERS[included]}): a module includes lower layers only")
    for file, line, module in unprefixed_includes(root):
        failures.append(f"{file}:{line}: includes {module}/ without its prefix: write \"fovx/{module}/…\"")
    for line in failures:
        print(line)
    print(f"include layers: {edges} includes of another module, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
