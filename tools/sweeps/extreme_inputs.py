#!/usr/bin/env python3
"""The extreme-value sweep: every numeric input of every `fovx eval` ID set, one at a time, to
a huge value (±1e308), the smallest subnormal (5e-324) and negative zero (-0.0), from the first value
vector of each ID as tools/sweeps/nonfinite_inputs.py takes it.

Unlike NaN and infinity, these are numbers: a function may take them. Each case ends in one of:
  - accepted, every output finite;
  - rejected under the input's own name (the JSON key or the library's spelling of it, as the
    non-finite sweep counts them);
  - rejected under another argument of a relation whose message names the input too ('t_s lies before
    t_nav_s' for a huge t_nav_s; 'the weights w_hit + w_short + … must sum to 1' for a huge w_short);
  - rejected naming another argument: a defect (the message does not say which input is wrong);
  - accepted with a non-finite output (NaN or ±inf in the answer to finite input): a finding;
  - anything else (a crash, another exit status): a finding.
Prints every defect and finding and the counts per value; exits 1 when there is one.
Usage: tools/sweeps/extreme_inputs.py build/release/src/fovx [ROOT]
"""
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(__file__))
from eval_batch import runs_of  # noqa: E402
from nonfinite_inputs import first_value_vectors, number_paths, same_input, spoiled, spoiled_runs  # noqa: E402

VALUES = (1e308, -1e308, 5e-324, -0.0)


def numbers_in(value):
    """The numbers of an answer; null is one that is not finite (nlohmann::json writes NaN and ±inf as
    null, and no eval answer holds null otherwise)."""
    if value is None:
        yield math.nan
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield float(value)
    elif isinstance(value, dict):
        for inner in value.values():
            yield from numbers_in(inner)
    elif isinstance(value, list):
        for inner in value:
            yield from numbers_in(inner)


def outcomes(fovx, id_, inputs, cases):
    """(kind, detail) of each case (path, value): the inputs with the number at path set to value."""
    runs = runs_of(fovx, id_, [spoiled(inputs, path, value) for path, value in cases])
    return [outcome_of(id_, path, run) for (path, _), run in zip(cases, runs)]


def outcome_of(id_, path, run):
    if run.returncode == 0:
        answer = json.loads(run.stdout)
        finite = all(math.isfinite(x) for x in numbers_in(answer))
        return ("accepted, outputs finite", "") if finite else ("non-finite output", run.stdout.strip()[:160])
    if run.returncode == 2:
        named = re.search(r"argument '([^']*)'", run.stderr)
        if re.search(rf"'{re.escape(str(path[0]))}([\[.][^']*)?'", run.stderr) or (named and same_input(id_, named.group(1), path)):
            return "rejected under its own name", ""
        key = str([step for step in path if not isinstance(step, int)][-1])
        if re.search(rf"\b{re.escape(key)}\b", run.stderr.split("rejected:", 1)[-1]):
            return "rejected under a relation that names it", ""
        return "naming another argument", run.stderr.strip()[:160]
    return f"exit status {run.returncode}", run.stderr.strip()[:160]


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    vectors = first_value_vectors(root)
    failed = False
    runs = spoiled_runs(fovx, vectors, VALUES)
    for value in VALUES:
        counts = {}
        for id_, inputs in vectors.items():
            for path, run in zip(number_paths(inputs), runs[(value, id_)]):
                kind, detail = outcome_of(id_, path, run)
                counts[kind] = counts.get(kind, 0) + 1
                if detail or kind.startswith("exit"):
                    print(f"{value!r} {id_} {list(path)}: {kind}: {detail}")
                    failed = True
        print(f"{value!r}: " + ", ".join(f"{n} {kind}" for kind, n in sorted(counts.items())), flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
