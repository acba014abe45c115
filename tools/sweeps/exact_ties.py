#!/usr/bin/env python3
"""The exact-tie sweep: every ID whose spec states how a tie is decided, evaluated on inputs
where the tie happens exactly, and compared with what the spec's words give.

The inputs are drawn (seeded, so every run draws the same) from dyadic numbers, whose sums and
products the implementation forms without rounding: the tie is then one in the doubles the code sees,
not only on paper. The expected answers are computed here from the spec text, exactly (Python's
integers and fractions), never by fovx. Each ID, its spec sentence, and what is drawn:

- ALG-ray-traversal ("on exact ties, the highest of the tied axes"): rays from a cell centre along
  (±1, ±1, 0) or (±1, ±1, ±1) cell diagonals, whose borders are met at once all along.
- ALG-fused-integration ("at equal times the scan first, and within one kind in input order"): scan
  and exposure times drawn from four values.
- ALG-edge-pixel ("(⌊u + 0.5⌋, ⌊v + 0.5⌋)", inside for pixels 0 … w − 1): points on the borders between
  pixels, and on the image's own borders −0.5 and w − 0.5.
- EQ-2.54 ("⌊(p_i − t_mi)/d_m + 0.5⌋"): points on the borders between cells.
- ALG-octomap-key ("⌊p·(1/res)⌋ + 2¹⁵"): points on cell borders.
- ALG-cell-plane-cut ("the plane separates two of its corners, or touches it", decided exactly):
  planes through a corner of the cell, and the same planes moved one ulp either way; decided here in
  fractions of the given doubles.
- ALG-non-maximum-suppression ("larger than the neighbour on the left (above) and not smaller than the
  one on the right (below)"): steps between two grey levels, whose two-pixel ridge is a plateau.
- ALG-concavity-thresholds ("the candidate with the largest k (the smallest g on ties)"): palindromic
  histograms with equal peaks, whose two deepest valleys are mirror images.
- ALG-pseudo-measurements ("the one with the smallest range is kept; ties: the smaller v, then the real
  measurement"): points sharing columns and ranges, with spots that cover one neighbouring column.

Prints each disagreement, then the cases per ID; exits 1 if there is a disagreement (the ctest
tie_sweep). Usage: tools/sweeps/exact_ties.py build/release/src/fovx
"""
import json
import math
import os
import random
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(__file__))
from eval_batch import runs_of  # noqa: E402

CASES_PER_ID = 60
KEY_OFFSET = 1 << 15


def floor_fraction(x):
    return math.floor(Fraction(x))


# ALG-ray-traversal -------------------------------------------------------------------------------------

def ray_traversal_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        res = 2.0 ** -rng.randint(0, 3)
        start = [rng.randint(-20, 20) for _ in range(3)]
        origin = [(k + 0.5) * res for k in start]
        signs = [rng.choice((-1, 1)) for _ in range(3)]
        tied = rng.choice(((0, 1), (0, 2), (1, 2), (0, 1, 2)))
        steps = rng.randint(1, 6)
        end = [o + (signs[a] * steps * res if a in tied else 0.0) for a, o in enumerate(origin)]
        cases.append({"origin": origin, "end": end, "resolution_m": res})
    return cases


def ray_traversal_expected(inputs):
    """The DDA of the spec, exactly: from the origin's cell, step along the axis whose border comes first,
    on ties the highest of the tied axes (an axis goes first only when strictly nearer than the ones after
    it), until the end cell."""
    res = Fraction(inputs["resolution_m"])
    o = [Fraction(v) for v in inputs["origin"]]
    e = [Fraction(v) for v in inputs["end"]]
    cell = [math.floor(v / res) for v in o]
    end_cell = [math.floor(v / res) for v in e]
    d = [b - a for a, b in zip(o, e)]
    t_max, t_delta, step = [], [], []
    for a in range(3):
        step.append((d[a] > 0) - (d[a] < 0))
        if step[a] == 0:
            t_max.append(None)
            t_delta.append(None)
            continue
        border = (cell[a] + (1 if step[a] > 0 else 0)) * res
        t_max.append((border - o[a]) / d[a])
        t_delta.append(res / abs(d[a]))
    traversed = []
    while cell != end_cell:
        traversed.append([c + KEY_OFFSET for c in cell])
        live = [a for a in range(3) if t_max[a] is not None]
        smallest = min(t_max[a] for a in live)
        axis = max(a for a in live if t_max[a] == smallest)
        cell[axis] += step[axis]
        t_max[axis] += t_delta[axis]
    return {"traversed": traversed, "end_cell": [c + KEY_OFFSET for c in end_cell]}


# ALG-fused-integration ---------------------------------------------------------------------------------

def fused_integration_cases(rng):
    times = (0.25, 0.5, 1.0, 1.5)
    return [{"scan_end_times_s": sorted(rng.choice(times) for _ in range(rng.randint(0, 5))),
             "exposure_times_s": sorted(rng.choice(times) for _ in range(rng.randint(0, 5)))}
            for _ in range(CASES_PER_ID)]


