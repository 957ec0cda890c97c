#!/usr/bin/env python3
"""Rigid against dem on the same scenes and seeds: bulk porosity (mean, seed sd, standard error of
the difference; a side with one seed borrows the other side's sd), the largest per-cell difference over cells holding >= 200 spheres, the radial profile's
first minimum (position in mean diameters from the outer wall, depth), and pack times.

usage: bench/rigid/summarise.py RIGID_DIR DEM_DIR design [design ...]
Each DIR holds one packbed --out folder per run, named DESIGN_sSEED (report.json, profile.csv).
"""
import csv, glob, json, math, os, statistics, sys


def runs(root, design):
    out = {}
    for path in sorted(glob.glob(os.path.join(root, design + "_s*", "report.json"))):
        seed = int(path.split("_s")[-1].split(os.sep)[0])
        out[seed] = (json.load(open(path)), os.path.dirname(path))
    return out


def first_minimum(folder, d_mean):
    """Position (in mean diameters from the outer wall) and porosity of the profile's first minimum."""
    rows = [(float(a), float(b)) for a, b in list(csv.reader(open(os.path.join(folder, "profile.csv"))))[1:]]
    for k in range(1, len(rows) - 1):
        x, e = rows[k]
        if x > 0.2 * d_mean and e <= rows[k - 1][1] and e <= rows[k + 1][1]:
            return x / d_mean, e
    return float("nan"), float("nan")


def mean_diameter(report):
    return report["porosity"]["bed"]["floor_margin"] / 3  # the bed starts 3 mean diameters up


def sphere_counts(report):
    """Spheres in each cell's analysed span, from its solid volume (mean-diameter spheres)."""
    v_mean = 4 / 3 * math.pi * (mean_diameter(report) / 2) ** 3
    return {c["name"]: c["solid_volume"] / v_mean for c in report["porosity"]["cells"]}


def mean_sd(values):
    m = statistics.mean(values)
    return m, (statistics.stdev(values) if len(values) > 1 else float("nan"))


def main():
    rigid_root, dem_root, designs = sys.argv[1], sys.argv[2], sys.argv[3:]
    print("| design | rigid seeds | rigid | dem seeds | dem | rigid − dem ± s.e. | largest cell diff (≥ 200 spheres) | profile min rigid / dem [d, ε] | rigid pack [s] | dem pack [s] |")
    print("|---|---|---:|---|---:|---:|---:|---:|---:|---:|")
    for design in designs:
        r, d = runs(rigid_root, design), runs(dem_root, design)
        if not r or not d:
            continue
        rb = [rep["porosity"]["bulk"]["mean"] for rep, _ in r.values()]
        db = [rep["porosity"]["bulk"]["mean"] for rep, _ in d.values()]
        (rm, rs), (dm, ds) = mean_sd(rb), mean_sd(db)
        # A side with one seed borrows the other side's seed spread (both pour the same way).
        rs_eff = rs if len(rb) > 1 else ds
        ds_eff = ds if len(db) > 1 else rs
        se = math.sqrt(rs_eff ** 2 / len(rb) + ds_eff ** 2 / len(db)) if len(rb) + len(db) > 2 else float("nan")
        # Per cell: mean over seeds of each method.
        cells_r, cells_d, counts = {}, {}, {}
        for rep, _ in r.values():
            for c in rep["porosity"]["cells"]:
                if c["porosity"] is not None:
                    cells_r.setdefault(c["name"], []).append(c["porosity"])
        for rep, _ in d.values():
            counts.update(sphere_counts(rep))
            for c in rep["porosity"]["cells"]:
                if c["porosity"] is not None:
                    cells_d.setdefault(c["name"], []).append(c["porosity"])
        diffs = [abs(statistics.mean(cells_r[k]) - statistics.mean(cells_d[k])) for k in cells_d if k in cells_r and counts.get(k, 0) >= 200]
        d_mean = mean_diameter(next(iter(d.values()))[0])
        pr = [first_minimum(f, d_mean) for _, f in r.values()]
        pd = [first_minimum(f, d_mean) for _, f in d.values()]
        prof = "%.2f, %.3f / %.2f, %.3f" % (statistics.mean(p[0] for p in pr), statistics.mean(p[1] for p in pr),
                                            statistics.mean(p[0] for p in pd), statistics.mean(p[1] for p in pd))
        rt = statistics.mean(rep["timing"]["pack_s"] for rep, _ in r.values())
        dt = statistics.mean(rep["timing"]["pack_s"] for rep, _ in d.values())
        print("| %s | %s | %.4f ± %.4f | %s | %.4f ± %.4f | %+.4f ± %.4f | %s | %s | %.0f | %.0f |" % (
            design, ",".join(map(str, r)), rm, rs if len(rb) > 1 else 0, ",".join(map(str, d)), dm, ds if len(db) > 1 else 0,
            rm - dm, se, ("%.4f" % max(diffs)) if diffs else "–", prof, rt, dt))


if __name__ == "__main__":
    main()
