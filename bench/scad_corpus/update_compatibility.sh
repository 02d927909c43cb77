#!/usr/bin/env bash
# Reruns OpenSCAD's regression corpus (../shared/corpus/openscad) through `coons` as the
# OpenScadCorpus test does, and rewrites what it measured: docs/compatibility.md (pass rates per
# tier, every failure with its reason) and tests/apps/openscad_corpus_passing.txt (the files the
# test locks in; names already there stay, so a regression still fails the test).
# Usage: bench/scad_corpus/update_compatibility.sh [BUILD]   (default BUILD: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
cmake --build "$build" -j2 --target coons coons_corpus_report
commit=$(git -C "$root" rev-parse --short HEAD)
if ! git -C "$root" diff --quiet HEAD -- io apps; then commit="$commit + local changes"; fi
rc=0
"$build/tests/coons_corpus_report" --docs "$root/docs/compatibility.md" \
  --passing "$root/tests/apps/openscad_corpus_passing.txt" --commit "$commit" || rc=$?
echo "wrote docs/compatibility.md and tests/apps/openscad_corpus_passing.txt"
exit $rc
