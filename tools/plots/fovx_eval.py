"""What the plotting scripts share: evaluating spec entries with fovx itself (`fovx eval --jsonl`)."""
import json
import subprocess


def evaluate_many(fovx, spec_id, inputs):
    """One fovx process for a list of evaluations: one output object per input object."""
    text = "\n".join(json.dumps(i) for i in inputs) + "\n"
    result = subprocess.run([fovx, "eval", "--jsonl", spec_id], input=text, capture_output=True, text=True, check=True)
    return [json.loads(line) for line in result.stdout.splitlines()]


def linspace(a, b, n):
    return [a + (b - a) * i / (n - 1) for i in range(n)]
