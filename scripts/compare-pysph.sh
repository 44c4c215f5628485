#!/usr/bin/env bash
# Side by side with PySPH 1.0b2's taylor_green example: the same case (scheme, nx, perturb, Re,
# t_final, PySPH's time step, outputs every 100 steps) run by both codes with the same number of
# threads. Prints each code's final errors and solver wall time (PySPH's own "Run took", so its
# compile is excluded) and their ratio, as a Markdown table.
#
# Usage: scripts/compare-pysph.sh [--nx N] [--perturb F] [--tf T] [--threads K] [--schemes "wcsph tvf edac"] [--out DIR]
# Needs `pysph` on PATH (python3 -m venv venv && venv/bin/pip install pysph==1.0b2 matplotlib;
# then PATH=venv/bin:$PATH). The first PySPH run compiles for a minute or two.
set -euo pipefail
cd "$(dirname "$0")/.."
nx=50 perturb=0 tf=2 threads=2 schemes="wcsph tvf edac" out=out/pysph-compare
while [ $# -gt 0 ]; do
  case "$1" in
    --nx) nx=$2; shift 2 ;;
    --perturb) perturb=$2; shift 2 ;;
    --tf) tf=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --schemes) schemes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "unknown option $1 (allowed: --nx --perturb --tf --threads --schemes --out)" >&2; exit 2 ;;
  esac
done
command -v pysph >/dev/null || { echo "pysph not found on PATH: see the header of this script" >&2; exit 2; }
cargo build --release --quiet
mkdir -p "$out"
# PySPH's time step for the quintic spline with h = Δx (docs/theory.md §10.4): outputs every 100 steps
dt=$(python3 -c "h=1.0/$nx; print(min(0.25*h/11.0, 0.125*h*h/0.01))")
interval=$(python3 -c "print(100*$dt)")
echo "| scheme | nx | perturb | code | L1 final | L∞ final | p L1 final (local) | solver s | delfin speed-up |"
echo "|---|---:|---:|---|---:|---:|---:|---:|---:|"
for s in $schemes; do
  pdir="$out/pysph-$s-nx$nx-p$perturb"
  OMP_NUM_THREADS=$threads pysph run taylor_green --scheme "$s" --nx "$nx" --perturb "$perturb" --tf "$tf" \
    --openmp --directory "$pdir" > "$pdir.log" 2>&1
  ptime=$(grep -oE "Run took: [0-9.]+" "$pdir.log" | awk '{print $3}')
  read -r pl1 plinf ppl1 < <(python3 -c "
import numpy as np; d=np.load('$pdir/results.npz'); print(d['l1'][-1], d['linf'][-1], d['p_l1'][-1])")
  ddir="$out/delfin-$s-nx$nx-p$perturb"
  target/release/delfin --quiet taylor-green --scheme "$s" --nx "$nx" --perturb "$perturb" --tf "$tf" \
    --threads "$threads" --output-interval "$interval" --no-snapshots --out "$ddir"
  read -r dl1 dlinf dpl1 dtime < <(python3 -c "
import json; r=json.load(open('$ddir/run.json')); m=r['final_metrics']; print(m['l1'], m['linf'], m['p_l1'], r['wall_seconds'])")
  ratio=$(python3 -c "print(f'{$ptime/$dtime:.1f}x')")
  printf '| %s | %s | %s | PySPH 1.0b2 | %.4e | %.4e | %.4e | %.2f | |\n' "$s" "$nx" "$perturb" "$pl1" "$plinf" "$ppl1" "$ptime"
  printf '| %s | %s | %s | delfin | %.4e | %.4e | %.4e | %.2f | %s |\n' "$s" "$nx" "$perturb" "$dl1" "$dlinf" "$dpl1" "$dtime" "$ratio"
done
