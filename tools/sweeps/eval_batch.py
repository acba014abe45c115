"""Many cases of one ID evaluated in one `fovx eval --jsonl --keep-going` run, read back as the runs of one
process a case that the sweeps are written against: a process start costs about 0.1 s, and the sweeps
have some 7 000 cases (spec/conformance.md, batch mode).

A batch that ends otherwise than with exit status 0 or 2 (a crash, a hang past its time), or whose answers
and reports do not add up to its cases, is run again a case a process, so that the case at fault is the
one reported.
"""
import json
import re
import subprocess
from collections import namedtuple

Run = namedtuple("Run", "returncode stdout stderr")

SECONDS_PER_CASE = 60
REPORT = re.compile(r"^fovx eval (\S+): stdin line (\d+): ", re.MULTILINE)


def single_run(fovx, id_, inputs):
    try:
        run = subprocess.run([fovx, "eval", id_], input=json.dumps(inputs), capture_output=True, text=True,
                             timeout=SECONDS_PER_CASE)
    except subprocess.TimeoutExpired:
        return Run(-1, "", f"no answer within {SECONDS_PER_CASE} s")
    return Run(run.returncode, run.stdout, run.stderr)


def reports_by_line(id_, stderr):
    """The failing lines' reports by line number, each as the one-case run prints it ('stdin: …')."""
    starts = list(REPORT.finditer(stderr))
    reports = {}
    for start, following in zip(starts, starts[1:] + [None]):
        end = following.start() if following else len(stderr)
        reports[int(start.group(2))] = f"fovx eval {id_}: stdin: " + stderr[start.end():end].rstrip("\n") + "\n"
    return reports


def runs_of(fovx, id_, cases):
    """The Run of each case (a dict of inputs), in order, as if each had been a process of its own."""
    if not cases:
        return []
    text = "".join(json.dumps(inputs) + "\n" for inputs in cases)
    try:
        batch = subprocess.run([fovx, "eval", "--jsonl", "--keep-going", id_], input=text, capture_output=True,
                               text=True, timeout=SECONDS_PER_CASE * 10)
    except subprocess.TimeoutExpired:
        batch = None
    if batch is None or batch.returncode not in (0, 2):
        return [single_run(fovx, id_, inputs) for inputs in cases]
    reports = reports_by_line(id_, batch.stderr)
    answers = batch.stdout.splitlines()
    if len(reports) + len(answers) != len(cases) or not set(reports) <= set(range(1, len(cases) + 1)):
        return [single_run(fovx, id_, inputs) for inputs in cases]
    answers = iter(answers)
    return [Run(2, "", reports[number]) if number in reports else Run(0, next(answers) + "\n", "")
            for number in range(1, len(cases) + 1)]
