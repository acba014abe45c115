#!/usr/bin/env python3
"""The scale sweep: the scalings the mathematics of an entry guarantees, on every value vector
of its `fovx eval` ID in fixtures/vectors/.

A row scales some inputs by λ^k (each number inside them) and expects each named output to be λ^m times
the unscaled one, elementwise; m = 0 is an invariance (EQ-2.28's P is defined up to scale and sign, the
pixel of a camera point does not depend on its distance along the ray), booleans, strings and integer
outputs must then be equal. Each row states why the law holds. λ runs over
  POSITIVE = 2^-6, 2^10 and 3 (a power of two scales every rounding exactly; 3 does not),
  SIGNED   = those and -2, where the law holds for negative λ too,
  EXACT    = 2^-6, 2^10 only, where a discrete output (a cell, a threshold decision) may flip on a rounding
             that a factor of 3 introduces,
  COUNTS   = 3 and 1024, for counts, which stay integers.
Cases whose scaled inputs leave the normal doubles (the far corners of EQ-3.1's vectors times 1024) are
skipped and counted. A scaled output must agree within 1e-12 of the largest magnitude of its array (rounding of a few
operations); discrete outputs exactly. Prints every disagreement and the counts; exits 1 when there is
one (the ctest scale_sweep). Usage: tools/sweeps/scale_invariance.py build/release/src/fovx [ROOT]
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from nonfinite_inputs import value_vectors  # noqa: E402

POSITIVE = (2.0 ** -6, 2.0 ** 10, 3.0)
SIGNED = POSITIVE + (-2.0,)
EXACT = (2.0 ** -6, 2.0 ** 10)
COUNTS = (3, 1024)

# (ID, {input: k}, {output: m}, λ values, why the law holds)
LAWS = [
    ("EQ-2.14", {"waist_radius_m": 1, "wavelength_m": 1, "range_m": 1}, {"beam_radius_m": 1}, POSITIVE,
     "λZ/(πw0²) is scale-free, so w = w0·√(1 + (λZ/(πw0²))²) scales with w0"),
    ("ALG-far-field-range", {"waist_radius_m": 1, "wavelength_m": 1},
     {"far_field_range_m": 1, "divergence_full_angle_rad": 0}, POSITIVE,
     "Z_R = πw0²/λ scales with w0, the divergence 2λ/(πw0) is scale-free"),
    ("EQ-2.15", {"range_m": 1}, {"beam_diameter_m": 1}, POSITIVE, "2Z·tan(γ/2) is linear in Z"),
    ("EQ-2.16", {"t_transmit_s": 1, "t_detect_s": 1}, {"time_of_flight_s": 1}, POSITIVE, "a difference of times"),
    ("EQ-2.17", {"time_of_flight_s": 1}, {"range_m": 1}, POSITIVE, "Z = Δt·c/2"),
    ("EQ-2.18", {"scale": 1}, {"intensity": 1}, POSITIVE, "I = k·ρ·cos Θ/Z² is linear in k"),
    ("EQ-2.18", {"range_m": 1}, {"intensity": -2}, POSITIVE, "I falls with the square of Z"),
    ("EQ-2.19", {"range_m": 1}, {"p_m": 1}, POSITIVE, "the point is r times a unit direction"),
    ("ALG-line-scanner-point", {"range_m": 1}, {"p_l_m": 1}, POSITIVE, "r·(sin φ, 0, cos φ)"),
    ("EQ-2.21", {"beam_diameter_m": 1}, {"spot_area_m2": 2}, POSITIVE, "π(w/2)²"),
    ("EQ-2.28", {"P": 1}, {"q_px": 0, "visible": 0}, SIGNED,
     "P is homogeneous: (u/w, v/w) and the depth sign w·sign(det M) do not change with λ ≠ 0 (ERR-2.23)"),
    ("EQ-2.29", {"camera_constant_m": 1, "pixel_pitch_x_m": 1, "pixel_pitch_y_m": 1}, {"K": 0}, POSITIVE,
     "K holds c/s_x and c/s_y only"),
    ("EQ-2.31", {"p_c": 1}, {"q_px": 0, "visible": 0}, POSITIVE, "every point λ·p_c, λ > 0, of a ray has one pixel"),
    ("EQ-2.33", {"q_centred_px": 1}, {"r_px": 1}, POSITIVE, "a norm"),
    ("EQ-2.40", {"image": 1}, {"du": 1, "dv": 1}, SIGNED, "a linear filter"),
    ("EQ-2.41", {"image": 1}, {"gradient": 1}, SIGNED, "a linear filter"),
    ("EQ-2.49", {"image": 1}, {"D_x": 1, "D_y": 1}, SIGNED, "a linear filter"),
    ("EQ-2.42", {"du": 1, "dv": 1}, {"magnitude": 1}, POSITIVE, "a norm"),
    ("EQ-2.50", {"du": 1, "dv": 1}, {"theta_rad": 0}, POSITIVE, "atan2(λD_y, λD_x) = atan2(D_y, D_x) for λ > 0"),
    ("EQ-2.43", {"f": 1}, {"derivative": 1}, SIGNED, "a linear difference"),
    ("ALG-non-maximum-suppression", {"image": 1}, {"thinned": 1}, EXACT,
     "the comparisons of magnitudes and the sector of the direction do not change with λ > 0"),
    ("EQ-2.51", {"thinned": 1, "low": 1, "high": 1}, {"edges": 0}, EXACT,
     "every comparison h ≥ T scales with both sides"),
    ("EQ-2.52", {"h": 1}, {"hull": 1, "k": 1}, COUNTS, "the upper hull of λh is λ times the hull of h"),
    ("EQ-2.53", {"h": 1}, {"E": 2}, COUNTS, "a product of two sums of counts"),
    ("ALG-concavity-thresholds", {"h": 1}, {"high": 0, "low": 0, "source": 0, "balance_at_high": 2}, COUNTS,
     "the deepest concavity and the 5 % of the largest balance do not change when every count is scaled"),
    ("EQ-2.54", {"p_i": 1, "t_mi": 1, "d_m": 1}, {"p_m": 0}, EXACT, "⌊(p − t)/d + 0.5⌋ is scale-free"),
    ("EQ-2.55", {"t_mi": 1, "d_m": 1}, {"p_i": 1}, POSITIVE, "p·d + t is linear in d and t"),
    ("ALG-octomap-key", {"p": 1, "resolution_m": 1}, {"key": 0}, EXACT, "⌊p·(1/d)⌋ is scale-free"),
    ("ALG-ray-traversal", {"origin": 1, "end": 1, "resolution_m": 1}, {"traversed": 0, "end_cell": 0}, EXACT,
     "the grid scaled with the ray meets the same cells"),
    ("EQ-2.62", {"children": 1}, {"mean": 1}, SIGNED, "a mean"),
    ("EQ-2.63", {"children": 1}, {"max": 1}, POSITIVE, "the largest of values scaled by λ > 0"),
    ("EQ-3.1", {"a": 1, "b": 1, "e": 1}, {"d_px": 1, "signed_d_px": 1}, POSITIVE,
     "a distance; the cross product's sign does not change with λ > 0"),
    ("EQ-3.3", {"m0": 1, "u": 1}, {"E": 1}, POSITIVE, "the foot of a perpendicular, with the line through λm0"),
    ("EQ-3.3", {"n": 1}, {"E": 0}, SIGNED, "n·(n·(u − m0))/n² does not depend on n's length or sign"),
    ("EQ-4.4", {"points_m": 1}, {"centroid_m": 1}, SIGNED, "a mean"),
    ("EQ-4.5", {"points_m": 1}, {"centred_m": 1}, SIGNED, "differences from the mean"),
    ("EQ-4.6", {"points_m": 1}, {"scatter_m2": 2}, SIGNED, "a sum of outer products"),
    ("EQ-4.8", {"points_m": 1}, {"variance_m2": 2, "printed_m2": 2}, SIGNED, "a mean of squared distances"),
    ("EQ-4.9", {"variance_m2": 2, "sigma_l_m": 1}, {"sigma_e_m": 1}, POSITIVE, "max(σ_l, √Var)"),
    ("EQ-4.11", {"kl_m": 1, "kp_m": 1}, {"eta_d": 0}, POSITIVE, "η_l·min(1, |kl|/|kp|) holds a ratio of lengths"),
    ("EQ-4.11", {"eta_l": 1}, {"eta_d": 1}, POSITIVE, "linear in η_l"),
    ("EQ-4.12", {"z_a_m": 1, "z_b_m": 1}, {"a_m": 0}, POSITIVE, "b·Z_a/Z_b holds a ratio of ranges"),
    ("EQ-4.12", {"b_m": 1}, {"a_m": 1}, POSITIVE, "linear in b"),
    ("EQ-4.13", {"f_px": 1}, {"pixels_per_m": 1}, POSITIVE, "f/Z"),
    ("EQ-4.13", {"z_m": 1}, {"pixels_per_m": -1}, POSITIVE, "f/Z"),
    ("EQ-4.14", {"z_m": 1, "z_min_m": 1}, {"eta_z": 0}, POSITIVE, "η_l·min(1, Z_min/Z) holds a ratio of ranges"),
    ("EQ-4.14", {"eta_l": 1}, {"eta_z": 1}, POSITIVE, "linear in η_l"),
    ("EQ-4.16", {"n_hi": 1, "n_fa": 1, "n_tr": 1, "n": 1}, {"value": 0}, COUNTS, "a difference of two rates"),
    ("ALG-cell-plane-cut", {"plane_normal": 1}, {"cut": 0}, SIGNED, "|n·(c − m)| ≤ (d/2)·‖n‖₁ is homogeneous in n"),
    ("ALG-cell-plane-cut", {"centre": 1, "edge_m": 1, "plane_point": 1}, {"cut": 0}, EXACT,
     "both sides scale with the lengths"),
    ("ALG-validation-trees", {"plane_normal": 1}, {"count": 0, "centres_m": 0}, SIGNED,
     "the plane and so its cells do not depend on the normal's length or sign"),
]


def scaled(value, factor):
    if isinstance(value, bool) or isinstance(value, str):
        return value
    if isinstance(value, int) and float(factor).is_integer():
        return value * int(factor)
    if isinstance(value, (int, float)):
        return value * factor
    if isinstance(value, list):
        return [scaled(inner, factor) for inner in value]
    if isinstance(value, dict):
        return {key: scaled(inner, factor) for key, inner in value.items()}
    return value


def numbers(value):
    if isinstance(value, bool) or isinstance(value, str):
        return
    if isinstance(value, (int, float)):
        yield float(value)
    elif isinstance(value, list):
        for inner in value:
            yield from numbers(inner)


def all_numbers(value):
    if isinstance(value, dict):
        for inner in value.values():
            yield from all_numbers(inner)
    else:
        yield from numbers(value)


def disagreement(base, got, factor):
    """None when got is factor times base (elementwise, within 1e-12 of the array's scale), else why."""
    wanted = scaled(base, factor) if factor != 1 else base
    if isinstance(base, (bool, str)) or (isinstance(base, int) and factor == 1 and not isinstance(got, float)):
        return None if got == wanted else f"{got!r} instead of {wanted!r}"
    flat_wanted, flat_got = list(numbers(wanted)), list(numbers(got))
    if len(flat_wanted) != len(flat_got):
        return f"{len(flat_got)} numbers instead of {len(flat_wanted)}"
    scale = max([abs(x) for x in flat_wanted] + [0.0])
    for w, g in zip(flat_wanted, flat_got):
        if not abs(w - g) <= 1e-12 * scale:
            return f"{g!r} instead of {w!r}"
    return None


def output_disagreement(base, got, key, factor):
    """As disagreement, for an output that an answer may leave out (q_px of a point behind the camera)."""
    if key not in base or key not in got:
        return None if (key in base) == (key in got) else f"{'absent' if key in base else 'present'}, unlike unscaled"
    return disagreement(base[key], got[key], factor)


def evaluated(fovx, id_, inputs):
    run = subprocess.run([fovx, "eval", "--jsonl", id_], input="".join(json.dumps(x) + "\n" for x in inputs),
                         capture_output=True, text=True, timeout=600)
    answers = [json.loads(line) for line in run.stdout.splitlines()]
    return answers, run.stderr.strip()


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    vectors = value_vectors(root)
    counts = {"cases": 0, "as the law says": 0, "not as the law says": 0,
              "skipped: a scaled input leaves the normal doubles": 0}
    for id_, scaled_inputs, outputs, factors, why in LAWS:
        bases = vectors[id_]
        runs = list(bases)
        cases = []
        for factor in factors:
            for base, inputs in enumerate(bases):
                changed = {key: scaled(value, factor ** scaled_inputs[key]) if key in scaled_inputs else value
                           for key, value in inputs.items()}
                if all(x == 0 or sys.float_info.min <= abs(x) <= sys.float_info.max for x in all_numbers(changed)):
                    cases.append((factor, base))
                    runs.append(changed)
                else:
                    counts["skipped: a scaled input leaves the normal doubles"] += 1
        answers, error = evaluated(fovx, id_, runs)
        for index, (factor, base) in enumerate(cases):
            counts["cases"] += 1
            if len(bases) + index >= len(answers):
                problem = f"not evaluated: {error}"
            else:
                got = answers[len(bases) + index]
                problems = [f"{key}: {d}" for key, m in outputs.items()
                            if (d := output_disagreement(answers[base], got, key, factor ** m if m else 1))]
                problem = "; ".join(problems)
            if problem:
                counts["not as the law says"] += 1
                print(f"{id_} {sorted(scaled_inputs)} × λ = {factor!r}, vector {base + 1} ({why}): {problem}"[:400])
            else:
                counts["as the law says"] += 1
    print(f"{len(LAWS)} laws: " + ", ".join(f"{n} {what}" for what, n in counts.items()), flush=True)
    return 1 if counts["not as the law says"] else 0


if __name__ == "__main__":
    sys.exit(main())
