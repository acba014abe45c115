#!/usr/bin/env python3
"""The non-finite sweep: every numeric input of every `fovx eval` ID set to NaN, +Infinity and
-Infinity, one at a time.

For each ID, the first value vector of fixtures/vectors/ gives the inputs; each number in it (the first
two elements of arrays) is replaced by "NaN" (then "Infinity", "-Infinity") and the evaluation must be
rejected with a message naming
the top-level input that was spoiled, or a part of it ('navigation[0].t_o_b_m'). A rejection is counted
in one of three ways:
  - by the JSON name: the input's key, or a part of it;
  - in the library's spelling of the same input: where the protocol flattens a struct of the library
    (`fx_px` for `camera.fx_px`, `plane_normal` for `plane.normal`) or names a unit the library's member
    does not (`points_m` for `points`) or the frame (`E` for `view.E_l_m`), the name of that member, with
    or without the struct's name and indices, or the library's name FLATTENED lists; such a name is as
    good as the JSON key for finding the input;
  - naming another argument: any other name, such as a generic helper's own parameter (`q_px` for the
    ideal point of ALG-distort, `e` for a corner of ALG-leg-pairing). These are the defects.
Prints each case that is accepted (but those ACCEPTED_BY_DESIGN and VALUE_ACCEPTED_BY_DESIGN list, with the
reason why), then each
that names another argument, then the counts per value; exits 1 when a case is accepted or names another
argument (the ctest nonfinite_sweep). Usage: tools/sweeps/nonfinite_inputs.py build/release/src/fovx [ROOT]
"""
import copy
import glob
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(__file__))
from eval_batch import runs_of  # noqa: E402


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


def spoiled(inputs, path, value):
    copied = copy.deepcopy(inputs)
    target = copied
    for step in path[:-1]:
        target = target[step]
    target[path[-1]] = value
    return copied


def value_vectors(root):
    """The inputs of every value vector of fixtures/vectors/ by ID, in file order."""
    inputs = {}
    for name in sorted(glob.glob(os.path.join(root, "fixtures", "vectors", "*.jsonl"))):
        with open(name) as f:
            for line in f:
                vector = json.loads(line)
                if "id" in vector and "error" not in vector:
                    inputs.setdefault(vector["id"], []).append(vector["in"])
    return inputs


def first_value_vectors(root):
    return {id_: vectors[0] for id_, vectors in value_vectors(root).items()}


# Inputs where a non-finite value is accepted by design: (ID, top-level input) and why.
ACCEPTED_BY_DESIGN = {
    ("EQ-2.43", "f"): "only f[u-1] and f[u+1] enter; the vector's other values are not read",
    ("EQ-3.4", "current"): "with known = false there is no current value to read",
    ("ALG-target-laser-features", "ranges_m"): "a REP-117 reading: nan is 'no valid measurement', skipped",
    ("ALG-edge-pixel", "q_px"): "a point that is no pixel is outside the image (inside = false)",
}
# Inputs where one non-finite value is accepted by design: (ID, top-level input, value) and why.
TABLE_4_2 = "Z_max,F = ∞: the camera of Table 4.2 has no range limit (ERR-4.22)"
VALUE_ACCEPTED_BY_DESIGN = {
    ("ALG-polygon-backprojection", "max_range_m", "Infinity"): TABLE_4_2,
    ("ALG-approximated-points", "max_range_m", "Infinity"): TABLE_4_2,
    ("ALG-laser-distance", "max_range_m", "Infinity"): TABLE_4_2,
    ("EQ-4.10", "z_max_f_m", "Infinity"): TABLE_4_2,
}


def accepted_by_design(id_, key, value):
    return (id_, key) in ACCEPTED_BY_DESIGN or (id_, key, value) in VALUE_ACCEPTED_BY_DESIGN


UNIT_SUFFIX = re.compile(r"_(px|m|rad|s|deg|m_s|m_s2|m2|rad_s)$")
# The frame a value is given in, before its unit (E_l_m: E in l, in metres).
FRAME_SUFFIX = re.compile(r"_[oblc]$")

