#!/usr/bin/env python3
"""The interval-end sweep: both ends of every interval the spec states for a scalar input of a
`fovx eval` ID, open or closed as the spec states it.

DOMAINS below is written from the spec's text (each row names the spec file whose table or sentence
states the interval), not from the code. For each finite end of each row, three values of the input,
the other inputs kept as in the ID's first value vector of fixtures/vectors/:
  - the end itself: accepted with finite outputs when the end is closed, rejected naming the input when
    it is open;
  - the nearest number outside the interval (the next double, or the next integer for integer inputs):
    rejected naming the input;
  - the nearest number inside: accepted with finite outputs. Where that is the smallest subnormal
    above an open 0, a result that overflows a double (π w0²/λ for w0 = 5e-324) may be rejected
    instead, naming the input as tools/sweeps/extreme_inputs.py requires; such cases are counted apart.
"Naming the input" is what tools/sweeps/extreme_inputs.py counts as its own name or a relation naming it.
An end may depend on another input (t_detect_s ≥ t_transmit_s): it is then a function of the inputs.
Prints every case that does not behave as stated and the counts; exits 1 when there is one (the ctest
interval_sweep). Usage: tools/sweeps/interval_ends.py build/release/src/fovx [ROOT]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from extreme_inputs import outcomes  # noqa: E402
from nonfinite_inputs import first_value_vectors  # noqa: E402

INF = math.inf
PI = math.pi


def eta_max(inputs):
    """EQ-2.26's largest admissible η_l, (1 − p_unknown)·σ_l·√(2π)."""
    return (1 - inputs["p_unknown"]) * inputs["sigma_m"] * math.sqrt(2 * PI)


def inverse_model(id_):
    """The inverse sensor model's intervals (spec/2.3-sensors.md, ALG-beam-model's parameter list and
    EQ-2.26): 0 < p_free < p_unknown < 1, σ_l > 0, 0 ≤ η_l ≤ η_max."""
    return [
        (id_, "p_free", 0, False, lambda x: x["p_unknown"], False, "real", "2.3-sensors"),
        (id_, "p_unknown", lambda x: x["p_free"], False, lambda x: 1 - x["eta"] / (x["sigma_m"] * math.sqrt(2 * PI)), True,
         "real", "2.3-sensors (EQ-2.26: p_unknown ≤ 1 − η_l/(σ_l√(2π)) < 1)"),
        (id_, "sigma_m", lambda x: x["eta"] / ((1 - x["p_unknown"]) * math.sqrt(2 * PI)), True, INF, False,
         "real", "2.3-sensors (EQ-2.26: σ_l ≥ η_l/((1 − p_unknown)√(2π)))"),
        (id_, "eta", 0, True, eta_max, True, "real", "2.3-sensors"),
    ]


def cells_of(inputs, key, stride):
    """The cells of a flat list of points (stride 3) or of points with a log-odds (stride 4), by OctoMap's
    key rule ⌊p/d⌋ per axis."""
    flat, d = inputs[key], inputs["resolution_m"]
    return {tuple(math.floor(v / d) for v in flat[i:i + 3]) for i in range(0, len(flat), stride)}


def height_holding(cells):
    """The smallest tree height h ≥ 1 whose 8^h leaves hold that many cells."""
    return max(1, math.ceil(math.log(max(cells, 1), 8) - 1e-12))


def smallest_table_height(inputs):
    """ALG-contingency-table: the volume of 8^h leaves holds every cell either tree knows."""
    return height_holding(len(cells_of(inputs, "test_cells", 4) | cells_of(inputs, "signal_cells", 4)))


def smallest_curves_height(inputs):
    """ALG-detection-curves: the volume holds the occupied cells of every set it counts."""
    return height_holding(max(len(cells_of(inputs, key, 3)) for key in ("laser_cells", "fused_cells", "ot_s_cells", "ot_g_cells")))


