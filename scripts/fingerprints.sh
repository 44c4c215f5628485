#!/usr/bin/env bash
# Bit-for-bit regression fingerprints: runs a fixed set of small cases with a delfin binary and
# prints the SHA-256 of every result file they write (CSV series, the last ParaView frame of
# each particle set). Two binaries that print the same lines give the same results to the bit.
# CSV values are written in shortest round-trip form and the .vtu frames in raw binary, so
# equal hashes mean equal bits.
#
# Usage: scripts/fingerprints.sh [--full] [BINARY]   (default binary: target/release/delfin)
#   --full adds the Taylor–Green runs that docs/validation-taylor-green.md records (nx = 50,
#   t = 2, both lattices, all eight schemes; a few minutes on 2 cores).
# Compare two builds with: diff <(scripts/fingerprints.sh A) <(scripts/fingerprints.sh B)
set -euo pipefail
full=0
if [ "${1:-}" = "--full" ]; then full=1; shift; fi
bin=${1:-target/release/delfin}
[ -x "$bin" ] || { echo "no executable $bin (build with cargo build --release)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

hash_run() {
  local name=$1 dir=$2
  for f in metrics.csv shift.csv series.csv bodies.csv fluid.csv summary.json; do
    [ -f "$dir/$f" ] && echo "$name $f $(sha256sum < "$dir/$f" | cut -c1-16)"
  done
  # the last frame of each particle set
  for pvd in "$dir"/*.pvd; do
    [ -f "$pvd" ] || continue
    local set last
    set=$(basename "$pvd" .pvd)
    last=$(ls "$dir/${set}"_*.vtu 2>/dev/null | sort | tail -1)
    [ -n "$last" ] && echo "$name $(basename "$last") $(sha256sum < "$last" | cut -c1-16)"
  done
  return 0
}

run_case() {
  local name=$1; shift
  local dir="$work/$name"
  if "$bin" --quiet "$@" --out "$dir" > "$work/log" 2>&1; then
    hash_run "$name" "$dir"
  else
    echo "$name FAILED: $(tail -1 "$work/log")"
  fi
}

schemes="delta-plus delta-sph iteration1 iteration2 iteration3 wcsph tvf edac"
for s in $schemes; do
  run_case "tg-$s" taylor-green --scheme "$s" --nx 24 --tf 0.3 --perturb 0.2 --threads 2
done
run_case tg-snapshots taylor-green --nx 20 --tf 0.2 --output-interval 0.1 --threads 2
run_case cavity run cavity --set nx=16 --set tf=1 --set output_interval=0.25 --threads 2
run_case cavity-re1000 run cavity --set nx=16 --set re=1000 --set tf=0.5 --set output_interval=0.25 --threads 2
for s in wcsph tvf edac delta-sph; do
  run_case "cavity-$s" run cavity --set nx=16 --set tf=0.5 --set output_interval=0.25 --set scheme=$s --threads 2
done
run_case poiseuille run poiseuille --set nx=10 --threads 2
run_case couette run couette --set nx=10 --threads 2
run_case hydrostatic run hydrostatic --set nx=16 --set tf=0.5 --threads 2
run_case hydrostatic-delta-plus run hydrostatic --set nx=16 --set tf=0.5 --set scheme=delta-plus --threads 2
run_case hydrostatic-disc run hydrostatic --set nx=16 --set tf=0.5 --set disc_radius=0.15 --set disc_free=true --set disc_density=2 --threads 2
run_case cylinder-re40 run cylinder --set nx=6 --set tf=3 --set length=14 --set width=6 --set re=40 --threads 2
run_case cylinder-re100 run cylinder --set nx=6 --set tf=3 --set length=14 --set width=6 --set re=100 --checkpoint-every 1 --threads 2
# the studies' front doors: each member's files, by member
run_members() {
  local name=$1; shift
  local dir="$work/$name"
  if "$bin" --quiet "$@" --out "$dir" > "$work/log" 2>&1; then
    for m in "$dir"/*/; do hash_run "$name/$(basename "$m")" "$m"; done
  else
    echo "$name FAILED: $(tail -1 "$work/log")"
  fi
}
run_members compare compare taylor-green --nx 16 --tf 0.1 --schemes delta-plus,edac --threads 2
run_members sweep sweep cavity --vary re=100,400 --set nx=16 --set tf=0.25 --threads 2
sw="--set nx=30 --set length=3 --set width=1 --threads 2"
run_case swimmer run swimmer $sw --set cycles=0.3 --set start=1.3
run_case swimmer-recoil run swimmer $sw --set cycles=0.2 --set start=1.3 --set free_sway=true --set free_yaw=true
run_case swimmer-fixed run swimmer-fixed $sw --set cycles=0.2 --set speed=0.3
if [ $full = 1 ]; then
  for p in 0 0.2; do
    for s in $schemes; do
      run_case "tg50-p$p-$s" taylor-green --scheme "$s" --nx 50 --tf 2 --perturb "$p" --no-snapshots --threads 2
    done
  done
fi