def fused_integration_expected(inputs):
    events = [(t, 0, k) for k, t in enumerate(inputs["scan_end_times_s"])]
    events += [(t, 1, k) for k, t in enumerate(inputs["exposure_times_s"])]
    events.sort()
    return {"kinds": ["scan" if kind == 0 else "exposure" for _, kind, _ in events],
            "indices": [k for _, _, k in events]}


# ALG-edge-pixel, EQ-2.54, ALG-octomap-key --------------------------------------------------------------

def edge_pixel_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        w, h = rng.randint(1, 64), rng.randint(1, 64)
        def border(n):
            return rng.choice((-0.5, n - 0.5, rng.randint(0, n) - 0.5))
        cases.append({"q_px": [border(w), border(h)], "width_px": w, "height_px": h})
    return cases


def edge_pixel_expected(inputs):
    u, v = (floor_fraction(Fraction(q) + Fraction(1, 2)) for q in inputs["q_px"])
    if 0 <= u < inputs["width_px"] and 0 <= v < inputs["height_px"]:
        return {"inside": True, "pixel": [u, v]}
    return {"inside": False}


def cell_index_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        d = 2.0 ** -rng.randint(0, 4)
        t = [rng.randint(-8, 8) * d / 4 for _ in range(3)]
        p = [ti + (rng.randint(-30, 30) + 0.5) * d for ti in t]
        cases.append({"p_i": p, "t_mi": t, "d_m": d})
    return cases


def cell_index_expected(inputs):
    d = Fraction(inputs["d_m"])
    return {"p_m": [math.floor((Fraction(p) - Fraction(t)) / d + Fraction(1, 2))
                    for p, t in zip(inputs["p_i"], inputs["t_mi"])]}


def octomap_key_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        res = 2.0 ** -rng.randint(0, 4)
        cases.append({"p": [rng.randint(-1000, 1000) * res for _ in range(3)], "resolution_m": res})
    return cases


def octomap_key_expected(inputs):
    return {"key": [math.floor(Fraction(p) / Fraction(inputs["resolution_m"])) + KEY_OFFSET for p in inputs["p"]]}


# ALG-cell-plane-cut ------------------------------------------------------------------------------------

def cell_plane_cut_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        edge = 2.0 ** rng.randint(-3, 3)
        centre = [rng.randint(-64, 64) * edge / 8 for _ in range(3)]
        scale = 2.0 ** rng.randint(-60, 60)
        normal = [rng.choice((-1, 1)) * rng.randint(1, 9) * scale for _ in range(3)]
        # The corner farthest along −normal or +normal: the plane through it touches the cell there.
        side = rng.choice((-1, 1))
        point = [c + side * math.copysign(edge / 2, n) for c, n in zip(centre, normal)]
        axis = rng.randrange(3)
        point[axis] = rng.choice((point[axis], math.nextafter(point[axis], math.inf),
                                  math.nextafter(point[axis], -math.inf)))
        cases.append({"centre": centre, "edge_m": edge, "plane_point": point, "plane_normal": normal})
    return cases


def cell_plane_cut_expected(inputs):
    n = [Fraction(v) for v in inputs["plane_normal"]]
    c = [Fraction(v) for v in inputs["centre"]]
    m = [Fraction(v) for v in inputs["plane_point"]]
    distance = abs(sum(ni * (ci - mi) for ni, ci, mi in zip(n, c, m)))
    return {"cut": distance <= Fraction(inputs["edge_m"]) / 2 * sum(abs(ni) for ni in n)}


# ALG-non-maximum-suppression ---------------------------------------------------------------------------

def nms_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        rows, cols = rng.randint(3, 7), rng.randint(3, 7)
        low, high = sorted(rng.sample(range(256), 2))
        if rng.random() < 0.5:
            low, high = high, low
        vertical = rng.random() < 0.5  # a vertical step: the grey level changes along u
        at = rng.randint(1, (cols if vertical else rows) - 1)
        image = [[float(low if (u if vertical else v) < at else high) for u in range(cols)] for v in range(rows)]
        cases.append({"image": image})
    return cases


def sobel(image):
    rows, cols = len(image), len(image[0])
    def at(v, u):
        return int(image[min(max(v, 0), rows - 1)][min(max(u, 0), cols - 1)])
    gx = [[(at(v - 1, u + 1) + 2 * at(v, u + 1) + at(v + 1, u + 1)) - (at(v - 1, u - 1) + 2 * at(v, u - 1) + at(v + 1, u - 1))
           for u in range(cols)] for v in range(rows)]
    gy = [[(at(v + 1, u - 1) + 2 * at(v + 1, u) + at(v + 1, u + 1)) - (at(v - 1, u - 1) + 2 * at(v - 1, u) + at(v - 1, u + 1))
           for u in range(cols)] for v in range(rows)]
    return gx, gy


