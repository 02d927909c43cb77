#!/bin/sh
# Regenerates the OpenSCAD 2021.01 reference meshes of extrusion_test.cpp and
# scad_extrude_test.cpp: one OFF file per line of scenes.tsv (name, tab, scene).
# Usage: tests/tessellate/data/extrusion/make_refs.sh   (needs /usr/bin/openscad)
set -eu
dir=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
while IFS='	' read -r name scene; do
  printf '%s\n' "$scene" > "$tmp/$name.scad"
  openscad -o "$dir/$name.off" "$tmp/$name.scad" 2> "$tmp/$name.log" || { cat "$tmp/$name.log"; exit 1; }
done < "$dir/scenes.tsv"
