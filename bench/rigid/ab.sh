#!/usr/bin/env bash
# Two packbed binaries against each other in one run: the same pour, alternated ROUNDS times on an
# otherwise idle machine (the machine's speed drifts by +-15 % over minutes, so only alternated,
# same-run times compare). Prints each pack time (report.json timing.pack_s), the median ratio
# new / base, and whether the two binaries wrote the same particles.csv.
# usage: bench/rigid/ab.sh BASE_BIN NEW_BIN ROUNDS OUT_DIR packbed-args...
#   e.g. bench/rigid/ab.sh /tmp/packbed_base build/packbed 3 /tmp/ab --method rigid \
#          --scene data/scenes/b_screen.toml --inserts 3 --particles 10000 --seed 1 --threads 2
set -euo pipefail
base=$1 new=$2 rounds=$3 out=$4
shift 4
mkdir -p "$out"
rm -f "$out/base.times" "$out/new.times"  # times of an earlier run in the same folder would mix in
for round in $(seq 1 "$rounds"); do
  for side in base new; do
    bin=$base
    [ "$side" = new ] && bin=$new
    rm -rf "$out/$side"
    # A pour cut short on purpose (rigid.max_time) exits 4 with its report written: time it all the same.
    "$bin" "$@" --out "$out/$side" > "$out/$side.log" 2>&1 || [ -f "$out/$side/report.json" ]
    python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['timing']['pack_s'])" \
      "$out/$side/report.json" >> "$out/$side.times"
  done
done
python3 - "$out" <<'PY'
import statistics, sys
out = sys.argv[1]
t = {s: [float(x) for x in open(f"{out}/{s}.times")] for s in ("base", "new")}
for s in ("base", "new"):
    print(f"{s}: " + " ".join(f"{x:.2f}" for x in t[s]) + f" s (median {statistics.median(t[s]):.2f})")
ratios = [n / b for n, b in zip(t["new"], t["base"])]
print(f"new / base per round: " + " ".join(f"{r:.3f}" for r in ratios) + f" (median {statistics.median(ratios):.3f})")
PY
if cmp -s "$out/base/particles.csv" "$out/new/particles.csv"; then
  echo "particles.csv: identical"
else
  echo "particles.csv: different"
fi
