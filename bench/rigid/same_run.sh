#!/usr/bin/env bash
# Speed of rigid against dem in one run: the same scene, seed and thread count, one after the other
# on an otherwise idle machine. Prints each pack time (report.json timing.pack_s), the analysis time
# and the ratio dem/rigid.
# usage: bench/rigid/same_run.sh OUT_DIR THREADS packbed-scene-args...
#   e.g. bench/rigid/same_run.sh /tmp/same 2 --scene data/scenes/b_screen.toml --inserts 3 --seed 1
set -euo pipefail
out=$1 threads=$2
shift 2
bin=${PACKBED:-build/packbed}
mkdir -p "$out"
for method in rigid dem; do
  rm -rf "$out/$method"
  "$bin" --method "$method" "$@" --threads "$threads" --out "$out/$method" > "$out/$method.log" 2>&1 || true
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
t = {}
for m in ("rigid", "dem"):
    r = json.load(open(f"{out}/{m}/report.json"))
    t[m] = r["timing"]["pack_s"]
    print(f"{m}: pack {r['timing']['pack_s']:.1f} s, analysis {r['timing']['analyse_s']:.2f} s, "
          f"bulk {r['porosity']['bulk']['mean']:.4f}, threads {r['threads']}")
print(f"dem / rigid pack time: {t['dem'] / t['rigid']:.2f}")
PY
