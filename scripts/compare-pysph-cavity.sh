#!/usr/bin/env bash
# Lid-driven cavity side by side with PySPH's `cavity` example (TVF or EDAC with Adami walls):
# same nx, Re, c0 = 10 U, quintic kernel with h = Δx, t_final = 10, centre-line RMS against
# Ghia et al. 1982 from the last output of each code. Needs PySPH 1.0b2 (pip install pysph
# matplotlib) in PYSPH_VENV (default /work/pysph-venv); never run by CI.
#
#   scripts/compare-pysph-cavity.sh [--scheme tvf|edac] [--nx 50] [--re 100] [--out DIR]
set -euo pipefail
scheme=tvf; nx=50; re=100; out=out/compare-pysph-cavity
while [ $# -gt 0 ]; do
  case "$1" in
    --scheme) scheme=$2; shift 2;;
    --nx) nx=$2; shift 2;;
    --re) re=$2; shift 2;;
    --out) out=$2; shift 2;;
    *) echo "unknown option $1 (allowed: --scheme, --nx, --re, --out)" >&2; exit 2;;
  esac
done
venv=${PYSPH_VENV:-/work/pysph-venv}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
ghia="$root/crates/delfin-cases/data/ghia1982.csv"
(cd "$out" && OMP_NUM_THREADS=2 "$venv/bin/pysph" run cavity --openmp --scheme "$scheme" \
   --nx "$nx" --re "$re" --n-vel-avg 1 -d "$out/pysph" > "$out/pysph.log" 2>&1)
cargo run --release --quiet -- run cavity --set scheme="$scheme" --set nx="$nx" --set re="$re" \
  --set tf=10 --out "$out/delfin" --quiet --no-snapshots
"$venv/bin/python" - "$out" "$ghia" "$re" <<'PY'
import sys, re as regex, numpy as np
out, ghia, Re = sys.argv[1], sys.argv[2], int(float(sys.argv[3]))
rows = [l.strip().split(',') for l in open(ghia) if not l.startswith('#')][1:]
col = {100: 2, 400: 3, 1000: 4}[Re]
gu = [(float(a[1]), float(a[col])) for a in rows if a[0] == 'u']
gv = [(float(a[1]), float(a[col])) for a in rows if a[0] == 'v']
r = np.load(f"{out}/pysph/results.npz")
x, uc, vc = r['x'], r['u_c'], r['v_c']
eu = [np.interp(y, x, uc) - g for y, g in gu]
ev = [np.interp(s, x, vc) - g for s, g in gv]
took = regex.search(r"Run took: ([0-9.]+)", open(f"{out}/pysph.log").read())
print(f"PySPH : u_rms {np.sqrt(np.mean(np.square(eu))):.4f}  v_rms {np.sqrt(np.mean(np.square(ev))):.4f}  solver {float(took.group(1)):.1f} s")
last = open(f"{out}/delfin/series.csv").read().strip().splitlines()[-1].split(',')
import json
wall = json.load(open(f"{out}/delfin/run.json"))["wall_seconds"]
print(f"delfin: u_rms {float(last[2]):.4f}  v_rms {float(last[3]):.4f}  solver {wall:.1f} s")
PY