# (ID, input, lower end, lower closed, upper end, upper closed, "real" or "int", where the spec states it)
DOMAINS = [
    ("ALG-attitude-body-rates", "dt_s", 0, True, INF, False, "real", "2.2-frames"),
    ("EQ-2.13", "t_s", lambda x: x["t_nav_s"], True, INF, False, "real", "2.2-frames"),
    ("EQ-2.14", "waist_radius_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.14", "wavelength_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.14", "range_m", 0, True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.15", "divergence_full_angle_rad", 0, False, PI, False, "real", "2.3-sensors"),
    ("EQ-2.15", "range_m", 0, True, INF, False, "real", "2.3-sensors"),
    ("ALG-far-field-range", "waist_radius_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("ALG-far-field-range", "wavelength_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("ALG-far-field-range", "relative_tolerance", 0, False, 1, False, "real", "2.3-sensors"),
    ("EQ-2.21", "beam_diameter_m", 0, True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.16", "t_detect_s", lambda x: x["t_transmit_s"], True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.17", "time_of_flight_s", 0, True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.18", "scale", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.18", "remission", 0, True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.18", "range_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.18", "incidence_rad", 0, True, PI / 2, True, "real", "2.3-sensors"),
    ("EQ-2.19", "range_m", 0, True, INF, False, "real", "2.3-sensors"),
    ("EQ-2.19", "polar_rad", 0, True, PI, True, "real", "2.3-sensors"),
    ("ALG-line-scanner-point", "beam_angle_rad", -PI, True, PI, True, "real", "2.3-sensors"),
    ("ALG-beam-model", "z_max_m", lambda x: max(x["z_m"], x["z_exp_m"]), True, INF, False, "real",
     "2.3-sensors (Z_max > 0 and readings 0 ≤ Z ≤ Z_max)"),
    ("ALG-beam-model", "sigma_hit_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("ALG-beam-model", "lambda_short_per_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("ALG-beam-model", "z_m", 0, True, lambda x: x["z_max_m"], True, "real", "2.3-sensors (readings in [0, Z_max])"),
    ("ALG-beam-model", "z_exp_m", 0, False, lambda x: x["z_max_m"], True, "real", "2.3-sensors"),
    ("EQ-2.22", "z_m", 0, True, lambda x: x["z_max_m"], True, "real", "2.3-sensors (Z ∈ [0, Z_max])"),
    ("EQ-2.23", "z_m", 0, True, lambda x: x["z_max_m"], True, "real", "2.3-sensors (Z ∈ [0, Z_max])"),
    ("EQ-2.23", "z_p_m", 0, True, INF, False, "real", "2.3-sensors (Z_p ≥ 0; beyond Z_max is EQ-2.27)"),
    ("EQ-2.22", "z_p_m", 0, True, lambda x: x["z_max_m"], True, "real", "2.3-sensors (a hit Z_p ≤ Z_max)"),
    *inverse_model("EQ-2.23"),
    *inverse_model("EQ-2.24"),
    *inverse_model("EQ-2.25"),
    ("EQ-2.26", "sigma_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.26", "p_unknown", 0, False, lambda x: x["peak_probability"], True, "real",
     "2.3-sensors (p_unknown < 1, the peak in [p_unknown, 1])"),
    ("EQ-2.29", "camera_constant_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.29", "pixel_pitch_x_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.29", "pixel_pitch_y_m", 0, False, INF, False, "real", "2.3-sensors"),
    ("EQ-2.29", "axis_angle_rad", 0, False, PI, False, "real", "2.3-sensors"),
    ("EQ-2.36", "r0_px", 0, True, INF, False, "real", "2.3-sensors"),
    ("ALG-pyramid-camera", "level", 0, True, INF, False, "int", "2.3-sensors"),
    ("EQ-2.41", "u", 0, True, lambda x: len(x["image"][0]) - 1, True, "int", "2.4-segmentation (inside the image)"),
    ("EQ-2.41", "v", 0, True, lambda x: len(x["image"]) - 1, True, "int", "2.4-segmentation (inside the image)"),
    ("EQ-2.43", "u", 0, False, lambda x: len(x["f"]) - 1, False, "int", "2.4-segmentation (0 < u < n − 1)"),
    ("EQ-2.46", "sigma_px", 0, False, INF, False, "real", "2.4-segmentation"),
    ("EQ-2.46", "radius_px", 0, True, 100, True, "int", "2.4-segmentation"),
    ("EQ-2.51", "low", 0, True, lambda x: x["high"], True, "real", "2.4-segmentation"),
    ("EQ-2.51", "high", lambda x: x["low"], True, INF, False, "real", "2.4-segmentation"),
    ("ALG-canny", "low", 0, True, lambda x: x["high"], True, "real", "2.4-segmentation"),
    ("ALG-canny", "high", lambda x: x["low"], True, INF, False, "real", "2.4-segmentation"),
    ("EQ-2.54", "d_m", 0, False, INF, False, "real", "2.5-occupancy"),
    ("EQ-2.55", "d_m", 0, False, INF, False, "real", "2.5-occupancy (EQ-2.54's)"),
    ("ALG-octomap-key", "resolution_m", 0, False, INF, False, "real", "2.5-occupancy"),
    ("ALG-ray-traversal", "resolution_m", 0, False, INF, False, "real", "2.5-occupancy"),
    ("EQ-2.59", "p_m", 0, True, 1, True, "real", "2.5-occupancy (a probability, EQ-2.57)"),
    ("EQ-2.57", "p_m", 0, True, 1, True, "real", "2.5-occupancy"),
    ("EQ-2.58", "p_m", 0, False, 1, False, "real", "2.5-occupancy"),
    ("EQ-2.60", "p_previous", 0, False, 1, False, "real", "2.5-occupancy"),
    ("EQ-2.60", "p_measurement", 0, False, 1, False, "real", "2.5-occupancy"),
    ("EQ-2.60", "p_prior", 0, False, 1, False, "real", "2.5-occupancy"),
    ("EQ-3.4", "measured", 0, False, 1, False, "real", "3.2-free-marking"),
    ("EQ-3.5", "th_free", 0, True, INF, False, "int", "3.2-free-marking"),
    ("EQ-3.5", "th_occ", 0, True, INF, False, "int", "3.2-free-marking"),
    ("EQ-3.6", "height", 0, True, 19, True, "int", "3.2-free-marking (8^(h+1) ≤ 2^62)"),
    ("EQ-3.6", "children_per_node", 2, True, 49, True, "int", "3.2-free-marking (N^11 ≤ 2^62 at h = 10)"),
    ("ALG-laser-buffer", "scans", 1, True, INF, False, "int", "4.3-preprocessing"),
    ("EQ-4.9", "variance_m2", 0, True, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.9", "sigma_l_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.11", "kl_m", 0, True, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.11", "kp_m", 0, True, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.12", "z_a_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.12", "z_b_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.13", "f_px", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.13", "z_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.14", "z_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("EQ-4.14", "z_min_m", 0, False, INF, False, "real", "4.5-competitive-fusion"),
    ("ALG-fused-significance", "eta_d", 0, True, lambda x: x["eta_l"], True, "real", "4.5-competitive-fusion"),
    ("ALG-fused-significance", "eta_z", 0, True, lambda x: x["eta_l"], True, "real", "4.5-competitive-fusion"),
    ("ALG-edge-pixel", "width_px", 1, True, INF, False, "int", "4.3-preprocessing"),
    ("ALG-edge-pixel", "height_px", 1, True, INF, False, "int", "4.3-preprocessing"),
    ("ALG-pseudo-measurements", "divergence_full_angle_rad", 0, False, PI, False, "real", "4.4-cooperative-fusion"),
    ("ALG-pseudo-measurements", "focal_length_px", 0, False, INF, False, "real", "4.4-cooperative-fusion"),
    ("ALG-pseudo-measurements", "width_px", 1, True, 65536, True, "int", "4.4-cooperative-fusion"),
    ("ALG-pseudo-measurements", "height_px", 1, True, INF, False, "int", "4.4-cooperative-fusion"),
    ("EQ-4.3", "max_distance_px", 0, True, INF, False, "real", "4.4-cooperative-fusion"),
    ("ALG-trapezoids", "max_distance_px", 0, True, INF, False, "real", "4.4-cooperative-fusion (EQ-4.3's)"),
    ("ALG-plane-conditions", "sigma_l_m", 0, False, INF, False, "real", "4.4-cooperative-fusion"),
    ("ALG-plane-conditions", "min_points", 3, True, INF, False, "int", "4.4-cooperative-fusion"),
    ("ALG-plane-conditions", "spread_factor", 0, False, INF, False, "real", "4.4-cooperative-fusion"),
    ("ALG-polygon-backprojection", "grazing_angle_rad", 0, True, PI / 2, True, "real", "4.4-cooperative-fusion"),
    ("ALG-polygon-backprojection", "max_range_m", 0, False, INF, True, "real", "4.4-cooperative-fusion (∞: Table 4.2)"),
    ("ALG-approximated-points", "grazing_angle_rad", 0, True, PI / 2, True, "real",
     "4.4-cooperative-fusion (ALG-polygon-backprojection's θ_graze)"),
    ("ALG-approximated-points", "max_range_m", 0, False, INF, True, "real",
     "4.4-cooperative-fusion (ALG-polygon-backprojection's Z_max,F)"),
    ("ALG-plane-merging", "min_points", 3, True, INF, False, "int", "4.4-cooperative-fusion (ALG-plane-conditions')"),
    ("ALG-plane-merging", "spread_factor", 0, False, INF, False, "real", "4.4-cooperative-fusion (ALG-plane-conditions')"),
    ("EQ-4.10", "sigma_e_m", lambda x: x["sigma_m"], True, INF, False, "real", "4.5-competitive-fusion (σ_E ≥ σ_l)"),
    ("EQ-4.10", "z_m", 0, True, lambda x: x["z_max_f_m"], True, "real", "4.5-competitive-fusion (Z ∈ [0, Z_max,F])"),
    ("ALG-cell-plane-cut", "edge_m", 0, False, INF, False, "real", "4.6-validation"),
    ("ALG-ground-plane", "total_hits", lambda x: len(x["ground_hits_o_m"]) // 3, True, INF, False, "int",
     "4.6-validation (at least the ground hits)"),
    ("ALG-contingency-table", "tree_height", smallest_table_height, True, 16, True, "int",
     "4.6-validation (1 ≤ h ≤ 16, 8^h at least the cells the trees know)"),
    ("ALG-contingency-table", "resolution_m", 1e-4, True, 1e4, True, "real", "4.6-validation"),
    ("ALG-detection-curves", "resolution_m", 1e-4, True, 1e4, True, "real", "4.6-validation"),
    ("ALG-detection-curves", "tree_height", smallest_curves_height, True, 16, True, "int",
     "4.6-validation (1 ≤ h ≤ 16, 8^h at least every set's occupied cells)"),
    ("EQ-4.16", "n_tr", lambda x: max(1, x["n_hi"]), True, lambda x: min(x["n"] - 1, x["n"] - x["n_fa"]), True, "int",
     "4.6-validation (1 ≤ n_tr < n, n_hi ≤ n_tr, n_fa ≤ n − n_tr)"),
    ("EQ-4.16", "n_hi", 0, True, lambda x: x["n_tr"], True, "int", "4.6-validation"),
    ("EQ-4.16", "n_fa", 0, True, lambda x: x["n"] - x["n_tr"], True, "int", "4.6-validation"),
]


def next_value(value, direction, kind):
    """The nearest representable input beyond value in the given direction (±1)."""
    return value + direction if kind == "int" else math.nextafter(value, direction * INF)


def cases(row, inputs):
    """(value, wanted) for both ends of a row: wanted is True for accepted, False for rejected."""
    _, key, low, low_closed, high, high_closed, kind, _ = row
    for end, closed, inward in ((low, low_closed, 1), (high, high_closed, -1)):
        end = end(inputs) if callable(end) else end
        if math.isinf(end):
            continue
        if kind == "int":
            end = int(end)
        yield end, closed
        yield next_value(end, -inward, kind), False
        yield next_value(end, inward, kind), True


def main():
    fovx = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "..")
    vectors = first_value_vectors(root)
    counts = {"cases": 0, "as stated": 0, "inside, a subnormal whose result overflows, rejected naming it": 0,
              "not as stated": 0}
    for row in DOMAINS:
        id_, key = row[0], row[1]
        inputs = vectors[id_]
        ends = list(cases(row, inputs))
        for (value, wanted), (kind, detail) in zip(ends, outcomes(fovx, id_, inputs, [((key,), value) for value, _ in ends])):
            accepted = kind == "accepted, outputs finite"
            named = kind in ("rejected under its own name", "rejected under a relation that names it")
            counts["cases"] += 1
            if (wanted and accepted) or (not wanted and named):
                counts["as stated"] += 1
            elif wanted and named and 0 < abs(value) < sys.float_info.min:
                counts["inside, a subnormal whose result overflows, rejected naming it"] += 1
            else:
                counts["not as stated"] += 1
                want = "accepted" if wanted else "rejected naming it"
                print(f"{id_} {key} = {value!r} ({row[7]}): wanted {want}, got {kind} {detail}")
    print(f"{len(DOMAINS)} intervals: " + ", ".join(f"{n} {what}" for what, n in counts.items()), flush=True)
    return 1 if counts["not as stated"] else 0


if __name__ == "__main__":
    sys.exit(main())
