#!/usr/bin/env python3
"""Rows for bench/rigid/results/bulk.csv from a folder of runs (one packbed --out folder per run,
named DESIGN_sSEED, as bench/rigid/summarise.py reads them).

usage: bench/rigid/bulk_rows.py LABEL RUNS >> bench/rigid/results/bulk.csv
LABEL names the version in the method column (rigid4, dem, ...).
"""
import glob
import json
import os
import sys


def main():
    label, runs = sys.argv[1], sys.argv[2]
    for path in sorted(glob.glob(os.path.join(runs, "*_s[0-9]*", "report.json"))):
        report = json.load(open(path))
        bulk = report["porosity"]["bulk"]
        run = os.path.basename(os.path.dirname(path))
        print(f"{label},{run},{bulk['mean']:.6f},{bulk['std']:.6f},{report['timing']['pack_s']:.1f}")


if __name__ == "__main__":
    main()