def nms_expected(inputs):
    """The steps are axis-parallel, so every gradient lies in the horizontal or the vertical sector."""
    image = inputs["image"]
    rows, cols = len(image), len(image[0])
    gx, gy = sobel(image)
    magnitude = [[math.hypot(gx[v][u], gy[v][u]) for u in range(cols)] for v in range(rows)]
    def m(v, u):
        return magnitude[v][u] if 0 <= v < rows and 0 <= u < cols else 0.0
    thinned = [[0.0] * cols for _ in range(rows)]
    for v in range(rows):
        for u in range(cols):
            if magnitude[v][u] == 0:
                continue
            if gy[v][u] == 0:
                kept = m(v, u) > m(v, u - 1) and m(v, u) >= m(v, u + 1)
            else:
                kept = m(v, u) > m(v - 1, u) and m(v, u) >= m(v + 1, u)
            thinned[v][u] = magnitude[v][u] if kept else 0.0
    return {"thinned": thinned}


# ALG-concavity-thresholds ------------------------------------------------------------------------------

def concavity_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        half = rng.randint(2, 5)  # peaks at even bins 0 … 4·half, the centre bin 2·half a peak
        peak = float(rng.randint(20, 60))
        valleys = [float(rng.randint(1, int(peak) - 1)) for _ in range(half)]
        # The deepest valley pair is the one next to the centre, so that its balance is near the best.
        valleys[-1] = min(valleys) - 0.5 if min(valleys) > 1 else 0.5
        left = []
        for value in valleys:
            left += [peak, value]
        h = left + [peak] + list(reversed(left))
        cases.append({"h": h})
    return cases


def concavity_expected(inputs):
    h = inputs["h"]
    g = (len(h) - 1) // 2 - 1  # the smaller of the two deepest valleys' bins
    return {"high": float(g), "low": 0.4 * g, "source": "deepest_concavity"}


# ALG-pseudo-measurements -------------------------------------------------------------------------------

def pseudo_cases(rng):
    cases = []
    for _ in range(CASES_PER_ID):
        width, height = 16, 12
        widened = rng.random() < 0.5
        focal = 100.0
        # ρ = f·w(r)/(2 z) with w(r) = 2 r tan(γ/2): z = r makes ρ = f·tan(γ/2), 1.3 px or 1e-6 px.
        gamma = 2.0 * math.atan((1.3 if widened else 1e-6) / focal)
        tail = []
        for _ in range(rng.randint(2, 8)):
            u, v = rng.randint(1, width - 2), rng.randint(0, height - 1)
            r = rng.choice((4.0, 8.0))
            tail.append({"q_px": [float(u), float(v)], "range_m": r, "z_c_m": r})
        cases.append({"tail": tail, "divergence_full_angle_rad": gamma, "focal_length_px": focal,
                      "width_px": width, "height_px": height})
    return cases


def pseudo_expected(inputs):
    focal = inputs["focal_length_px"]
    rho = focal * math.tan(inputs["divergence_full_angle_rad"] / 2)
    best = {}
    for p in inputs["tail"]:
        u, v = (math.floor(q + 0.5) for q in p["q_px"])
        columns = [(u, True)] + [(u2, False) for u2 in range(inputs["width_px"]) if u2 != u and abs(u2 - p["q_px"][0]) <= rho]
        for column, real in columns:
            candidate = (p["range_m"], v, not real)
            if column not in best or candidate < best[column]:
                best[column] = candidate
    return {"seeds": [[u, v, r, not pseudo] for u, (r, v, pseudo) in sorted(best.items())]}


# -------------------------------------------------------------------------------------------------------

SWEEPS = {
    "ALG-ray-traversal": (ray_traversal_cases, ray_traversal_expected),
    "ALG-fused-integration": (fused_integration_cases, fused_integration_expected),
    "ALG-edge-pixel": (edge_pixel_cases, edge_pixel_expected),
    "EQ-2.54": (cell_index_cases, cell_index_expected),
    "ALG-octomap-key": (octomap_key_cases, octomap_key_expected),
    "ALG-cell-plane-cut": (cell_plane_cut_cases, cell_plane_cut_expected),
    "ALG-non-maximum-suppression": (nms_cases, nms_expected),
    "ALG-concavity-thresholds": (concavity_cases, concavity_expected),
    "ALG-pseudo-measurements": (pseudo_cases, pseudo_expected),
}


def disagreement(expected, answer):
    """The first output the answer gives otherwise than expected (only the outputs the tie decides)."""
    for key, value in expected.items():
        if answer.get(key) != value:
            return f"{key}: expected {json.dumps(value)}, got {json.dumps(answer.get(key))}"
    return None


def main():
    fovx = sys.argv[1]
    rng = random.Random(38)
    failures, counts = [], {}
    for id_, (make, expect) in SWEEPS.items():
        cases = make(rng)
        counts[id_] = len(cases)
        for inputs, run in zip(cases, runs_of(fovx, id_, cases)):
            if run.returncode != 0:
                failures.append(f"{id_} {json.dumps(inputs)}: rejected: {run.stderr.strip()[:200]}")
                continue
            wrong = disagreement(expect(inputs), json.loads(run.stdout))
            if wrong:
                failures.append(f"{id_} {json.dumps(inputs)[:300]}: {wrong[:300]}")
    for line in failures:
        print(line)
    print(f"exact ties: {sum(counts.values())} cases over {len(counts)} IDs, {len(failures)} disagreeing: " +
          ", ".join(f"{id_} {n}" for id_, n in counts.items()))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
