#!/usr/bin/env bash
# Runs every benchmark program built under BUILD/bench, one after the other, and reports
# which failed. Usage: bench/run_all.sh [BUILD]
# The side-by-side peer runs have their own scripts: bench/compare_manifold.sh (manifold-3d);
# bench_splines and bench_render_llvmpipe run their peers (OCCT, SISL, llvmpipe) themselves.
set -uo pipefail
build=${1:-build}
found=0
failed=()
for exe in $(find "$build/bench" -type f -executable -name 'bench_*' | sort); do
  found=1
  echo "== $exe"
  if ! "$exe"; then failed+=("$exe"); fi
done
if [ "$found" = 0 ]; then
  echo "no benchmark programs built under $build/bench (configure with -DCOONS_BENCH=ON)"
  exit 1
fi
if [ "${#failed[@]}" -gt 0 ]; then
  echo "failed: ${failed[*]}"
  exit 1
fi
echo "all benchmark programs ran"
