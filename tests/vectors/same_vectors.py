#!/usr/bin/env python3
"""Whether two vector files hold the same vectors: the same lines, keys, strings and booleans, and numbers
that differ by at most 32 units in the last place of max(1, |a|, |b|).

Why not byte for byte: numpy picks its SIMD kernels for sin, cos, exp and the like by the CPU it runs on
(AVX-512 or AVX2), and these differ in the last bits; a generator run on another machine prints the same
vectors with a few digits changed at the 16th place (13 ulps at most, seen for ALG-target-laser-features
between an AVX-512 and an AVX2 machine). 32 ulps of a number near 1 is 7e-15: a hand-edited value or a
changed generator differs by far more. This compares the committed file with its generator only; what
fovx must match is the committed file, under each vector's own tolerance (`fovx conform`). Prints the
first difference and exits 1 when the files differ.
Usage: same_vectors.py COMMITTED REGENERATED
"""
import json
import math
import sys

ULPS = 32


def first_difference(a, b, path):
    numbers = (int, float)
    if isinstance(a, numbers) and isinstance(b, numbers) and not isinstance(a, bool) and not isinstance(b, bool):
        if a == b or (math.isfinite(a) and math.isfinite(b)
                      and abs(a - b) <= ULPS * math.ulp(max(1.0, abs(a), abs(b)))):
            return None
        return f"{path}: {a!r} against {b!r}"
    if type(a) is not type(b):
        return f"{path}: {a!r} against {b!r}"
    if isinstance(a, dict):
        if list(a.keys()) != list(b.keys()):
            return f"{path}: the keys {list(a.keys())} against {list(b.keys())}"
        return next((d for k in a if (d := first_difference(a[k], b[k], f"{path}.{k}"))), None)
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} elements against {len(b)}"
        return next((d for i, (x, y) in enumerate(zip(a, b)) if (d := first_difference(x, y, f"{path}[{i}]"))), None)
    return None if a == b else f"{path}: {a!r} against {b!r}"


def main():
    with open(sys.argv[1]) as f:
        committed = f.read().splitlines()
    with open(sys.argv[2]) as f:
        regenerated = f.read().splitlines()
    if len(committed) != len(regenerated):
        print(f"{len(committed)} lines against {len(regenerated)}")
        return 1
    for number, (a, b) in enumerate(zip(committed, regenerated), start=1):
        difference = first_difference(json.loads(a), json.loads(b), f"line {number}")
        if difference:
            print(difference)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
