#!/usr/bin/env bash
# The nine accuracy designs of bench/README.md ("Accuracy and speed") on the b_screen half bed, one
# packbed --out folder per design and seed (OUT/DESIGN_sSEED), one thread per run and two runs at a
# time, as the rows of bench/rigid/results/bulk.csv were measured. Extra arguments go to every run
# (e.g. --wall-friction 0; scene keys through SCENE=). Then: bench/rigid/bulk_rows.py LABEL OUT and
# bench/rigid/summarise.py OUT OTHER_OUT b0 b3 ... to compare with another build's folders.
# usage: bench/rigid/ensemble.sh OUT SEEDS [packbed-args...]   (SEEDS e.g. 1,2,3; PACKBED=binary,
#   SCENE=another scene file in place of data/scenes/b_screen.toml)
set -euo pipefail
out=$1 seeds=$2
shift 2
bin=${PACKBED:-build/packbed}
scene=${SCENE:-data/scenes/b_screen.toml}
mkdir -p "$out"
declare -A design=(
  [b0]="--inserts 0" [b3]="--inserts 3" [b6]="--inserts 6" [g3x8]="--inserts 3 --plates 8"
  [a3]="--inserts 3 --particle-diameter 0.003" [a4]="--inserts 4 --particle-diameter 0.003"
  [a5]="--inserts 5 --particle-diameter 0.003"
  [b3mu05]="--inserts 3 --friction 0.5" [b3mu001]="--inserts 3 --friction 0.01")
for name in b0 b3 b6 g3x8 a3 a4 a5 b3mu05 b3mu001; do
  for seed in ${seeds//,/ }; do
    # No blank at the end of a line: xargs -L would join it to the next.
    echo "$name $seed ${design[$name]}${*:+ $*}"
  done
done | xargs -P 2 -L 1 bash -c 'name=$0 seed=$1; shift; rm -rf "'"$out"'/${name}_s$seed";
  "'"$bin"'" --method rigid --scene "'"$scene"'" "$@" --seed "$seed" --threads 1 \
    --out "'"$out"'/${name}_s$seed" > "'"$out"'/${name}_s$seed.log" 2>&1 || echo "failed: $name seed $seed"'
