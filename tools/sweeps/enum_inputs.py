#!/usr/bin/env python3
"""The enum sweep: every string input of every `fovx eval` ID (a choice such as `combination`,
`downsampling`, `axis`, a symbol string such as EQ-3.5's `symbols`) set to a value the spec does not name,
one at a time.

For each ID and each string input found in any of its value vectors in fixtures/vectors/ (the first
vector that has it gives the other inputs; the spellings "Infinity", "-Infinity" and "NaN" of numbers are
not strings here), the input is replaced by "no-such-value" and the evaluation must be rejected with a
message naming that input, by its JSON name or by the library's name of it (as in nonfinite_inputs.py).
Prints each case that is
accepted or names another input, then the counts; exits 1 if there is one (the ctest enum_sweep).
Usage: tools/sweeps/enum_inputs.py build/release/src/fovx [ROOT]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from eval_batch import runs_of  # noqa: E402
from nonfinite_inputs import rejection_naming, spoiled, value_vectors  # noqa: E402

NUMBER_SPELLINGS = {"Infinity", "-Infinity", "NaN"}
UNKNOWN = "no-such-value"


def string_paths(value, prefix=()):
    if isinstance(value, str) and value not in NUMBER_SPELLINGS:
        yield prefix
    elif isinstance(value, dict):
        for key, inner in value.items():
            yield from string_paths(inner, prefix + (key,))
    elif isinstance(value, list):
        for index, inner in enumerate(value[:2]):
            yield from string_paths(inner, prefix + (index,))


def cases_by_id(root):
    """Per ID, (path, spoiled inputs) for every string input, each in the first vector that has it."""
    cases = {}
    for id_, vectors in value_vectors(root).items():
        seen = set()
        for inputs in vectors:
            for path in string_paths(inputs):
                key = tuple(step for step in path if not isinstance(step, int))
                if key in seen:
                    continue
                seen.add(key)
                cases.setdefault(id_, []).append((path, spoiled(inputs, path, UNKNOWN)))
    return cases


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    counts = {"cases": 0, "by the JSON name": 0, "by the library's name of the same input": 0, "accepted": 0,
              "naming another argument or none": 0}
    failures = []
    for id_, cases in sorted(cases_by_id(root).items()):
        for (path, _), run in zip(cases, runs_of(fovx, id_, [inputs for _, inputs in cases])):
            counts["cases"] += 1
            naming = rejection_naming(id_, path, run) if run.returncode != 0 else None
            if run.returncode == 0:
                failures.append(f"{id_} {list(path)}: accepted")
                counts["accepted"] += 1
            elif naming:
                counts[naming] += 1
            else:
                failures.append(f"{id_} {list(path)}: {run.stderr.strip()[:160]}")
                counts["naming another argument or none"] += 1
    for line in failures:
        print(line)
    print(f"{UNKNOWN}: " + ", ".join(f"{n} {what}" for what, n in counts.items()))
    return 1 if failures or counts["cases"] == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
