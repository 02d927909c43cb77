#!/usr/bin/env bash
# Runs the CSG boolean cases of ../shared/peers/cases.mjs in manifold-3d (node, WASM, one
# thread) and in Coons (bench_csg, one thread) in one session, joins the JSON lines by case and
# writes a markdown table with ratio = coons_ms / manifold_ms.
#
# Usage: bench/compare_manifold.sh [--build DIR] [--only REGEX] [--out DIR]
#                                  [--case-timeout-s S] [--big REGEX] [--no-profile]
#   --build DIR          build folder holding bench/csg/bench_csg (default: build-bench, then build)
#   --only REGEX         cases to run (default: every case but menger_4)
#   --out DIR            where manifold.jsonl, coons.jsonl and table.md go (default out/bench-csg)
#   --case-timeout-s S   wall-clock cap per case and engine (default 600); a case over it is
#                        recorded as "> S s"
#   --big REGEX          cases run in Coons with no warm-up and one timed run (default: the
#                        1000-operand cases and menger_3/4)
#   --no-profile         skip bench_csg's extra per-phase run
# Environment: COONS_PEERS_SCRATCH = scratch copy of the peers folder (default /tmp/coons-peers).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
peers_src=$(cd "$repo/../shared/peers" 2>/dev/null && pwd) || {
  echo "compare_manifold.sh: ../shared/peers not found next to the repository" >&2
  exit 2
}
build=""
only='^(?!menger_4$)'
out="$repo/out/bench-csg"
timeout_s=600
big='^(swiss_cheese|many_union|menger_3|menger_4)$'
profile=--profile
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --case-timeout-s) timeout_s=$2; shift 2 ;;
    --big) big=$2; shift 2 ;;
    --no-profile) profile=""; shift ;;
    *) echo "compare_manifold.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ -z "$build" ]]; then
  for b in "$repo/build-bench" "$repo/build"; do
    [[ -x "$b/bench/csg/bench_csg" ]] && build=$b && break
  done
fi
bin="$build/bench/csg/bench_csg"
[[ -x "$bin" ]] || {
  echo "compare_manifold.sh: $bin not built (configure with -DCOONS_BENCH=ON, target bench_csg)" >&2
  exit 2
}
mkdir -p "$out"

# --- the peer, in a scratch copy (the shared folder is read-only)
scratch=${COONS_PEERS_SCRATCH:-/tmp/coons-peers}
if [[ ! -d "$scratch/node_modules/manifold-3d" ]]; then
  rm -rf "$scratch"
  cp -r "$peers_src" "$scratch"
  (cd "$scratch" && npm ci --no-audit --no-fund >&2)