# Inputs the protocol flattens under other words than the library's struct members: (ID, JSON key) and
# the start of the library's name. A leg [u0, v0, u1, v1] becomes a Line2 {point, direction}; the plane
# of ALG-laser-distance is the camera's segment plane E_c; a plane's point is its centroid.
FLATTENED = {
    ("ALG-segment-points", "upper_px"): "upper.",
    ("ALG-segment-points", "lower_px"): "lower.",
    ("ALG-laser-distance", "plane_centroid_m"): "plane_c.centroid",
    ("ALG-laser-distance", "plane_normal"): "plane_c.normal",
    ("ALG-validation-trees", "plane_point"): "plane.centroid",
}


def words(name, without_frame):
    """A name without indices and unit suffixes (and frame suffixes), as its dot- or underscore-separated words."""
    parts = [UNIT_SUFFIX.sub("", part) for part in re.sub(r"\[\d*\]", "", name).split(".")]
    if without_frame:
        parts = [FRAME_SUFFIX.sub("", part) for part in parts]
    return "_".join(part for part in parts if part).split("_")


def same_input(id_, reported, path):
    """Whether the reported name is the library's spelling of the input at path (see the docstring)."""
    keys = [str(step) for step in path if not isinstance(step, int)]
    if reported.startswith(FLATTENED.get((id_, keys[-1]), "\0")):
        return True
    for without_frame in (False, True):
        reported_words = words(reported, without_frame)
        for start in range(len(keys)):
            wanted = words(".".join(keys[start:]), without_frame)
            if reported_words[-len(wanted):] == wanted:
                return True
    return False


def spoiled_runs(fovx, vectors, values):
    """The run of every case by (value, ID), in number_paths order; an ID's cases of all values are one batch."""
    runs = {}
    for id_, inputs in vectors.items():
        paths = list(number_paths(inputs))
        batch = runs_of(fovx, id_, [spoiled(inputs, path, value) for value in values for path in paths])
        for k, value in enumerate(values):
            runs[(value, id_)] = batch[k * len(paths):(k + 1) * len(paths)]
    return runs


def rejection_naming(id_, path, run):
    """How a rejected run names the input at path: "by the JSON name", "by the library's name of the same
    input", or None when it names another argument or none."""
    named = re.search(r"argument '([^']*)'", run.stderr)
    if re.search(rf"'{re.escape(str(path[0]))}([\[.][^']*)?'", run.stderr):
        return "by the JSON name"
    if named and same_input(id_, named.group(1), path):
        return "by the library's name of the same input"
    return None


def swept(runs, vectors, value):
    """The counts of one value over every case, and the lines of the cases that fail."""
    counts = {"cases": 0, "accepted": 0, "by the JSON name": 0, "by the library's name of the same input": 0,
              "naming another argument": 0, "accepted by design": 0}
    failures = []
    for id_, inputs in vectors.items():
        for path, run in zip(number_paths(inputs), runs[(value, id_)]):
            counts["cases"] += 1
            naming = rejection_naming(id_, path, run) if run.returncode != 0 else None
            if run.returncode == 0 and accepted_by_design(id_, path[0], value):
                counts["accepted by design"] += 1
            elif run.returncode == 0:
                failures.append(f"{value} {id_} {list(path)}: accepted")
                counts["accepted"] += 1
            elif naming:
                counts[naming] += 1
            else:
                failures.append(f"{value} {id_} {list(path)}: {run.stderr.strip()[:160]}")
                counts["naming another argument"] += 1
    return counts, failures


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    vectors = first_value_vectors(root)
    failed = False
    values = ("NaN", "Infinity", "-Infinity")
    runs = spoiled_runs(fovx, vectors, values)
    for value in values:
        counts, failures = swept(runs, vectors, value)
        for line in failures:
            print(line)
        print(f"{value}: " + ", ".join(f"{n} {what}" for what, n in counts.items()), flush=True)
        failed = failed or bool(failures)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
