#!/usr/bin/env bash
# Speed side by side with PySPH 1.0b2 on identical options (default nx = 100, t_final = 0.5,
# 2 threads, schemes wcsph tvf edac): a thin wrapper over scripts/compare-pysph.sh, which prints
# PySPH's own "Run took" solver time, delfin's wall time and their ratio.
# Usage: scripts/bench-vs-pysph.sh [--nx N] [--tf T] [--threads K] [--schemes "..."] [--perturb F]
set -euo pipefail
cd "$(dirname "$0")/.."
exec scripts/compare-pysph.sh --nx 100 --tf 0.5 --threads 2 --out out/bench-vs-pysph "$@"
