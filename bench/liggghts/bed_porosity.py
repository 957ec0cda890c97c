#!/usr/bin/env python3
"""Bulk porosity of a bed in the 45 mm bench cylinder, full diameter, z = 10..40 mm, from the exact
solid volume of each sphere between the two planes. Reads LIGGGHTS dumps (ITEM: ATOMS ... x y z radius)
and packbed CSVs (x,y,z,radius). Used by `compare` and `seed_spread`; run alone: bed_porosity.py FILE..."""
import math
import sys


def porosity(spheres, radius=0.0225, z1=0.010, z2=0.040):
    solid = 0.0
    for x, y, z, r in spheres:
        u1, u2 = max(z1 - z, -r), min(z2 - z, r)
        if u2 > u1:
            solid += math.pi * (r * r * (u2 - u1) - (u2 ** 3 - u1 ** 3) / 3)
    return 1 - solid / (math.pi * radius ** 2 * (z2 - z1))


def read_dump(path):
    rows, cols = [], None
    for line in open(path):
        if line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            continue
        if line.startswith("ITEM:"):
            cols = None
            continue
        if cols and line.strip():
            v = dict(zip(cols, line.split()))
            rows.append((float(v["x"]), float(v["y"]), float(v["z"]), float(v["radius"])))
    return rows


def read_csv(path):
    return [tuple(map(float, l.split(","))) for l in open(path).read().splitlines()[1:]]


def read_bed(path):
    return read_csv(path) if path.endswith(".csv") else read_dump(path)


if __name__ == "__main__":
    for path in sys.argv[1:]:
        bed = read_bed(path)
        print(f"{path}: {len(bed)} spheres, bulk porosity z = 10..40 mm {porosity(bed):.4f}")
