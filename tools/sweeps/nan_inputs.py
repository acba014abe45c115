#!/usr/bin/env python3
"""The NaN sweep of issue 18: every numeric input of every `fovx eval` ID set to NaN, one at a time.

For each ID, the first value vector of fixtures/vectors/ gives the inputs; each number in it (the first
two elements of arrays) is replaced by "NaN" and the evaluation must be rejected with a message naming
the top-level input that was spoiled, or a part of it ('navigation[0].t_o_b_m'). Prints each case that
is accepted (but those ACCEPTED_BY_DESIGN lists, with the reason why) or names another argument, then
the counts. Usage: tools/sweeps/nan_inputs.py build/release/src/fovx [ROOT]
"""
import copy
import glob
import json
import os
import re
import subprocess
import sys


def number_paths(value, prefix=()):
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield prefix
    elif isinstance(value, dict):
        for key, inner in value.items():
            yield from number_paths(inner, prefix + (key,))
    elif isinstance(value, list):
        for index, inner in enumerate(value[:2]):
            yield from number_paths(inner, prefix + (index,))


def spoiled(inputs, path):
    copied = copy.deepcopy(inputs)
    target = copied
    for step in path[:-1]:
        target = target[step]
    target[path[-1]] = "NaN"
    return copied


def first_value_vectors(root):
    inputs = {}
    for name in sorted(glob.glob(os.path.join(root, "fixtures", "vectors", "*.jsonl"))):
        with open(name) as f:
            for line in f:
                vector = json.loads(line)
                if "id" in vector and "error" not in vector and vector["id"] not in inputs:
                    inputs[vector["id"]] = vector["in"]
    return inputs


# Inputs where NaN is accepted by design: (ID, top-level input) and why.
ACCEPTED_BY_DESIGN = {
    ("EQ-2.43", "f"): "only f[u-1] and f[u+1] enter; the vector's other values are not read",
    ("EQ-3.4", "current"): "with known = false there is no current value to read",
    ("ALG-target-laser-features", "ranges_m"): "a REP-117 reading: nan is 'no valid measurement', skipped",
    ("ALG-edge-pixel", "q_px"): "a point that is no pixel is outside the image (inside = false)",
}


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    accepted = misnamed = by_design = total = 0
    for id_, inputs in first_value_vectors(root).items():
        for path in number_paths(inputs):
            total += 1
            run = subprocess.run([fovx, "eval", id_], input=json.dumps(spoiled(inputs, path)), capture_output=True, text=True)
            if run.returncode == 0 and (id_, path[0]) in ACCEPTED_BY_DESIGN:
                by_design += 1
            elif run.returncode == 0:
                print(f"{id_} {list(path)}: NaN accepted")
                accepted += 1
            elif not re.search(rf"'{re.escape(str(path[0]))}([\[.][^']*)?'", run.stderr):
                print(f"{id_} {list(path)}: {run.stderr.strip()[:160]}")
                misnamed += 1
    print(f"{total} cases: {accepted} NaN accepted, {misnamed} rejected naming another argument, "
          f"{by_design} accepted by design")


if __name__ == "__main__":
    main()
