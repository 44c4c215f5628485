#!/usr/bin/env bash
# Reproduces every number in docs/validation-taylor-green.md (about 10 minutes on 2 cores).
# Usage: scripts/validate-taylor-green.sh [OUT_DIR]   (default out/validation)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/validation}
mkdir -p "$out"
cargo build --release --quiet
delfin=target/release/delfin

# Convergence of L1 and L∞ at t = 2, unperturbed and perturbed lattices.
$delfin --quiet validate taylor-green --perturb 0 --nx 25,50,100 --delta-plus-extra 200 --out "$out/convergence-p0"
$delfin --quiet validate taylor-green --perturb 0.2 --nx 25,50,100 --out "$out/convergence-p0.2"

# The 2020 report's comparison figures at nx = 50 (all schemes), perturb 0 and 0.2.
$delfin --quiet compare taylor-green --nx 50 --perturb 0 --tf 2 --out "$out/compare-nx50-p0"
$delfin --quiet compare taylor-green --nx 50 --perturb 0.2 --tf 2 --out "$out/compare-nx50-p0.2"

# The PST prefactor ambiguity (docs/theory.md §5.2): 2 m_j/(ρ_i+ρ_j) (default) against m_j/(ρ_i+ρ_j).
for f in 1 2; do
  for n in 25 50 100; do
    for p in 0 0.2; do
      $delfin --quiet taylor-green --scheme delta-plus --nx $n --perturb $p --tf 2 --shift-factor $f \
        --no-snapshots --out "$out/pst-factor$f-nx$n-p$p"
    done
  done
done

# Stability of the RK4 acoustic CFL number: long runs (t = 5) at nx = 50.
for c in 1.0 1.5 2.0 2.5; do
  $delfin --quiet taylor-green --scheme delta-plus --nx 50 --perturb 0.2 --tf 5 --cfl $c \
    --no-snapshots --out "$out/cfl$c" || echo "cfl $c: run stopped (see $out/cfl$c/run.json)"
done
# The time-step finding of docs/validation-taylor-green.md §2: δ⁺-SPH at smaller acoustic CFL.
for c in 0.25 0.5 0.75; do
  for p in 0 0.2; do
    $delfin --quiet taylor-green --scheme delta-plus --nx 50 --perturb $p --cfl $c --tf 2 \
      --no-snapshots --out "$out/dtstudy-cfl$c-p$p"
  done
done
echo "results in $out"
