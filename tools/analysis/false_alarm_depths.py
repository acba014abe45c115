#!/usr/bin/python3
"""Where a validation's false alarms lie: the occupied cells of OT_F that OT_S does not hold, by their
height against the true ground of the dataset's scene (docs/validation.md, "Where the false alarms lie").

Usage: false_alarm_depths.py VALIDATION_DIR DATASET_DIR

Reads OT_F.bt and OT_S.bt (OctoMap's binary format: per inner node two bytes, two bits a child in the
order 0-7, the lower bit first: (0, 1) occupied leaf, (1, 0) free leaf, (1, 1) inner node, (0, 0)
unknown) and truth/scene.json's ground, and prints the counts in the cell layer of the true ground, above
it, and under it by how many cells.
"""
import json
import math
import sys
from collections import Counter

TREE_DEPTH = 16
TREE_MAX_KEY = 1 << (TREE_DEPTH - 1)


def occupied_keys(path):
    """The keys (x, y, z at full depth) of every occupied cell, pruned blocks expanded."""
    with open(path, "rb") as f:
        resolution = None
        while True:
            line = f.readline()
            if not line:
                sys.exit(f"{path}: no 'data' line: not an OctoMap binary tree")
            words = line.decode("ascii", "replace").split()
            if words and words[0] == "res":
                resolution = float(words[1])
            if words and words[0] == "data":
                break
        data = f.read()
    keys = []
    position = 0

    def expand(key, depth):
        half = 1 << (TREE_DEPTH - depth)  # the block's side in cells
        low = [k - half // 2 if half > 1 else k for k in key]
        for dx in range(half):
            for dy in range(half):
                for dz in range(half):
                    keys.append((low[0] + dx, low[1] + dy, low[2] + dz))

    def child_key(key, depth, i):
        offset = TREE_MAX_KEY >> (depth + 1)
        return tuple(key[a] + offset if (i >> a) & 1 else key[a] - offset - (0 if offset else 1) for a in range(3))

    def read(key, depth):
        nonlocal position
        bits = data[position] | (data[position + 1] << 8)
        position += 2
        inner = []
        for i in range(8):
            state = (bits >> (2 * i)) & 3
            k = child_key(key, depth, i)
            if state == 2:  # bit 2i+1 set, bit 2i clear: occupied leaf
                expand(k, depth + 1)
            elif state == 3:
                inner.append(k)
        for k in inner:
            read(k, depth + 1)

    read((TREE_MAX_KEY,) * 3, 0)
    return resolution, keys


def ground_down(scene, north, east):
    grounds = [o for o in scene["objects"] if o["type"] == "ground"]
    g = grounds[0]
    down = g["down_m"]
    for u in g.get("undulations", []):
        k = 2 * math.pi / u["wavelength_m"]
        d = math.radians(u["direction_deg"])
        down += u["amplitude_m"] * math.sin(k * (math.cos(d) * north + math.sin(d) * east) + math.radians(u["phase_deg"]))
    return down


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    validation, dataset = sys.argv[1], sys.argv[2]
    resolution, fused = occupied_keys(f"{validation}/OT_F.bt")
    _, signal = occupied_keys(f"{validation}/OT_S.bt")
    scene = json.load(open(f"{dataset}/truth/scene.json"))
    scene = scene.get("scene", scene)
    false_alarms = set(fused) - set(signal)
    bins = Counter()
    for key in false_alarms:
        north, east, down = ((k - TREE_MAX_KEY + 0.5) * resolution for k in key)
        ground_cell = math.floor(ground_down(scene, north, east) / resolution)  # down grows downwards
        cells_under = round(down / resolution - 0.5) - ground_cell
        if cells_under == 0:
            bins["0: in the ground's cell layer"] += 1
        elif cells_under < 0:
            bins["1: above the ground's layer"] += 1
        elif cells_under <= 8:
            bins["2: %d cell(s) under it" % cells_under] += 1
        else:
            bins["3: more than 8 cells under it"] += 1
    print(f"false alarms (occupied in OT_F, not in OT_S): {len(false_alarms)} of {len(set(fused))} occupied cells")
    for name in sorted(bins):
        print(f"  {name[3:]}: {bins[name]}")


if __name__ == "__main__":
    main()
