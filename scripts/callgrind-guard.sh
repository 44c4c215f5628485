#!/usr/bin/env bash
# Regression guard on instruction counts (not wall time): runs small fixed Taylor–Green cases
# and a small free swimmer (the body path) under `valgrind --tool=callgrind`, single-threaded, and compares the total instructions with
# the values recorded in docs/callgrind-baseline.txt. Fails if any grew by more than the
# tolerance (default 3 %). Instruction counts are repeatable for the same binary and inputs.
# Each case runs on the SSE2 and the AVX2 vector paths (DELFIN_LANES; valgrind does not run
# AVX-512), so that the counts do not depend on the machine's widest path.
#
# Usage: scripts/callgrind-guard.sh [--record] [--tolerance PERCENT]
set -euo pipefail
cd "$(dirname "$0")/.."
record=0 tolerance=3
while [ $# -gt 0 ]; do
  case "$1" in
    --record) record=1; shift ;;
    --tolerance) tolerance=$2; shift 2 ;;
    *) echo "unknown option $1 (allowed: --record, --tolerance PERCENT)" >&2; exit 2 ;;
  esac
done
command -v valgrind >/dev/null || { echo "valgrind not found" >&2; exit 2; }
cargo build --release --quiet
baseline=docs/callgrind-baseline.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=("delta-plus --nx 20 --tf 0.2" "edac --nx 20 --tf 0.1" "wcsph --nx 20 --tf 0.1"
       "swimmer nx=30 length=3 start=2 width=1 cycles=0.05")
status=0
[ $record = 1 ] && echo "# scheme and options, total instructions (callgrind, 1 thread); scripts/callgrind-guard.sh --record" > "$baseline.new"
for lanes in sse2 avx2; do
if ! DELFIN_LANES=$lanes valgrind -q target/release/delfin --quiet schemes > /dev/null 2>&1; then
  echo "the $lanes path does not run here under valgrind: skipped" >&2
  continue
fi
export DELFIN_LANES=$lanes
for c in "${cases[@]}"; do
  set -- $c
  scheme=$1; shift
  if [ "$scheme" = swimmer ]; then
    # the body path: the free swimmer (ghosts, thin-body filter, loads, body solve), small
    sets=()
    for kv in "$@"; do sets+=(--set "$kv"); done
    valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" target/release/delfin --quiet run swimmer \
      "${sets[@]}" --threads 1 --no-snapshots --out "$work/run-$scheme" > /dev/null 2> "$work/vg.log"
  else
    valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" target/release/delfin --quiet taylor-green \
      --scheme "$scheme" "$@" --perturb 0.2 --threads 1 --no-snapshots --out "$work/run-$scheme" > /dev/null 2> "$work/vg.log"
  fi
  total=$(grep -E "^(summary|totals):" "$work/cg.out" | head -1 | awk '{print $2}')
  key="$scheme $* [$lanes]"
  if [ $record = 1 ]; then
    echo "$key,$total" >> "$baseline.new"
    echo "$key: $total instructions (recorded)"
  else
    ref=$(grep -F "$key," "$baseline" | cut -d, -f2 || true)
    if [ -z "$ref" ]; then echo "$key: no baseline in $baseline" >&2; status=1; continue; fi
    change=$(python3 -c "print(f'{100.0*($total-$ref)/$ref:+.2f}')")
    verdict=$(python3 -c "print('ok' if $total <= $ref*(1+$tolerance/100) else 'REGRESSION')")
    echo "$key: $total instructions, baseline $ref ($change %) $verdict"
    [ "$verdict" = ok ] || status=1
  fi
done
done
[ $record = 1 ] && mv "$baseline.new" "$baseline"
exit $status
