#!/usr/bin/env bash
# Redraws the figures the docs show from the records stored in docs/validation-runs/, with
# `delfin redraw` (nothing is rerun): the swimmers' speed histories from their series.csv and
# the sweep's figures from its sweep.json. The rule (docs/README.md, "Figures"): a figure the
# docs show is drawn from a stored record, and this script is the one command that redraws
# them. Figures whose records hold no series (the vorticity fields, which need the particles,
# and the older figures listed in docs/README.md) are redrawn by rerunning their case.toml.
#
# Usage: scripts/figures.sh [BINARY]   (default binary: target/release/delfin)
set -euo pipefail
bin=${1:-target/release/delfin}
[ -x "$bin" ] || { echo "no executable $bin (build with cargo build --release)" >&2; exit 2; }
runs=docs/validation-runs
figures=docs/figures/swimmer
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# record → the figure of its velocity.png
velocity() {
  "$bin" --quiet redraw "$runs/$1" --out "$work/$1"
  cp "$work/$1/velocity.png" "$figures/$2"
  echo "$figures/$2"
}
velocity swimmer-re500-nx100-L7-20T nx100-re500-20T-velocity.png
velocity swimmer-re5000-nx50-L13-25T nx50-re5000-25T-velocity.png
velocity swimmer-re1000-nx30-L11-30T re1000-nx30-L11-30T-velocity.png
velocity swimmer-recoil-carling-re1000-nx50-20T recoil-carling-re1000-nx50-20T-velocity.png
velocity swimmer-recoil-paper-re1000-nx50-28T recoil-paper-re1000-nx50-28T-velocity.png

# the amplitude sweep: its speed and cost of transport against h_max
sweep=sweep-swimmer-h_max-re500-nx30-16T
"$bin" --quiet redraw "$runs/$sweep" --out "$work/$sweep"
cp "$work/$sweep/sweep_swimming_speed_vs_h_max.png" "$figures/sweep-re500-16T-speed-vs-h_max.png"
cp "$work/$sweep/sweep_cost_of_transport_vs_h_max.png" "$figures/sweep-re500-16T-cot-vs-h_max.png"
echo "$figures/sweep-re500-16T-speed-vs-h_max.png"
echo "$figures/sweep-re500-16T-cot-vs-h_max.png"
