#!/bin/bash
# Instructions (valgrind --tool=callgrind) each coons binary executes on the scad-eval files:
# the 1M and 100k files with their outer loops cut to a tenth (a = [0:99], i = [0:9]), the
# others as they are. Stable on a busy machine, unlike wall times.
#
# Usage: bench/scad_eval/instructions.sh COONS [COONS...]   (e.g. main's build and yours)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 COONS [COONS...]" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "$0: valgrind is not installed" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
eval_dir="$here/../../../shared/peers/scad-eval"
work=$(mktemp -d /tmp/coons_instructions.XXXXXX)
trap 'rm -rf "$work"' EXIT
for f in calls_1m comprehension_1m tree_100k; do
  sed 's/a = \[0:999\]/a = [0:99]/; s/i = \[0:99\], j = \[0:99\]/i = [0:9], j = [0:99]/' \
    "$eval_dir/$f.scad" > "$work/$f.tenth.scad"
done
for f in recursion_100k strings_100k warnings_2k; do cp "$eval_dir/$f.scad" "$work/$f.scad"; done
printf '| file |'; for c in "$@"; do printf ' %s |' "$c"; done; printf '\n|---|'
for c in "$@"; do printf -- '---:|'; done; printf '\n'
for f in calls_1m.tenth comprehension_1m.tenth tree_100k.tenth recursion_100k strings_100k \
         warnings_2k; do
  cmd=echo; out=out.echo
  if [[ $f == tree* ]]; then cmd=dump; out=out.csg; fi
  printf '| %s |' "$f"
  for c in "$@"; do
    n=$(COONS_MALLOC_TUNED=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null \
          "$c" "$cmd" "$work/$f.scad" -o "$work/$out" 2>&1 | awk '/refs:/ {print $NF}')
    printf ' %s |' "$n"
  done
  printf '\n'
done
