#!/usr/bin/env bash
# Time per sphere of the rigid pour against bed size: the b_screen bed (3 inserts) with N spheres in
# a container widened by sqrt(N / 20000) and a rain of 100,000 N / 20,000 spheres per second, so the
# bed keeps its height (about 40 mm) and its pour its duration; only the cross-section grows. usage: [PACKBED=binary] [SEED=1] bench/rigid/scaling.sh OUT THREADS N [N ...]
set -euo pipefail
out=$1 threads=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
for n in "$@"; do
  d=$(python3 -c "print(round(0.12 * ($n / 20000) ** 0.5, 5))")
  { cat "$root/data/scenes/b_screen.toml"; printf '\n[dem]\ninsertion_rate = %s\n' "$(( 5 * n ))"; } > "$out/n$n.toml"
  "${PACKBED:-$root/build/packbed}" --method rigid --scene "$out/n$n.toml" --particles "$n" \
    --container-diameter "$d" --seed "${SEED:-1}" --threads "$threads" --out "$out/n$n" > "$out/n$n.log" 2>&1 || true
  python3 - "$out/n$n/report.json" "$n" "$d" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); g = r["rigid"]; t = r["timing"]
print(f"N {sys.argv[2]:>7} D {float(sys.argv[3])*1e3:6.1f} mm  pack {t['pack_s']:7.1f} s  "
      f"{t['pack_s'] / int(sys.argv[2]) * 1e3:6.2f} ms/sphere  analysis {t['analyse_s']:5.2f} s  "
      f"steps {g['steps']}  contacts/step {g['mean_contacts_per_step']:.0f}  sweeps {g['mean_sweeps_per_step']:.1f}  "
      f"awake {g['mean_awake_fraction']:.3f}  bulk {r['porosity']['bulk']['mean']:.4f}  settled {g['settled']}")
PY
  rm -f "$out/n$n/particles.dump" "$out/n$n/particles.vtk"
done
