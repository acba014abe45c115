#!/usr/bin/python3
"""Conformance vectors for spec/3.2-free-marking.md: EQ-3.4 (Andert's rule) and EQ-3.5 (the automaton).

Computed independently of fovx: EQ-3.4 by hand; EQ-3.5 by a separate transcription of the spec's
transition table into Python data (a list of rows, searched for the first row whose state, input and
condition match), run over hand-picked rays (Fig. 3.13's grazing and staircase cases) and random ones.

Run from the repository root:  /usr/bin/python3 tools/vectors/freemarking_3_2.py > fixtures/vectors/3.2-free-marking.jsonl
Deterministic: fixed seed.
"""
import random

from vectorfile import VectorFile

SEED = 20261213
vectors = VectorFile()
EXACT = {"abs": 0, "why": "booleans, a choice between two given numbers"}

# EQ-3.4 by hand.
for known, current, measured, p in [(False, 0.0, 0.4, 0.4), (True, 0.3, 0.4, 0.4), (True, 0.8, 0.4, 0.8),
                                    (True, 0.4, 0.4, 0.4)]:
    vectors.emit("EQ-3.4", {"known": known, "current": current, "measured": measured}, {"p": p}, EXACT)
vectors.emit("EQ-3.4", {"known": True, "current": 0.5, "measured": 1.5}, error="measured")
# Probabilities in (0, 1), ends excluded: a certain cell has infinite log-odds.
vectors.emit("EQ-3.4", {"known": False, "current": 0.5, "measured": 0.0}, error="measured")
vectors.emit("EQ-3.4", {"known": True, "current": 1.0, "measured": 0.7}, error="current")

# EQ-3.5: the rows of the table in spec/3.2-free-marking.md, (state, input, condition, next, counters, action).
ROWS = [
    ("q0", "F", lambda i, j, tf, to: True, "q0", lambda i, j: (i, j), "apply"),
    ("q0", "O", lambda i, j, tf, to: 1 <= to, "q1", lambda i, j: (0, 1), "hold"),
    ("q0", "O", lambda i, j, tf, to: 1 > to, "q4", lambda i, j: (i, j), "apply"),
    ("q0", "E", lambda i, j, tf, to: True, "q3", lambda i, j: (i, j), "apply"),
    ("q1", "O", lambda i, j, tf, to: j + 1 <= to, "q1", lambda i, j: (i, j + 1), "hold"),
    ("q1", "O", lambda i, j, tf, to: j + 1 > to, "q4", lambda i, j: (i, j), "flush"),
    ("q1", "F", lambda i, j, tf, to: 1 <= tf, "q2", lambda i, j: (1, j), "hold"),
    ("q1", "F", lambda i, j, tf, to: 1 > tf, "q4", lambda i, j: (i, j), "flush"),
    ("q1", "E", lambda i, j, tf, to: True, "q3", lambda i, j: (i, j), "drop"),
    ("q2", "F", lambda i, j, tf, to: i + 1 <= tf, "q2", lambda i, j: (i + 1, j), "hold"),
    ("q2", "F", lambda i, j, tf, to: i + 1 > tf, "q4", lambda i, j: (i, j), "flush"),
    ("q2", "O", lambda i, j, tf, to: 1 <= to, "q1", lambda i, j: (0, 1), "hold"),
    ("q2", "E", lambda i, j, tf, to: True, "q3", lambda i, j: (i, j), "drop"),
]


def automaton(symbols, th_free, th_occ):
    state, i, j, held = "q0", 0, 0, []
    applied = [False] * len(symbols)
    for k, s in enumerate(symbols):
        if state == "q4":
            applied[k] = True
            continue
        row = next(r for r in ROWS if r[0] == state and r[1] == s and r[2](i, j, th_free, th_occ))
        state, (i, j), action = row[3], row[4](i, j), row[5]
        if action == "hold":
            held.append(k)
            continue
        if action == "flush":
            for h in held:
                applied[h] = True
        held = []
        applied[k] = True
    for h in held:  # a ray without an end cell protects nothing
        applied[h] = True
    return applied, state


def emit_ray(symbols, th_free, th_occ, note=None):
    applied, state = automaton(symbols, th_free, th_occ)
    vectors.emit("EQ-3.5", {"symbols": symbols, "th_free": th_free, "th_occ": th_occ},
                 {"applied": applied, "final_state": state}, EXACT, note=note)


emit_ray("FFFOE", 1, 1, "Fig. 3.13 p1: one occupied cell before the measured one is protected")
emit_ray("FFOOE", 1, 1, "two occupied cells in a row exceed th_occ = 1")
emit_ray("FOFOFE", 1, 1, "Fig. 3.13 p0: a staircase")
emit_ray("FOFFOE", 2, 8, "C(4)")
emit_ray("FOF", 4, 4, "no end cell: nothing is protected")
emit_ray("FFOE", 0, 0, "zero tolerances: plain insertion")
rng = random.Random(SEED)
for _ in range(24):
    ray = "F" * rng.randint(0, 4) + "".join(rng.choice("FO") for _ in range(rng.randint(0, 10)))
    if rng.random() < 0.8:
        ray += "E"
    emit_ray(ray, rng.randint(0, 4), rng.randint(0, 8))
vectors.emit("EQ-3.5", {"symbols": "FOE", "th_free": -1, "th_occ": 1}, error="th_free")
vectors.emit("EQ-3.5", {"symbols": "FEF", "th_free": 1, "th_occ": 1}, error="symbols")

vectors.write({
    "source": "computed independently of fovx by tools/vectors/freemarking_3_2.py: EQ-3.4 by hand, EQ-3.5 by a "
              "separate Python transcription of the transition table of spec/3.2-free-marking.md",
    "generator": "tools/vectors/freemarking_3_2.py", "seed": SEED, "spec": "spec/3.2-free-marking.md"})
