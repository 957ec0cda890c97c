#!/usr/bin/env python3
"""Mean against mean: a LIGGGHTS seed ensemble (bench/liggghts/ensemble OUT) against packbed runs.

    ensemble_summary.py LIGGGHTS_OUT PACKBED_RUN [PACKBED_RUN ...]

LIGGGHTS_OUT holds s<seed>/analysis/report.json; each PACKBED_RUN is a directory with report.json
(`packbed --method dem --out DIR`). Prints both ensembles' bulk mean ± sample sd, the difference with
its standard error, and per cell the difference of the means for cells holding at least 200 spheres
in the analysed bed (spheres estimated as the cell's solid volume over the mean sphere volume)."""
import glob
import json
import math
import os
import statistics
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def mean_sphere_volume(scene):
    sizes = scene["particles"]["sizes"]
    mass_basis = scene["particles"]["basis"] == "mass"
    # number fractions: mass fractions over d^3, normalised
    weights = [s["fraction"] / s["diameter"] ** 3 if mass_basis else s["fraction"] for s in sizes]
    total = sum(weights)
    return sum(w / total * math.pi / 6 * s["diameter"] ** 3 for w, s in zip(weights, sizes))


def summary(reports):
    bulk = [r["porosity"]["bulk"]["mean"] for r in reports]
    cells = {}
    for r in reports:
        v = mean_sphere_volume(r["scene"])
        for c in r["porosity"]["cells"]:
            entry = cells.setdefault(c["name"], {"values": [], "spheres": []})
            entry["values"].append(c["porosity"])
            entry["spheres"].append(c["solid_volume"] / v)
    return bulk, cells


def stats(values):
    m = statistics.mean(values)
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return m, sd, sd / math.sqrt(len(values))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    lig = [load(p) for p in sorted(glob.glob(os.path.join(sys.argv[1], "s*", "analysis", "report.json")))]
    pb = [load(os.path.join(d, "report.json")) for d in sys.argv[2:]]
    if not lig:
        sys.exit("no LIGGGHTS analyses in " + sys.argv[1])
    lb, lc = summary(lig)
    pbb, pc = summary(pb)
    lm, lsd, lse = stats(lb)
    pm, psd, pse = stats(pbb)
    print(f"LIGGGHTS {len(lb)} seeds: {lm:.4f} ± {lsd:.4f} (values {', '.join(f'{x:.4f}' for x in lb)})")
    print(f"packbed  {len(pbb)} seeds: {pm:.4f} ± {psd:.4f} (values {', '.join(f'{x:.4f}' for x in pbb)})")
    print(f"LIGGGHTS - packbed: {lm - pm:+.4f} ± {math.hypot(lse, pse):.4f} (standard error of the difference)")
    worst = 0.0
    for name, l in lc.items():
        p = pc.get(name)
        if not p:
            continue
        spheres = min(statistics.mean(l["spheres"]), statistics.mean(p["spheres"]))
        lcm, _, lcse = stats(l["values"])
        pcm, _, pcse = stats(p["values"])
        flag = "" if spheres >= 200 else "  (fewer than 200 spheres: not judged)"
        if spheres >= 200:
            worst = max(worst, abs(lcm - pcm))
        print(f"  {name:>12}: {lcm:.4f} vs {pcm:.4f}  {lcm - pcm:+.4f} ± {math.hypot(lcse, pcse):.4f}  "
              f"~{spheres:.0f} spheres{flag}")
    print(f"largest per-cell difference over cells with >= 200 spheres: {worst:.4f}")


if __name__ == "__main__":
    main()