else
  # keep the scripts current, keep node_modules
  cp "$peers_src"/*.mjs "$peers_src"/package*.json "$scratch"/
fi
(cd "$scratch" && node export-inputs.mjs >&2)

# One case at a time, manifold-3d then Coons back to back, so that both see the same load on
# this shared machine (the other processes' load drifts over minutes).
echo "== $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)" >&2
: > "$out/manifold.jsonl"
: > "$out/coons.jsonl"
for c in $("$bin" --list --only "$only"); do
  (cd "$scratch" && node manifold-bench.mjs --isolate --no-export --only "^$c\$" \
    --case-timeout-s "$timeout_s") >> "$out/manifold.jsonl"
  extra=()
  if [[ "$c" =~ $big ]]; then extra=(--warmup 0 --repeats 1); fi
  set +e
  timeout -s KILL "$timeout_s" "$bin" --only "^$c\$" --inputs "$scratch/out/inputs" \
    --peer "$out/manifold.jsonl" $profile "${extra[@]}" >> "$out/coons.jsonl"
  rc=$?
  set -e
  if [[ $rc -eq 137 ]]; then
    if grep -q "\"case\":\"$c\",\"params\"" "$out/coons.jsonl"; then
      # the timed run finished; the extra profile run hit the cap
      echo "{\"case\":\"$c\",\"phases\":{\"error\":\"profile run killed at $timeout_s s\"}}" >> "$out/coons.jsonl"
    else
      echo "{\"case\":\"$c\",\"status\":\"timeout\",\"timeout_s\":$timeout_s}" >> "$out/coons.jsonl"
    fi
    echo "[coons] $c: killed at $timeout_s s" >&2
  fi
done
echo "== done $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)" >&2

# --- join by case: markdown table
node - "$out/manifold.jsonl" "$out/coons.jsonl" "$timeout_s" > "$out/table.md" <<'EOF'
const fs = require('fs');
const [mf, cf, cap] = process.argv.slice(2);
const read = (f) => fs.readFileSync(f, 'utf8').split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l));
const m = new Map(read(mf).map((j) => [j.case, j]));
// bench_csg prints the timed line, then (with --profile) a {"case", "phases"} line: merge them.
const rows = [];
for (const j of read(cf)) {
  const prev = rows.find((r) => r.case === j.case);
  if (prev && j.phases && Object.keys(j).length === 2) prev.phases = j.phases;
  else rows.push(j);
}
const ms = (j) => {
  if (!j) return '–';
  if (j.median_ms === undefined) return j.status === 'timeout' || /timeout/.test(j.status || '') ? `> ${cap} s` : (j.status || '–');
  const v = j.median_ms;
  const t = v >= 1000 ? `${(v / 1000).toPrecision(4)} s` : `${v.toPrecision(3)} ms`;
  return `${t} (${j.repeats})`;
};
const tris = (j) => (j && j.output_tris !== undefined ? j.output_tris : '–');
const out = [];
out.push('| case | input tris | Coons median (n) | manifold-3d median (n) | ratio Coons/manifold | out tris Coons / manifold | volume Coons | volume manifold | rel. diff | genus Coons / manifold | components Coons / manifold | check |');
out.push('|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|');
for (const c of rows) {
  const p = m.get(c.case);
  const inT = c.input_tris ? (c.input_tris.each ? `${c.input_count}×${c.input_tris.each}` : `${c.input_tris.total} (${c.input_count} solids)`) : (p && p.input_tris ? p.input_tris.total : '–');
  let ratio = '–';
  if (p && p.median_ms !== undefined) {
    if (c.median_ms !== undefined) ratio = `${(c.median_ms / p.median_ms).toPrecision(3)}`;
    else if (c.status === 'timeout') ratio = `> ${(1000 * cap / p.median_ms).toPrecision(3)}`;
  }
  const vol = (j) => (j && j.volume !== undefined ? j.volume.toPrecision(10) : '–');
  const rel = c.volume_rel_diff !== undefined ? c.volume_rel_diff.toExponential(1) : '–';
  const g = (j) => (j && j.genus !== undefined ? j.genus : '–');
  const k = (j) => (j && j.components !== undefined ? j.components : '–');
  const check = c.check || (c.median_ms === undefined ? 'not run to the end' : 'no peer');
  out.push(`| ${c.case} | ${inT} | ${ms(c)} | ${ms(p)} | ${ratio} | ${tris(c)} / ${tris(p)} | ${vol(c)} | ${vol(p)} | ${rel} | ${g(c)} / ${g(p)} | ${k(c)} / ${k(p)} | ${check} |`);
}
const peerEngine = [...m.values()].find((j) => j.engine);
console.log(`Peer: ${peerEngine ? peerEngine.engine : 'manifold-3d'}. Coons: bench_csg (csg::Evaluate, exact engine). ratio = Coons median / manifold median (lower is better for Coons; < 1 means Coons is faster).\n`);
console.log(out.join('\n'));
const prof = rows.filter((c) => c.phases && c.phases.boolean_ms !== undefined);
if (prof.length) {
  console.log('\nCoons phases (one extra run through the BooleanEngine interface, ms):\n');
  console.log('| case | leaf meshes | to exact (FromMesh) | Boolean (corefinement) | to mesh (rounding) |');
  console.log('|---|---:|---:|---:|---:|');
  for (const c of prof) {
    const f = c.phases;
    console.log(`| ${c.case} | ${f.leaf_meshes_ms} | ${f.to_exact_ms} | ${f.boolean_ms} | ${f.to_mesh_ms} |`);
  }
}
EOF
cat "$out/table.md"
echo "wrote $out/manifold.jsonl $out/coons.jsonl $out/table.md" >&2
