#!/usr/bin/env bash
# Reproduces the paper's 22 mm validation table and systems a-c (0-7 volume-less inserts) with packbed,
# side by side with the published values in data/reference/.
#
#   bench/paper/reproduce.sh [--methods drop|dem|drop,dem] [--build DIR] [--out DIR] [--reference DIR]
#                            [--particles N] [--only validation|systems] [--dod 3.5,4.2] [--threads N]
#                            [--friction MU]
#
# --dod limits the 22 mm validation to those D/d values (the small beds, for dem).
# --threads is passed to each validation run (default 0 = all cores).
# --friction sets the particle-particle friction of every run (e.g. the value `packbed calibrate` found).
# --only tables rebuilds the Markdown tables from the CSVs already in --out, packing nothing.
#
# drop runs the full beds of the paper (40,000 spheres, 120 mm) in seconds. dem of 40,000 spheres takes
# hours on this machine; with dem, give --particles to pack smaller beds (the five 30 mm windows must
# still fit: in the 120 mm cylinder that needs about 30,000 spheres; see README.md).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build="$root/build"
out="$here/results"
reference="$root/data/reference"
methods=drop
particles=""
only=all
dods=""
threads=0
friction_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --methods) methods=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --reference) reference=$2; shift 2 ;;
    --particles) particles=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --dod) dods=",$2,"; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --friction) friction_args=(--friction "$2"); shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
packbed="$build/packbed"
[[ -x "$packbed" ]] || { echo "reproduce.sh: no packbed binary at $packbed (use --build DIR)" >&2; exit 2; }
[[ -f "$reference/validation_22mm.csv" ]] || { echo "reproduce.sh: no reference values in $reference" >&2; exit 2; }
mkdir -p "$out"
count_args=()
[[ -n "$particles" ]] && count_args=(--particles "$particles")

# --- 22 mm validation: monodisperse polypropylene spheres at five D/d ------------------------------
# The paper's bed height is not given; a 100 mm fill in a 150 mm tube holds the five 30 mm windows
# (they overlap, spread evenly over the levelled bed) for every particle size.
validation() {
  local table="$out/validation_22mm.md" csv="$out/validation_22mm.csv"
  # Rows of methods not run now are kept, so drop and dem can be run separately into one table.
  local kept=""
  [[ -f "$csv" ]] && kept=$(tail -n +2 "$csv" | awk -F, -v run=",$methods," 'index(run, "," $1 ",") == 0')
  echo "method,D_over_d,d_m,particles,porosity,std,pack_s" > "$csv"
  [[ -n "$kept" ]] && echo "$kept" >> "$csv"
  local IFS_old=$IFS
  tail -n +2 "$reference/validation_22mm.csv" | while IFS=, read -r dod sim exp dk js so; do
    [[ -n "$dods" && "$dods" != *",$dod,"* ]] && continue
    local d
    d=$(awk -v r="$dod" 'BEGIN { printf "%.9g", 0.022 / r }')
    for m in ${methods//,/ }; do
      local dir="$out/validation/${m}_D${dod}"
      mkdir -p "$out/validation"
      local fill=(--fill-height 0.1)
      [[ -n "$particles" ]] && fill=(--particles "$particles")
      "$packbed" --method "$m" --preset a --inserts 0 --container-diameter 0.022 --particle-diameter "$d" \
        --material polypropylene "${fill[@]}" "${friction_args[@]}" --threads "$threads" --out "$dir" > "$dir.log" 2>&1 || {
        echo "$m,$dod,$d,,,,failed" >> "$csv"; continue; }
      awk -v m="$m" -v dod="$dod" -v d="$d" '
        /spheres packed in/ { n = $3; t = $(NF - 1) }
        /bulk porosity/ { e = $3; s = $5 }
        END { printf "%s,%s,%s,%s,%s,%s,%s\n", m, dod, d, n, e, s, t }' "$dir.log" >> "$csv"
    done
  done
  IFS=$IFS_old
  validation_table
}

validation_table() {
  local table="$out/validation_22mm.md" csv="$out/validation_22mm.csv"
  {
    echo "## 22 mm validation (monodisperse polypropylene)"
    echo
    echo "| D/d | method | packbed | ± std | paper (LIGGGHTS) | experiment | De Klerk | Jeschar | Sonntag | packbed − paper |"
    echo "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    tail -n +2 "$reference/validation_22mm.csv" | while IFS=, read -r dod sim exp dk js so; do
      { grep "^[a-z]*,$dod," "$csv" || true; } | while IFS=, read -r m _ _ n e s t; do
        if [[ -z "$e" ]]; then
          echo "| $dod | $m | failed | | $sim | ${exp:--} | $dk | $js | $so | |"
        else
          awk -v a="$dod" -v m="$m" -v e="$e" -v s="$s" -v sim="$sim" -v ex="${exp:--}" -v dk="$dk" -v js="$js" -v so="$so" \
            'BEGIN { printf "| %s | %s | %.3f | %.3f | %s | %s | %s | %s | %s | %+.3f |\n", a, m, e, s, sim, ex, dk, js, so, e - sim }'
        fi
      done
    done
  } > "$table"
  cat "$table"
}

# --- systems a-c: 120 mm cylinder, 0-7 volume-less concentric inserts -------------------------------
systems() {
  for sys in a b c; do
    "$packbed" sweep --preset "$sys" --inserts 0..7 --method "$methods" "${count_args[@]}" "${friction_args[@]}" \
      --out "$out/system_$sys" > "$out/system_$sys.log"
  done
  systems_table
}

systems_table() {
  local table="$out/systems_abc.md"
  {
    echo "## Systems a-c: 0-7 volume-less inserts in the 120 mm cylinder (methods: $methods)"
    echo
    echo "Bulk porosity, mean ± std over the five 30 mm windows; paper = LIGGGHTS values of data/reference/inserts_volumeless.csv."
    for sys in a b c; do
      echo
      echo "### System $sys"
      echo
      echo "| inserts | D'/d paper | D'/d | method | packbed | ± std | paper | ± std | packbed − paper | gain packbed | gain paper |"
      echo "| ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
      # sweep.csv: preset,inserts,plates,method,status,rank,dprime_over_d,porosity_mean,porosity_std,porosity_gain,...
      awk -F, -v sys="$sys" '
        NR == FNR { if (FNR > 1) { col = (sys == "a") ? 3 : (sys == "b") ? 5 : 7
                                  ref[$1] = $col; rstd[$1] = $(col + 1); dod[$1] = $2; if ($1 == 0) base = $col }
                    next }
        FNR > 1 && $5 == "ok" {
          printf "| %s | %s | %.2f | %s | %.3f | %.3f | %s | %s | %+.3f | %+.3f | %+.3f |\n", $2, dod[$2], $7, $4, $8, $9,
                 ref[$2], rstd[$2], $8 - ref[$2], $10, ref[$2] - base }
        FNR > 1 && $5 != "ok" { printf "| %s | %s | | %s | failed | | %s | %s | | | |\n", $2, dod[$2], $4, ref[$2], rstd[$2] }
      ' "$reference/inserts_volumeless.csv" "$out/system_$sys/sweep.csv"
      grep -h "screening fidelity" "$out/system_$sys/sweep.md" || true
    done
  } > "$table"
  cat "$table"
}

case "$only" in
  validation) validation ;;
  validation-table) validation_table ;;
  systems) systems ;;
  all) validation; echo; systems ;;
  tables) validation_table; echo; systems_table ;;
  *) echo "reproduce.sh: --only validation|systems|tables" >&2; exit 2 ;;
esac
