#!/usr/bin/env python3
"""The full-size paper beds (40,000 spheres) as one Markdown table.

Usage: bench/paper/full_size.py RUNS
RUNS holds one packbed --out folder per bed and method, named METHOD_BED (dem_b3, rigid_g3x8, ...),
as written by `packbed --method METHOD --preset P --inserts N [--plates M] --threads 1 --out RUNS/METHOD_BED`.
The paper's values (data/reference/inserts_volumeless.csv) are given where it tabulates the bed.
"""
import csv
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "..", "data", "reference", "inserts_volumeless.csv")
BEDS = ["b0", "b3", "b6", "c3", "c6", "g3x8", "g6x16"]


def paper_values():
    values = {}
    with open(REFERENCE) as f:
        for row in csv.DictReader(f):
            for system in "abc":
                values[f"{system}{row['inserts']}"] = (float(row[f"eps_{system}"]), float(row[f"std_{system}"]))
    return values


def main():
    runs = sys.argv[1]
    paper = paper_values()
    print("| bed | method | bulk porosity (5 windows) | paper | settled | largest overlap [r] | pack [s] | analysis [s] |")
    print("|---|---|---:|---:|---|---:|---:|---:|")
    for bed in BEDS:
        for method in ("dem", "rigid"):
            path = os.path.join(runs, f"{method}_{bed}", "report.json")
            if not os.path.exists(path):
                continue
            r = json.load(open(path))
            bulk = r["porosity"]["bulk"]
            stats = r.get(method, {})
            settled = stats.get("settled")
            overlap = stats.get("final_max_overlap_rel", stats.get("max_overlap_rel"))
            ref = paper.get(bed)
            ref_text = f"{ref[0]:.3f} ± {ref[1]:.3f}" if ref else "–"
            overlap_text = f"{overlap:.2g}" if isinstance(overlap, (int, float)) else "–"
            print(f"| {bed} | {method} | {bulk['mean']:.4f} ± {bulk['std']:.4f} | {ref_text} | "
                  f"{'yes' if settled else 'no'} | {overlap_text} | {r['timing']['pack_s']:.0f} | "
                  f"{r['timing']['analyse_s']:.1f} |")


if __name__ == "__main__":
    main()
