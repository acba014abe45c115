#!/usr/bin/env python3
"""The NaN sweep of issue 18: every numeric input of every `fovx eval` ID set to NaN, one at a time.

For each ID, the first value vector of fixtures/vectors/ gives the inputs; each number in it (the first
two elements of arrays) is replaced by "NaN" and the evaluation must be rejected with a message naming
the top-level input that was spoiled. Prints each case that is accepted or names another argument,
then "N of M cases off". Usage: tools/sweeps/nan_inputs.py build/release/src/fovx [ROOT]
"""
import copy
import glob
import json
import os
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


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    off = total = 0
    for id_, inputs in first_value_vectors(root).items():
        for path in number_paths(inputs):
            total += 1
            run = subprocess.run([fovx, "eval", id_], input=json.dumps(spoiled(inputs, path)), capture_output=True, text=True)
            if run.returncode == 0:
                print(f"{id_} {list(path)}: NaN accepted")
                off += 1
            elif f"'{path[0]}'" not in run.stderr:
                print(f"{id_} {list(path)}: {run.stderr.strip()[:160]}")
                off += 1
    print(f"{off} of {total} cases off")


if __name__ == "__main__":
    main()
