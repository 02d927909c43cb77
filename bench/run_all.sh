#!/usr/bin/env bash
# Runs every benchmark program built under BUILD/bench. Usage: bench/run_all.sh [BUILD]
set -euo pipefail
build=${1:-build}
found=0
for exe in $(find "$build/bench" -type f -executable -name 'bench_*' | sort); do
  found=1
  echo "== $exe"
  "$exe"
done
if [ "$found" = 0 ]; then echo "no benchmark programs built under $build/bench"; fi
